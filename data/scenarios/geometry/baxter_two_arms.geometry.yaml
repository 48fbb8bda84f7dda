# Geometry of the two-arm Baxter scenes (data/scenarios/two_arms/baxter_*.yaml,
# docs/geometry.md "Arms"): example-robot-data's baxter.urdf and SRDF (as in
# baxter_real.geometry.yaml), both arms moving, each its own chain from the
# base to its electric gripper's endpoint, the head at `neutral`. A table
# 1.8 m wide in front of the robot; its left end only the left arm reaches,
# its right end only the right one; the arms hand objects over above its
# middle (H), the grippers facing each other, the left one grasping 0.08 m
# above an object's bottom and the right one 0.07 m higher, so that the two
# grippers pass above one another. Each side has two more spots (C, E; D, F)
# for each arm's own deliveries. World frame = Baxter's base frame.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/baxter_description/urdf/baxter.urdf
  srdf: ../../robots/example-robot-data/robots/baxter_description/srdf/baxter_manipulation.srdf
  state: neutral
  base_link: base
  # Finger joints frozen wide open; the fingertip pads slide to the held
  # object's width (baxter_real.geometry.yaml says why).
  fixed_joints: {r_gripper_l_finger_joint: 0.020833, r_gripper_r_finger_joint: -0.020833,
                 l_gripper_l_finger_joint: 0.020833, l_gripper_r_finger_joint: -0.020833}
  arms:
    - name: left
      tool_link: left_gripper
      fingers: {links: [l_gripper_l_finger_tip, l_gripper_r_finger_tip], max_opening: 0.048}
      home: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]   # the Baxter SDK's "neutral" pose
      approach_from: [0.064, 0.259]                    # the left shoulder
    - name: right
      tool_link: right_gripper
      fingers: {links: [r_gripper_l_finger_tip, r_gripper_r_finger_tip], max_opening: 0.048}
      home: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]
      approach_from: [0.064, -0.259]                   # the right shoulder
      grasp_shift: 0.07
obstacles:
  - {name: table, box: [0.60, 1.80, 0.04], xyz: [0.72, 0.0, -0.20]}   # top 0.75 m above the floor
  - {name: floor, box: [4.0, 4.0, 0.02], xyz: [0.0, 0.0, -0.94], padding: 0}
locations:
  A: {xyz: [0.55, 0.80, -0.18], yaw: 0.8}    # the left end: out of the right arm's reach
  B: {xyz: [0.55, -0.80, -0.18], yaw: -0.8}  # the right end: out of the left arm's reach
  C: {xyz: [0.80, 0.45, -0.18], yaw: 0.4}    # the left side, front and back
  D: {xyz: [0.80, -0.45, -0.18], yaw: -0.4}  # the right side, front and back
  E: {xyz: [0.55, 0.45, -0.18], yaw: 0.6}
  F: {xyz: [0.55, -0.45, -0.18], yaw: -0.6}
handoffs:
  H: {xyz: [0.68, 0.0, 0.0]}                 # above the middle of the table, the object's bottom 0.18 m above it
objects:
  bottle: {cylinder: [0.02, 0.22], grasp_height: 0.08}   # the right arm holds it 0.15 m up (grasp_shift)
  cup: {cylinder: [0.02, 0.20], grasp_height: 0.08}      # as tall as the bottle: the wrist clears the table
  can: {cylinder: [0.02, 0.20], grasp_height: 0.08}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: z
  closing_axis: y
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
