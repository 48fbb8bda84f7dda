# The Panda clutter scene (panda_clutter.yaml) as a depth sensor sees it:
# its table, wall, crate and post are point clouds (PLY) that three
# simulated depth cameras took of it (data/scenarios/generate_scan.sh,
# `ltlmp scene scan`); robot, locations and objects as in panda_table.yaml.
# docs/point-clouds.md.
name: panda-scan
locations:
  - {name: T1, labels: [bin]}
  - {name: T2}
  - {name: T3}
  - {name: T4}
  - {name: T5, labels: [tray]}
  - {name: U1}
  - {name: U2, labels: [customer]}
  - {name: U3}
  - {name: U4}
objects:
  - {name: cup, at: T3}
  - {name: can, at: U3}
  - {name: juice, at: T2}
  - {name: bottle, at: U2}
  - {name: block, at: T4}
tasks:
  deliver: "F(cup@tray & F(juice@customer & F(can@bin)))"
  serve: "F(juice@customer) & F(cup@tray)"
  swap: "F(cup@U3 & F(can@T3))"

geometry: {include: geometry/panda_scan.geometry.yaml}
