# Geometry of the PR2 bar case study PR2-1 (thesis Sec. 5.2, Fig. 5.1) on the
# real PR2: example-robot-data's pr2.urdf (STL collision meshes behind
# package:// URIs) and its MoveIt SRDF (groups, disabled pairs, the state
# tuck_left_arm). The SRDF's right_arm group moves (r_shoulder_pan ..
# r_wrist_roll; the tool is r_gripper_tool_frame, 0.18 m beyond the wrist,
# between the fingertips), the whole robot slides along the bar on a rail
# along world y (base_y_joint, as the primitive scene's), the torso is fixed
# at 0.20 m, the left arm tucked, the head and the laser tilt at 0. Bar and
# locations as in pr2.geometry.yaml: the real model's frames are the
# primitive model's. World frame = base_footprint at rail 0 (the floor).
# Schema: docs/geometry.md.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/pr2_description/urdf/pr2.urdf
  srdf: ../../robots/example-robot-data/robots/pr2_description/srdf/pr2.srdf
  group: right_arm       # torso_lift_link -> r_wrist_roll_link (7 joints)
  tool_link: r_gripper_tool_frame   # instead of the group's end-effector parent r_wrist_roll_link
  state: tuck_left_arm   # the left arm folded over the base
  rail: {axis: [0, 1, 0], limits: [-2.2, 2.5], name: base_y_joint}   # the base along the bar
  # The finger joints are revolute (r_gripper_l_finger_joint, the others
  # mimic it): frozen at 0.535 rad, where the fingertip pads are 0.090 m
  # apart, the gripper's full opening; the pads then slide along the closing
  # axis to the held object's width. The proximal finger links stay open
  # (their inner edge at the pivots, inside the palm, never meets an object).
  fixed_joints: {torso_lift_joint: 0.20, r_gripper_l_finger_joint: 0.535}
  fingers: {links: [r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link], max_opening: 0.09}
  # base_y, shoulder pan/lift, upper-arm roll, elbow, forearm roll, wrist flex/roll
  home: [0.0, -1.2, 0.0, 0.0, -1.8, 0.0, -1.0, 0.0]
obstacles:
  - {name: bar, box: [0.50, 5.0, 0.75], xyz: [0.65, 0.0, 0.375]}   # x 0.40 .. 0.90: the base's front (x 0.334) stays clear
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
