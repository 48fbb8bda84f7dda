# Geometry of the Baxter case study (thesis Sec. 5.3; layout from
# shared robots.md, checked reachable): Baxter's right arm, a table, six
# locations L1..L6 on an arc of radius 0.72 m about the right shoulder, 18°
# apart. World frame = Baxter's base frame. Schema: docs/geometry.md.
# Included from the scenario file with
#   geometry: {include: geometry/baxter.geometry.yaml}
robot:
  urdf: ../../robots/baxter_right_arm.urdf
  base_link: base
  tool_link: right_gripper_tool
  fingers: {links: [right_gripper_l_finger, right_gripper_r_finger], max_opening: 0.11}   # fingers in the wide slots
  collision_skip: ../../robots/baxter_right_arm.skip.yaml
  home: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]   # Baxter's "neutral" pose
obstacles:
  - {name: table, box: [0.60, 1.40, 0.04], xyz: [0.72, -0.30, -0.20]}
  - {name: floor, box: [4.0, 4.0, 0.02], xyz: [0.0, 0.0, -0.94], padding: 0}   # the base stands on it
locations:             # on the table top (z -0.18), yawed to face the shoulder (a box's x faces the gripper; L1 further round: the forearm meets the torso when it is approached from the shoulder)
  L1: {xyz: [0.647, 0.164, -0.18], yaw: 0.9}
  L2: {xyz: [0.749, -0.037, -0.18], yaw: 0.3134}
  L3: {xyz: [0.784, -0.259, -0.18], yaw: 0.0000}
  L4: {xyz: [0.749, -0.481, -0.18], yaw: -0.3134}
  L5: {xyz: [0.647, -0.682, -0.18], yaw: -0.6277}
  L6: {xyz: [0.487, -0.842, -0.18], yaw: -0.9431}
objects:
  can: {cylinder: [0.033, 0.122], grasp_height: 0.08}   # above mid-height: the wrist clears the table by the padding
  snack: {box: [0.12, 0.06, 0.16]}   # 0.06 across the fingers
  tipjar: {cylinder: [0.05, 0.15]}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: z       # the gripper's z points into the object
  closing_axis: y        # the fingers close along y
  approach_from: [0.064, -0.259]   # side grasps along the ray from the right shoulder
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
