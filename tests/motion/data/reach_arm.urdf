<?xml version="1.0"?>
<!-- A six-joint arm of boxes with a two-finger gripper, for the reachability
     tests (tests/motion/test_reach.cpp): its first joint turns only +-0.6 rad,
     so a location behind it is reachable only outside the limits. Written for
     ltlmp. -->
<robot name="reach_arm">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.16 0.16 0.1"/></geometry></collision></link>
  <link name="link1"><collision><origin xyz="0 0 0.1"/><geometry><cylinder radius="0.04" length="0.1"/></geometry></collision></link>
  <link name="link2"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.05 0.05"/></geometry></collision></link>
  <link name="link3"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.3 0.04 0.04"/></geometry></collision></link>
  <link name="link4"><collision><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.04 0.04"/></geometry></collision></link>
  <link name="link5"><collision><origin xyz="0.03 0 0"/><geometry><box size="0.06 0.04 0.04"/></geometry></collision></link>
  <link name="hand"><collision><origin xyz="0.02 0 0"/><geometry><box size="0.04 0.1 0.03"/></geometry></collision></link>
  <link name="left_finger"><collision><origin xyz="0.07 0.035 0"/><geometry><box size="0.06 0.01 0.02"/></geometry></collision></link>
  <link name="right_finger"><collision><origin xyz="0.07 -0.035 0"/><geometry><box size="0.06 0.01 0.02"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-0.6" upper="0.6" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0 0 0.15"/><axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="j5" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0.06 0 0"/><axis xyz="0 1 0"/><limit lower="-2.0" upper="2.0" effort="1" velocity="1"/></joint>
  <joint name="j6" type="revolute"><parent link="link5"/><child link="hand"/><origin xyz="0.06 0 0"/><axis xyz="1 0 0"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="left_finger_joint" type="fixed"><parent link="hand"/><child link="left_finger"/></joint>
  <joint name="right_finger_joint" type="fixed"><parent link="hand"/><child link="right_finger"/></joint>
  <joint name="tool" type="fixed"><parent link="hand"/><child link="tool"/><origin xyz="0.08 0 0"/></joint>
</robot>
