<?xml version="1.0"?>
<!-- The point robot with a third joint: a roll about the vertical axis through its sphere. The
     roll moves no collision geometry, so the tests use it for held (inert) joints. -->
<robot name="point2d_roll">
  <link name="world"/>
  <link name="carriage"/>
  <link name="hub"/>
  <link name="body">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.05"/></geometry>
    </collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/>
    <child link="carriage"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="y" type="prismatic">
    <parent link="carriage"/>
    <child link="hub"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <joint name="roll" type="revolute">
    <parent link="hub"/>
    <child link="body"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="1" velocity="1"/>
  </joint>
</robot>
