# Geometry of the PR2 bar case study PR2-1 (thesis Sec. 5.2, Fig. 5.1; bar
# and slots from shared robots.md): PR2's right arm on a base sliding along
# the bar (joint base_y_joint), torso fixed at 0.20 m, a bar 5 m long, eight
# locations: P1, P2 (prep), A1, A2 (cus1), B1, B2 (cus2), C1, C2 (cus3).
# Schema: docs/geometry.md. Included from the scenario file with
#   geometry: {include: geometry/pr2.geometry.yaml}
robot:
  urdf: ../../robots/pr2_right_arm.urdf
  base_link: world
  tool_link: r_gripper_tool_frame
  fixed_joints: {torso_lift_joint: 0.20}
  fingers: {links: [r_gripper_l_finger_link, r_gripper_r_finger_link], max_opening: 0.09}   # the PR2 gripper opens 90 mm
  disable_collisions:
    - [torso_lift_link, r_shoulder_lift_link]
    - [base_link, r_shoulder_lift_link]
    - [r_upper_arm_roll_link, r_forearm_roll_link]   # joined at the elbow
    - [r_forearm_roll_link, r_gripper_palm_link]     # joined at the wrist
  # base_y, shoulder pan/lift, upper-arm roll, elbow, forearm roll, wrist flex/roll
  home: [0.0, -1.2, 0.0, 0.0, -1.8, 0.0, -1.0, 0.0]
obstacles:
  - {name: bar, box: [0.50, 5.0, 0.75], xyz: [0.65, 0.0, 0.375]}
  - {name: floor, box: [6.0, 8.0, 0.02], xyz: [0.0, 0.0, -0.02], padding: 0}   # the base stands on it
locations:             # on the bar top (z 0.75)
  P1: {xyz: [0.55, 1.85, 0.75]}
  P2: {xyz: [0.55, 2.15, 0.75]}
  A1: {xyz: [0.80, 1.2, 0.75]}
  A2: {xyz: [0.55, 0.6, 0.75]}
  B1: {xyz: [0.80, 0.0, 0.75]}
  B2: {xyz: [0.55, -0.6, 0.75]}
  C1: {xyz: [0.80, -1.2, 0.75]}
  C2: {xyz: [0.55, -1.8, 0.75]}
objects:
  drink1: {cylinder: [0.04, 0.12]}
  drink2: {cylinder: [0.04, 0.12]}
  snack: {box: [0.09, 0.07, 0.14]}   # 0.07 across the fingers
  tipjar: {cylinder: [0.04, 0.14]}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: x       # the PR2 gripper's x points into the object
  closing_axis: y
  approach_direction: [1.0, 0.0]   # across the bar
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
