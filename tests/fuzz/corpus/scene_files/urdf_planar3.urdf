<?xml version="1.0"?>
<!-- A planar arm with three revolute joints about z; links 0.5, 0.4 and 0.3 m long. Collision
     spheres (radius 0.04, inside a 0.08 m wide link) every 0.1 m along each link. -->
<robot name="planar3">
  <link name="base"/>
  <link name="link1">
    <collision><origin xyz="0.05 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.25 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.35 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.45 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <link name="link2">
    <collision><origin xyz="0.05 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.25 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.35 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <link name="link3">
    <collision><origin xyz="0.05 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.15 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0.25 0 0"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="base"/><child link="link1"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="1" velocity="1"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/><child link="link2"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="1" velocity="1"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/><child link="link3"/>
    <origin xyz="0.4 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="1" velocity="1"/>
  </joint>
</robot>
