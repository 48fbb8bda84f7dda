# The Panda table scene (panda_table.yaml) with a crate and a post beside the
# table, as boxes and cylinders: the mesh scene whose simulated depth scan
# is panda_scan.yaml (data/scenarios/generate_scan.sh).
name: panda-clutter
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

geometry: {include: geometry/panda_clutter.geometry.yaml}
