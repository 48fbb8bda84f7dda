# Geometry of the shelf scene (docs/scenarios.md, "Clutter"): PR2-1's robot
# at a bar with a two-level shelf standing on it (the bar top is the lower
# level, a board 0.24 m above it the upper one, a top board, back and side
# walls, open towards the robot). Reaching into a level means threading the
# gripper and forearm between the boards, and moving between the levels
# means leaving the shelf and coming back in: the motions cannot be straight
# joint-space lines. Schema: docs/geometry.md.
robot:
  urdf: ../../robots/pr2_right_arm.urdf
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
  - {name: shelf_board, box: [0.40, 0.50, 0.02], xyz: [0.80, 0.0, 1.00]}    # upper level, top at 1.01
  - {name: shelf_top, box: [0.40, 0.50, 0.02], xyz: [0.80, 0.0, 1.26]}
  - {name: shelf_back, box: [0.02, 0.50, 0.53], xyz: [1.01, 0.0, 1.015]}
  - {name: shelf_left, box: [0.40, 0.02, 0.53], xyz: [0.80, 0.26, 1.015]}
  - {name: shelf_right, box: [0.40, 0.02, 0.53], xyz: [0.80, -0.26, 1.015]}
locations:
  L: {xyz: [0.80, 0.0, 0.75]}     # lower level (the bar top inside the shelf)
  U: {xyz: [0.80, 0.0, 1.01]}     # upper level
  O1: {xyz: [0.55, 0.80, 0.75]}   # on the bar, left of the shelf
  O2: {xyz: [0.55, -0.80, 0.75]}  # right of it
objects:
  snack: {box: [0.09, 0.07, 0.14]}   # 0.07 across the fingers
  drink: {cylinder: [0.04, 0.12]}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: x
  closing_axis: y
  approach_direction: [1.0, 0.0]   # into the shelf
  yaw_offsets_deg: [0, 10, -10]
  pregrasp_distance: 0.10
  lift: 0.03
