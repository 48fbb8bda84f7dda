# Geometry of PR2-2 with k = 4 and both of the PR2's arms
# (two_arms/pr2_2_k4.yaml, docs/geometry.md "Several arms"): example-robot-data's
# pr2.urdf and its MoveIt SRDF, the robot standing at the middle of the bar
# (no rail: both arms would move it), the torso at 0.20 m, the head at 0.
# The SRDF's left_arm and right_arm groups move (torso_lift_link ->
# *_wrist_roll_link, the tools *_gripper_tool_frame between the
# fingertips); their fingers frozen at the full opening, the pads sliding to
# the held object's width (pr2_1_real.geometry.yaml says why). The left arm
# serves customers 1 and 2 (y > 0), the right arm customers 3 and 4, both
# the prep area P1/P2 in front of the robot; objects change hands above the
# bar's middle (I). World frame = base_footprint (the floor).
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/pr2_description/urdf/pr2.urdf
  srdf: ../../robots/example-robot-data/robots/pr2_description/srdf/pr2.srdf
  fixed_joints: {torso_lift_joint: 0.20}
  arms:
    - name: left
      group: left_arm
      tool_link: l_gripper_tool_frame
      fixed_joints: {l_gripper_l_finger_joint: 0.535}
      fingers: {links: [l_gripper_l_finger_tip_link, l_gripper_r_finger_tip_link], max_opening: 0.09}
      # shoulder pan/lift, upper-arm roll, elbow, forearm roll, wrist flex/roll: out to the side
      home: [1.2, 0.0, 0.0, -1.8, 0.0, -1.0, 0.0]
      approach_from: [0.0, 0.188]     # the left shoulder
    - name: right
      group: right_arm
      tool_link: r_gripper_tool_frame
      fixed_joints: {r_gripper_l_finger_joint: 0.535}
      fingers: {links: [r_gripper_l_finger_tip_link, r_gripper_r_finger_tip_link], max_opening: 0.09}
      home: [-1.2, 0.0, 0.0, -1.8, 0.0, -1.0, 0.0]
      approach_from: [0.0, -0.188]
      grasp_shift: 0.05
obstacles:
  - {name: bar, box: [0.50, 2.4, 0.75], xyz: [0.65, 0.0, 0.375]}   # x 0.40 .. 0.90
  - {name: floor, box: [6.0, 6.0, 0.02], xyz: [0.0, 0.0, -0.02], padding: 0}
locations:             # on the bar top (z 0.75)
  P1: {xyz: [0.55, 0.12, 0.75]}
  P2: {xyz: [0.55, -0.12, 0.75]}
  C1A: {xyz: [0.55, 0.42, 0.75]}
  C1B: {xyz: [0.75, 0.28, 0.75]}
  C2A: {xyz: [0.55, 0.70, 0.75]}
  C2B: {xyz: [0.75, 0.56, 0.75]}
  C3A: {xyz: [0.55, -0.42, 0.75]}
  C3B: {xyz: [0.75, -0.28, 0.75]}
  C4A: {xyz: [0.55, -0.70, 0.75]}
  C4B: {xyz: [0.75, -0.56, 0.75]}
handoffs:
  I: {xyz: [0.60, 0.0, 0.90]}
objects:
  drink1: {cylinder: [0.035, 0.16], grasp_height: 0.05}
  drink2: {cylinder: [0.035, 0.16], grasp_height: 0.05}
  snack: {box: [0.09, 0.07, 0.16], grasp_height: 0.05}   # 0.07 across the fingers
  tipjar: {cylinder: [0.035, 0.16], grasp_height: 0.05}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: x       # the PR2 gripper's x points into the object
  closing_axis: y
  approach_direction: [1.0, 0.0]   # across the bar
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
