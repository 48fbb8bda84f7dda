# Geometry of the Baxter case study (thesis Sec. 5.3) on the real Baxter:
# example-robot-data's baxter.urdf (torso and pedestal as collision meshes
# behind package:// URIs, the arms as cylinders, the electric gripper with
# its extended narrow fingers) and its MoveIt SRDF (disabled pairs, the
# state `neutral`). The right arm moves (base -> right_gripper, 7 joints);
# the left arm and the head stay at `neutral` (every joint 0: the left arm
# straight out at 45 deg to the left, z 0.32 .. 0.40, its gripper at
# (0.91, 1.10); it never passes over the table, which ends at y 0.40, and
# stays 0.48 m sideways from L1). Table and locations as in
# baxter.geometry.yaml: the real model's frames are the primitive model's
# (right_torso_arm_mount, right_s0; the real right_gripper is the primitive
# right_gripper_tool, 0.1577 m beyond right_hand). World frame = Baxter's
# base frame (the floor at z -0.93). Schema: docs/geometry.md.
packages: {example-robot-data: ../../robots/example-robot-data}
robot:
  urdf: ../../robots/example-robot-data/robots/baxter_description/urdf/baxter.urdf
  srdf: ../../robots/example-robot-data/robots/baxter_description/srdf/baxter_manipulation.srdf   # no arm group: base_link and tool_link below
  state: neutral         # every joint 0: the left arm, the head and the fingers frozen there
  base_link: base
  tool_link: right_gripper   # the electric gripper's endpoint, 3.5 mm short of the fingertips' far end
  # The finger links cannot be the sliding fingers: each carries a carriage box
  # (0.01 x 0.05 x 0.017 at its root) that crosses the closing axis. So the
  # finger joints are frozen wide open and the fingertip pads (the innermost
  # shapes, 0.048 m apart there) slide to the held object's width.
  fixed_joints: {r_gripper_l_finger_joint: 0.020833, r_gripper_r_finger_joint: -0.020833}
  fingers: {links: [r_gripper_l_finger_tip, r_gripper_r_finger_tip], max_opening: 0.048}
  home: [0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0]   # the right arm's "neutral" pose of the Baxter SDK
obstacles:
  - {name: table, box: [0.60, 1.40, 0.04], xyz: [0.72, -0.30, -0.20]}   # top 0.75 m above the floor
  - {name: floor, box: [4.0, 4.0, 0.02], xyz: [0.0, 0.0, -0.94], padding: 0}   # the pedestal stands on it
locations:             # on the table top (z -0.18), on an arc of radius 0.72 m about the right shoulder, yawed to face it (L1 further round)
  L1: {xyz: [0.647, 0.164, -0.18], yaw: 0.9}
  L2: {xyz: [0.749, -0.037, -0.18], yaw: 0.3134}
  L3: {xyz: [0.784, -0.259, -0.18], yaw: 0.0000}
  L4: {xyz: [0.749, -0.481, -0.18], yaw: -0.3134}
  L5: {xyz: [0.647, -0.682, -0.18], yaw: -0.6277}
  L6: {xyz: [0.487, -0.842, -0.18], yaw: -0.9431}
objects:               # narrower than baxter.yaml's: the narrow fingers open 0.048 m at most
  can: {cylinder: [0.02, 0.122], grasp_height: 0.08}   # above mid-height: the wrist clears the table by the padding
  snack: {box: [0.10, 0.04, 0.14]}   # 0.04 across the fingers
  tipjar: {cylinder: [0.022, 0.15]}
grasp:
  approach: side           # side grasps only, as this scene was laid out for (docs/geometry.md "Grasps")
  approach_axis: z       # the gripper's z points into the object
  closing_axis: y        # the fingers slide along y
  approach_from: [0.064, -0.259]   # side grasps along the ray from the right shoulder
  yaw_offsets_deg: [0, 15, -15, 30, -30]
  pregrasp_distance: 0.10
  lift: 0.05
