<?xml version="1.0"?>
<!-- A turntable under a planar arm, for the tests of continuous joints
     (docs/motion.md): `turn` is continuous about z (no limits: any angle),
     then three revolute joints about y as in data/robots/planar3.urdf,
     links 0.3 m. Written for ltlmp. -->
<robot name="turntable">
  <link name="base"><collision><origin xyz="0 0 -0.06"/><geometry><cylinder radius="0.08" length="0.02"/></geometry></collision></link>
  <link name="table"><collision><origin xyz="0 0 -0.03"/><geometry><cylinder radius="0.06" length="0.02"/></geometry></collision></link>
  <link name="link1"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.26 0.04 0.04"/></geometry></collision></link>
  <link name="link2"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.26 0.04 0.04"/></geometry></collision></link>
  <link name="link3"><collision><origin xyz="0.15 0 0"/><geometry><box size="0.26 0.04 0.04"/></geometry></collision></link>
  <link name="tool"/>
  <joint name="turn" type="continuous"><parent link="base"/><child link="table"/><origin xyz="0 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
  <joint name="j1" type="revolute"><parent link="table"/><child link="link1"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/><limit lower="-3.14159" upper="3.14159" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.3 0 0"/><axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="1" velocity="1"/></joint>
  <joint name="tool" type="fixed"><parent link="link3"/><child link="tool"/><origin xyz="0.3 0 0"/></joint>
</robot>
