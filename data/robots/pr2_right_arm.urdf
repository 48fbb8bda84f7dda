<?xml version="1.0"?>
<!-- PR2's right arm on a base that slides along the bar (one prismatic joint
     along world y), collision primitives only. Kinematics from
     moveit/moveit_resources pr2_description (BSD); the boxes, cylinders and
     spheres replacing the meshes were fitted for ltlmp. The left arm is
     omitted (tucked, inside the torso box). See data/robots/README.md. -->
<robot name="pr2_right_arm">
  <link name="world"/>
  <link name="base_footprint"/>
  <joint name="base_y_joint" type="prismatic">
    <parent link="world"/><child link="base_footprint"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.2" upper="2.5" effort="100" velocity="0.5"/>
  </joint>
  <link name="base_link">
    <!-- body: 0.668 x 0.668, top 0.281 m above the floor -->
    <collision><origin xyz="0 0 0.0895" rpy="0 0 0"/><geometry><box size="0.668 0.668 0.281"/></geometry></collision>
    <!-- rear column, x -0.334 .. -0.255, up to 0.707 m -->
    <collision><origin xyz="-0.2945 0 0.443" rpy="0 0 0"/><geometry><box size="0.079 0.40 0.426"/></geometry></collision>
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.051" rpy="0 0 0"/>
  </joint>
  <link name="torso_lift_link">
    <collision><origin xyz="-0.15 0 -0.19" rpy="0 0 0"/><geometry><box size="0.40 0.53 0.82"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.739675" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.33" effort="10000" velocity="0.013"/>
  </joint>

  <link name="r_shoulder_pan_link">
    <collision><origin xyz="0 0 -0.05" rpy="0 0 0"/><geometry><cylinder radius="0.10" length="0.25"/></geometry></collision>
  </link>
  <joint name="r_shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="r_shoulder_pan_link"/>
    <origin xyz="0 -0.188 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.2854" upper="0.7146" effort="30" velocity="2.088"/>
  </joint>
  <link name="r_shoulder_lift_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.09"/></geometry></collision>
  </link>
  <joint name="r_shoulder_lift_joint" type="revolute">
    <parent link="r_shoulder_pan_link"/><child link="r_shoulder_lift_link"/>
    <origin xyz="0.1 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-0.5236" upper="1.3963" effort="30" velocity="2.082"/>
  </joint>
  <link name="r_upper_arm_roll_link">
    <collision><origin xyz="0.24 0 0" rpy="0 1.57079632679 0"/><geometry><cylinder radius="0.065" length="0.26"/></geometry></collision>
  </link>
  <joint name="r_upper_arm_roll_joint" type="revolute">
    <parent link="r_shoulder_lift_link"/><child link="r_upper_arm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-3.9" upper="0.8" effort="30" velocity="3.27"/>
  </joint>
  <link name="r_elbow_flex_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.07"/></geometry></collision>
  </link>
  <joint name="r_elbow_flex_joint" type="revolute">
    <parent link="r_upper_arm_roll_link"/><child link="r_elbow_flex_link"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.3213" upper="0.0" effort="30" velocity="3.3"/>
  </joint>
  <link name="r_forearm_roll_link">
    <collision><origin xyz="0.17 0 0" rpy="0 1.57079632679 0"/><geometry><cylinder radius="0.055" length="0.20"/></geometry></collision>
  </link>
  <joint name="r_forearm_roll_joint" type="continuous">
    <parent link="r_elbow_flex_link"/><child link="r_forearm_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit effort="30" velocity="3.6"/>
  </joint>
  <link name="r_wrist_flex_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><sphere radius="0.045"/></geometry></collision>
  </link>
  <joint name="r_wrist_flex_joint" type="revolute">
    <parent link="r_forearm_roll_link"/><child link="r_wrist_flex_link"/>
    <origin xyz="0.321 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="0.0" effort="10" velocity="3.078"/>
  </joint>
  <link name="r_wrist_roll_link"/>
  <joint name="r_wrist_roll_joint" type="continuous">
    <parent link="r_wrist_flex_link"/><child link="r_wrist_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit effort="10" velocity="3.6"/>
  </joint>
  <!-- Gripper as a palm box and two finger boxes (closing along y); the
       fingers are links of their own on prismatic joints, each sliding
       outwards along y (0 = the modelled gap, 0.085 m; upper limit 0.09 m
       apart, the PR2's opening; lower fully closed); ltlmp freezes them at 0
       in the robot model and a scenario's geometry.robot.fingers slides them
       (docs/geometry.md). -->
  <link name="r_gripper_palm_link">
    <collision><origin xyz="0.08 0 0" rpy="0 0 0"/><geometry><box size="0.09 0.09 0.05"/></geometry></collision>
  </link>
  <joint name="r_gripper_palm_joint" type="fixed">
    <parent link="r_wrist_roll_link"/><child link="r_gripper_palm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="r_gripper_l_finger_link">
    <collision><origin xyz="0.15 0.05 0" rpy="0 0 0"/><geometry><box size="0.06 0.015 0.025"/></geometry></collision>
  </link>
  <joint name="r_gripper_l_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_l_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.0425" upper="0.0025" effort="10" velocity="0.1"/>
  </joint>
  <link name="r_gripper_r_finger_link">
    <collision><origin xyz="0.15 -0.05 0" rpy="0 0 0"/><geometry><box size="0.06 0.015 0.025"/></geometry></collision>
  </link>
  <joint name="r_gripper_r_finger_joint" type="prismatic">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_r_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="-0.0425" upper="0.0025" effort="10" velocity="0.1"/>
  </joint>
  <link name="r_gripper_tool_frame"/>
  <joint name="r_gripper_tool_joint" type="fixed">
    <parent link="r_gripper_palm_link"/><child link="r_gripper_tool_frame"/>
    <origin xyz="0.18 0 0" rpy="0 0 0"/>
  </joint>
</robot>
