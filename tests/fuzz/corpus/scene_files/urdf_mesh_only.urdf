<?xml version="1.0"?>
<robot name="mesh_only">
  <link name="world"/>
  <link name="body">
    <collision><geometry><mesh filename="body.stl"/></geometry></collision>
  </link>
  <joint name="x" type="prismatic">
    <parent link="world"/><child link="body"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>
