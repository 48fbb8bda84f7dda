# Geometry of blocker_crowd.yaml: data/scenarios/geometry/blocker_fixed.geometry.yaml
# (a bottle too wide for the PR2 gripper stands where the gripper must be to
# put anything on T) with two more locations and two small movable cans.
# Schema: docs/geometry.md.
robot:
  urdf: ../../../data/robots/pr2_right_arm.urdf
  base_link: world
  tool_link: r_gripper_tool_frame
  fixed_joints: {torso_lift_joint: 0.20}
  fingers: {links: [r_gripper_l_finger_link, r_gripper_r_finger_link], max_opening: 0.09}   # the PR2 gripper opens 90 mm
  disable_collisions:
    - [torso_lift_link, r_shoulder_lift_link]
    - [base_link, r_shoulder_lift_link]
    - [r_upper_arm_roll_link, r_forearm_roll_link]
    - [r_forearm_roll_link, r_gripper_palm_link]
  home: [0.0, -1.2, 0.0, 0.0, -1.8, 0.0, -1.0, 0.0]
obstacles:
  - {name: bar, box: [0.50, 3.0, 0.75], xyz: [0.65, 0.0, 0.375]}
  - {name: floor, box: [6.0, 6.0, 0.02], xyz: [0.0, 0.0, -0.02], padding: 0}   # the base stands on it
locations:             # on the bar top (z 0.75)
  S: {xyz: [0.55, 0.80, 0.75]}
  F: {xyz: [0.62, 0.00, 0.75]}
  T: {xyz: [0.80, 0.00, 0.75]}
  P: {xyz: [0.55, -0.80, 0.75]}
  Q: {xyz: [0.50, 0.45, 0.75]}
  R: {xyz: [0.50, -0.45, 0.75]}
objects:
  snack: {box: [0.09, 0.07, 0.14]}   # 0.07 across the fingers
  bottle: {cylinder: [0.065, 0.35]}   # 0.13 across: wider than the 0.09 m the gripper opens
  cup: {cylinder: [0.03, 0.12]}
  can: {cylinder: [0.03, 0.12]}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: x
  closing_axis: y
  approach_direction: [1.0, 0.0]   # across the bar
  yaw_offsets_deg: [0, 10, -10]
  pregrasp_distance: 0.10
  lift: 0.05
