# A Universal Robots UR5 at a table: the arm as example-robot-data publishes
# it with its rigid two-finger gripper (ur5_gripper.urdf: STL collision
# meshes behind package:// URIs, the fingers two boxes on tool0; its SRDF's
# disabled pairs), five slim objects, nine locations on two arcs. `ordered`
# sequences three deliveries strictly: the cup to the tray, then the juice
# to the customer (where the bottle stands), then the can to the bin, none
# before the one before. `deliver` (panda_table's) asks for the same order
# of the last arrivals only: the can may go to the bin early and stay.
name: ur5-table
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
  ordered: "(!juice@customer U cup@tray) & (!can@bin U juice@customer) & F(can@bin)"
  serve: "F(juice@customer) & F(cup@tray)"
  swap: "F(cup@U3 & F(can@T3))"

geometry: {include: geometry/ur5_table.geometry.yaml}
