<?xml version="1.0"?>
<!-- A five-joint arm of the hobby kind (base yaw, three pitches, a wrist
     roll) with a two-finger parallel gripper, for scene init on arms of
     fewer than six joints (tests/sceneinit/robots_cli_test.cpp): it reaches
     a position and an approach direction but not every turn about it, so
     round objects are grasped at the turns its kinematics allow. Sizes of
     the order of the SO-100's. Written for ltlmp. -->
<robot name="five_joint_arm">
  <link name="base"><collision><origin xyz="0 0 0.03"/><geometry><box size="0.12 0.12 0.06"/></geometry></collision></link>
  <link name="turret"><collision><origin xyz="0 0 0.03"/><geometry><cylinder radius="0.035" length="0.06"/></geometry></collision></link>
  <link name="upper_arm"><collision><origin xyz="0 0 0.1"/><geometry><box size="0.04 0.04 0.16"/></geometry></collision></link>
  <link name="forearm"><collision><origin xyz="0.1 0 0"/><geometry><box size="0.16 0.035 0.035"/></geometry></collision></link>
  <link name="wrist"><collision><origin xyz="0.025 0 0"/><geometry><box size="0.03 0.03 0.03"/></geometry></collision></link>
  <link name="hand"><collision><origin xyz="0.02 0 0"/><geometry><box size="0.03 0.09 0.03"/></geometry></collision></link>
  <link name="left_finger"><collision><origin xyz="0.035 0.005 0"/><geometry><box size="0.05 0.01 0.02"/></geometry></collision></link>
  <link name="right_finger"><collision><origin xyz="0.035 -0.005 0"/><geometry><box size="0.05 0.01 0.02"/></geometry></collision></link>
  <joint name="base_yaw" type="revolute"><parent link="base"/><child link="turret"/><origin xyz="0 0 0.06"/><axis xyz="0 0 1"/><limit lower="-2.8" upper="2.8" effort="1" velocity="1"/></joint>
  <joint name="shoulder_pitch" type="revolute"><parent link="turret"/><child link="upper_arm"/><origin xyz="0 0 0.06"/><axis xyz="0 1 0"/><limit lower="-1.8" upper="1.8" effort="1" velocity="1"/></joint>
  <joint name="elbow_pitch" type="revolute"><parent link="upper_arm"/><child link="forearm"/><origin xyz="0 0 0.2"/><axis xyz="0 1 0"/><limit lower="-1.6" upper="2.6" effort="1" velocity="1"/></joint>
  <joint name="wrist_pitch" type="revolute"><parent link="forearm"/><child link="wrist"/><origin xyz="0.2 0 0"/><axis xyz="0 1 0"/><limit lower="-1.9" upper="1.9" effort="1" velocity="1"/></joint>
  <joint name="wrist_roll" type="revolute"><parent link="wrist"/><child link="hand"/><origin xyz="0.04 0 0"/><axis xyz="1 0 0"/><limit lower="-2.8" upper="2.8" effort="1" velocity="1"/></joint>
  <joint name="left_finger_joint" type="prismatic"><parent link="hand"/><child link="left_finger"/><origin xyz="0.035 0.0 0"/><axis xyz="0 1 0"/><limit lower="0" upper="0.035" effort="1" velocity="1"/></joint>
  <joint name="right_finger_joint" type="prismatic"><parent link="hand"/><child link="right_finger"/><origin xyz="0.035 0.0 0"/><axis xyz="0 -1 0"/><limit lower="0" upper="0.035" effort="1" velocity="1"/><mimic joint="left_finger_joint"/></joint>
</robot>
