# Geometry of the Panda scan scene: panda_clutter.yaml as point clouds, the
# rest as panda_table.geometry.yaml: the Franka Emika Panda as published
# (example-robot-data's panda.urdf: STL collision meshes behind package://
# URIs, and its MoveIt SRDF), on a table with nine locations on two arcs in
# front of it. World frame = panda_link0 on the table top. Schema:
# docs/geometry.md; robot descriptions: docs/robots.md.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/panda_description/urdf/panda.urdf
  srdf: ../../robots/example-robot-data/robots/panda_description/srdf/panda.srdf
  group: arm             # panda_joint1..7; the tool is the end effector's panda_hand_tcp
  state: default         # home and the fingers' joint from the SRDF's group_state
  fingers: {links: [panda_leftfinger, panda_rightfinger]}   # opening from the finger joints' limits (0.08 m)
obstacles:
  # What three simulated depth cameras see of panda_clutter.yaml's table
  # (padding 0: the robot stands on it) and of its wall, crate and post:
  # data/scenarios/generate_scan.sh (`ltlmp scene scan`), docs/point-clouds.md.
  - {name: table_scan, points: ../scans/panda_table.ply, resolution: 0.005, padding: 0}
  - {name: clutter_scan, points: ../scans/panda_clutter.ply, resolution: 0.005}
locations:             # on the table top (z 0), yawed so that a box's x faces the robot's base
  T1: {xyz: [0.2600, -0.4503, 0.0], yaw: -1.0472}
  T2: {xyz: [0.4503, -0.2600, 0.0], yaw: -0.5236}
  T3: {xyz: [0.5200, 0.0000, 0.0], yaw: 0.0000}
  T4: {xyz: [0.4503, 0.2600, 0.0], yaw: 0.5236}
  T5: {xyz: [0.2600, 0.4503, 0.0], yaw: 1.0472}
  U1: {xyz: [0.5091, -0.5091, 0.0], yaw: -0.7854}
  U2: {xyz: [0.6955, -0.1863, 0.0], yaw: -0.2618}
  U3: {xyz: [0.6955, 0.1863, 0.0], yaw: 0.2618}
  U4: {xyz: [0.5091, 0.5091, 0.0], yaw: 0.7854}
objects:
  cup: {cylinder: [0.03, 0.10]}
  can: {cylinder: [0.033, 0.12]}
  juice: {box: [0.06, 0.05, 0.12]}   # 0.05 across the fingers
  bottle: {cylinder: [0.03, 0.16], grasp_height: 0.09}
  block: {box: [0.05, 0.05, 0.08], grasp_height: 0.05}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: z       # the hand's z points out between the fingers
  closing_axis: y        # panda_finger_joint1/2 slide along y
  approach_from: [0.0, 0.0]   # side grasps along the ray from the base
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
