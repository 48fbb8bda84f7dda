# Geometry of the UR5 platform scene: the UR5 and gripper of
# ur5_table.geometry.yaml on a table, a platform 0.20 m high across the far
# side of it, four locations on the table top (an arc of radius 0.42 m) and
# four on the platform (x 0.62). World frame = base_link on the table top.
# Schema: docs/geometry.md.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/ur_description/urdf/ur5_gripper.urdf
  srdf: ../../robots/example-robot-data/robots/ur_description/srdf/ur5_gripper.srdf   # disabled pairs only
  base_link: base_link
  tool_link: tool0
  tool_offset: {xyz: [0.0, 0.0, 0.04]}   # the tool point halfway along the rigid fingers (boxes on tool0, z 0.01 .. 0.06)
  home: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]   # tool pointing down, 0.39 m above the table
obstacles:
  - {name: table, box: [1.20, 1.60, 0.04], xyz: [0.30, 0.0, -0.02], padding: 0}   # the robot stands on it
  - {name: platform, box: [0.20, 1.00, 0.20], xyz: [0.65, 0.0, 0.10]}   # x 0.55 .. 0.75, top z 0.20
  - {name: wall, box: [0.04, 1.60, 0.80], xyz: [-0.35, 0.0, 0.40]}
locations:             # yawed so that a box's x faces the robot's base
  S1: {xyz: [0.2700, -0.3217, 0.0], yaw: -0.8727}
  S2: {xyz: [0.3947, -0.1436, 0.0], yaw: -0.3491}
  S3: {xyz: [0.3947, 0.1436, 0.0], yaw: 0.3491}
  S4: {xyz: [0.2700, 0.3217, 0.0], yaw: 0.8727}
  H1: {xyz: [0.6200, 0.3600, 0.20], yaw: 0.5261}
  H2: {xyz: [0.6200, 0.1200, 0.20], yaw: 0.1912}
  H3: {xyz: [0.6200, -0.1200, 0.20], yaw: -0.1912}
  H4: {xyz: [0.6200, -0.3600, 0.20], yaw: -0.5261}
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
