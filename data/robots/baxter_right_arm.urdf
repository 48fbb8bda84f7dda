<?xml version="1.0"?>
<!-- Baxter's right arm on its body, fixed base, collision primitives only.
     Kinematics and collision cylinders from RethinkRobotics/baxter_common
     (BSD-3); torso, pedestal and gripper are boxes fitted for ltlmp.
     See data/robots/README.md. -->
<robot name="baxter_right_arm">
  <link name="base"/>
  <link name="torso">
    <collision><origin xyz="-0.01 0 0.406" rpy="0 0 0"/><geometry><box size="0.40 0.36 0.94"/></geometry></collision>
  </link>
  <link name="pedestal">
    <!-- A box fitted to the whole pedestal mesh (0.92 x 0.83 x 0.86 about
         (-0.04, 0, -0.49)) would swallow the space in front of the robot at
         table height: a column under the torso plus the feet at the floor. -->
    <collision><origin xyz="-0.04 0 -0.44" rpy="0 0 0"/><geometry><box size="0.34 0.34 0.76"/></geometry></collision>
    <collision><origin xyz="-0.04 0 -0.87" rpy="0 0 0"/><geometry><box size="0.92 0.83 0.10"/></geometry></collision>
  </link>
  <joint name="torso_t0" type="fixed"><parent link="base"/><child link="torso"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>
  <joint name="pedestal_fixed" type="fixed"><parent link="torso"/><child link="pedestal"/><origin xyz="0 0 0" rpy="0 0 0"/></joint>

  <link name="right_arm_mount"/>
  <joint name="right_torso_arm_mount" type="fixed">
    <parent link="torso"/><child link="right_arm_mount"/>
    <origin xyz="0.024645 -0.219645 0.118588" rpy="0 0 -0.7854"/>
  </joint>

  <link name="right_upper_shoulder">
    <collision><origin xyz="0 0 0.1361" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.2722"/></geometry></collision>
  </link>
  <joint name="right_s0" type="revolute">
    <parent link="right_arm_mount"/><child link="right_upper_shoulder"/>
    <origin xyz="0.055695 0 0.011038" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.70168" upper="1.70168" effort="50" velocity="1.5"/>
  </joint>

  <link name="right_lower_shoulder">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <joint name="right_s1" type="revolute">
    <parent link="right_upper_shoulder"/><child link="right_lower_shoulder"/>
    <origin xyz="0.069 0 0.27035" rpy="-1.57079632679 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.147" upper="1.047" effort="100" velocity="1.5"/>
  </joint>

  <link name="right_upper_elbow">
    <collision><origin xyz="0 0 -0.0535" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.107"/></geometry></collision>
  </link>
  <joint name="right_e0" type="revolute">
    <parent link="right_lower_shoulder"/><child link="right_upper_elbow"/>
    <origin xyz="0.102 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/>
    <limit lower="-3.05418" upper="3.05418" effort="50" velocity="1.5"/>
  </joint>
  <link name="right_upper_elbow_visual">
    <collision><origin xyz="0 0 0.1365" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.273"/></geometry></collision>
  </link>
  <joint name="right_e0_fixed" type="fixed">
    <parent link="right_lower_shoulder"/><child link="right_upper_elbow_visual"/>
    <origin xyz="0.107 0 0" rpy="1.57079632679 0 1.57079632679"/>
  </joint>

  <link name="right_lower_elbow">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.10"/></geometry></collision>
  </link>
  <joint name="right_e1" type="revolute">
    <parent link="right_upper_elbow"/><child link="right_lower_elbow"/>
    <origin xyz="0.069 0 0.26242" rpy="-1.57079632679 -1.57079632679 0"/><axis xyz="0 0 1"/>
    <limit lower="-0.05" upper="2.618" effort="50" velocity="1.5"/>
  </joint>

  <link name="right_upper_forearm">
    <collision><origin xyz="0 0 -0.044" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.088"/></geometry></collision>
  </link>
  <joint name="right_w0" type="revolute">
    <parent link="right_lower_elbow"/><child link="right_upper_forearm"/>
    <origin xyz="0.10359 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
  </joint>
  <link name="right_upper_forearm_visual">
    <collision><origin xyz="0 0 0.136" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.272"/></geometry></collision>
  </link>
  <joint name="right_w0_fixed" type="fixed">
    <parent link="right_lower_elbow"/><child link="right_upper_forearm_visual"/>
    <origin xyz="0.088 0 0" rpy="1.57079632679 0 1.57079632679"/>
  </joint>

  <link name="right_lower_forearm">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.10"/></geometry></collision>
  </link>
  <joint name="right_w1" type="revolute">
    <parent link="right_upper_forearm"/><child link="right_lower_forearm"/>
    <origin xyz="0.01 0 0.2707" rpy="-1.57079632679 -1.57079632679 0"/><axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="2.094" effort="15" velocity="4.0"/>
  </joint>

  <link name="right_wrist">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.165"/></geometry></collision>
  </link>
  <joint name="right_w2" type="revolute">
    <parent link="right_lower_forearm"/><child link="right_wrist"/>
    <origin xyz="0.115975 0 0" rpy="1.57079632679 0 1.57079632679"/><axis xyz="0 0 1"/>
    <limit lower="-3.059" upper="3.059" effort="15" velocity="4.0"/>
  </joint>

  <link name="right_hand">
    <collision><origin xyz="0 0 -0.0232" rpy="0 0 0"/><geometry><cylinder radius="0.04" length="0.0464"/></geometry></collision>
  </link>
  <joint name="right_hand" type="fixed">
    <parent link="right_wrist"/><child link="right_hand"/>
    <origin xyz="0 0 0.11355" rpy="0 0 0"/>
  </joint>

  <!-- Electric gripper as three boxes: palm, two fingers (closing along y).
       The fingers are links of their own on prismatic joints, each sliding
       outwards along y (0 = the modelled gap, 0.075 m; upper limit 0.11 m
       apart, lower fully closed); ltlmp freezes them at 0 in the robot model
       and a scenario's geometry.robot.fingers slides them (docs/geometry.md). -->
  <link name="right_gripper">
    <collision><origin xyz="0 0 0.015" rpy="0 0 0"/><geometry><box size="0.04 0.10 0.03"/></geometry></collision>
  </link>
  <joint name="right_endpoint" type="fixed">
    <parent link="right_hand"/><child link="right_gripper"/>
    <origin xyz="0 0 0.025" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_l_finger">
    <collision><origin xyz="0 0.045 0.075" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.11"/></geometry></collision>
  </link>
  <joint name="right_gripper_l_finger_joint" type="prismatic">
    <parent link="right_gripper"/><child link="right_gripper_l_finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-0.0375" upper="0.0175" effort="10" velocity="0.1"/>
  </joint>
  <link name="right_gripper_r_finger">
    <collision><origin xyz="0 -0.045 0.075" rpy="0 0 0"/><geometry><box size="0.015 0.015 0.11"/></geometry></collision>
  </link>
  <joint name="right_gripper_r_finger_joint" type="prismatic">
    <parent link="right_gripper"/><child link="right_gripper_r_finger"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/><limit lower="-0.0375" upper="0.0175" effort="10" velocity="0.1"/>
  </joint>
  <!-- Tool point between the fingertips, 0.1577 m beyond right_hand. -->
  <link name="right_gripper_tool"/>
  <joint name="right_gripper_tool" type="fixed">
    <parent link="right_gripper"/><child link="right_gripper_tool"/>
    <origin xyz="0 0 0.1327" rpy="0 0 0"/>
  </joint>
</robot>
