# The UR5 of ur5_table.yaml at a table with a raised platform (a second UR5
# scene): four locations on the table top in front of the arm (S1..S4) and
# four on a platform 0.20 m high behind them (H1..H4), so that carrying
# lifts objects over the platform's edge. `restock` sequences three
# deliveries strictly: the cup up to the platform's left end, then the can
# to its right end (where the bottle stands), then the juice down to the
# counter, none of them before the one before.
name: ur5-platform
locations:
  - {name: S1, labels: [counter]}
  - {name: S2}
  - {name: S3}
  - {name: S4}
  - {name: H1, labels: [left_end]}
  - {name: H2}
  - {name: H3}
  - {name: H4, labels: [right_end]}
objects:
  - {name: cup, at: S2}
  - {name: can, at: S3}
  - {name: juice, at: H2}
  - {name: bottle, at: H4}
  - {name: block, at: H1}
tasks:
  restock: "(!can@right_end U cup@left_end) & (!juice@counter U can@right_end) & F(juice@counter)"
  swap: "F(block@S4 & F(cup@H2))"

geometry: {include: geometry/ur5_platform.geometry.yaml}
