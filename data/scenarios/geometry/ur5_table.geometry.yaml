# Geometry of the UR5 table scene: the UR5 with its gripper as published
# (example-robot-data's ur5_gripper.urdf; the tool point 0.04 m beyond tool0,
# between the rigid fingers), on a table with nine
# locations on two arcs in front of it. World frame = base_link on the table
# top. Schema: docs/geometry.md.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/ur_description/urdf/ur5_gripper.urdf
  srdf: ../../robots/example-robot-data/robots/ur_description/srdf/ur5_gripper.srdf   # disabled pairs only: no groups, no states
  base_link: base_link
  tool_link: tool0
  tool_offset: {xyz: [0.0, 0.0, 0.04]}   # the tool point halfway along the rigid fingers (boxes on tool0, z 0.01 .. 0.06)
  # the gripper is rigid (both fingers are boxes on tool0, 0.055 m apart): no fingers key
  home: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]   # tool pointing down, 0.39 m above the table
obstacles:
  - {name: table, box: [1.20, 1.60, 0.04], xyz: [0.30, 0.0, -0.02], padding: 0}   # the robot stands on it
  - {name: wall, box: [0.04, 1.60, 0.80], xyz: [-0.35, 0.0, 0.40]}
locations:             # on the table top (z 0), yawed so that a box's x faces the robot's base
  T1: {xyz: [0.2250, -0.3897, 0.0], yaw: -1.0472}
  T2: {xyz: [0.3897, -0.2250, 0.0], yaw: -0.5236}
  T3: {xyz: [0.4500, 0.0000, 0.0], yaw: 0.0000}
  T4: {xyz: [0.3897, 0.2250, 0.0], yaw: 0.5236}
  T5: {xyz: [0.2250, 0.3897, 0.0], yaw: 1.0472}
  U1: {xyz: [0.4596, -0.4596, 0.0], yaw: -0.7854}
  U2: {xyz: [0.6279, -0.1682, 0.0], yaw: -0.2618}
  U3: {xyz: [0.6279, 0.1682, 0.0], yaw: 0.2618}
  U4: {xyz: [0.4596, 0.4596, 0.0], yaw: 0.7854}
objects:               # at most 0.04 m across the fingers (0.055 m apart)
  cup: {cylinder: [0.02, 0.10]}
  can: {cylinder: [0.02, 0.12]}
  juice: {box: [0.045, 0.04, 0.12]}   # 0.04 across the fingers
  bottle: {cylinder: [0.02, 0.16], grasp_height: 0.09}
  block: {box: [0.04, 0.04, 0.08], grasp_height: 0.05}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: z       # tool0's z points out between the fingers
  closing_axis: x        # the fingers sit at tool0 x = +-0.03
  approach_from: [0.0, 0.0]   # side grasps along the ray from the base
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
  restarts: 60           # IK restarts per approach direction (default 20): the 6-dof arm meets a full side-grasp pose less often
