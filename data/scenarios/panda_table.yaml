# A Franka Emika Panda at a table (issue 17): the robot as its vendor
# publishes it (meshes, package:// URIs, SRDF), five objects, nine locations
# on two arcs. `deliver` sequences three deliveries: the cup to the tray, then
# the juice to the customer, then the can to the bin, each only after the
# one before (and whatever stands in the way moved first).
name: panda-table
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

geometry: {include: geometry/panda_table.geometry.yaml}
