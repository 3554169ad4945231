<?xml version="1.0"?>
<!-- A point robot in the plane: two prismatic joints (x, y) carrying one sphere of radius 0.05.
     Its configuration space is the plane itself, which makes its scenes easy to draw. -->
<robot name="point2d">
  <link name="world"/>
  <link name="carriage"/>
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
    <child link="body"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
