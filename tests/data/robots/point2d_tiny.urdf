<?xml version="1.0"?>
<!-- The point robot of scenes/robots/point2d with a sphere of radius 0.001 instead of 0.05: its
     obstacle region in the plane is the obstacles themselves, a hair larger, so a test scene can
     make a band of collision thinner than the larger sphere allows. -->
<robot name="point2d_tiny">
  <link name="world"/>
  <link name="carriage"/>
  <link name="body">
    <collision>
      <origin xyz="0 0 0"/>
      <geometry><sphere radius="0.001"/></geometry>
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
