<?xml version="1.0"?>
<!-- Schunk LWA4D kinematics (facts.md, from schunk_description lwa4d.urdf.xacro): pedestal 0.140 m, z offsets 0.240 (joint 1 to 2), 0.328 (3 to 4), 0.323 (5 to 6), 0.0824 (7 to flange); roll joints about z, pitch joints about y; limits as published. Collision spheres in spheres.yaml. -->
<robot name="lwa4d">
  <link name="arm_base_link"/>
  <link name="arm_1_link"/>
  <link name="arm_2_link"/>
  <link name="arm_3_link"/>
  <link name="arm_4_link"/>
  <link name="arm_5_link"/>
  <link name="arm_6_link"/>
  <link name="arm_7_link"/>
  <link name="arm_flange_link"/>
  <joint name="arm_1_joint" type="revolute">
    <parent link="arm_base_link"/><child link="arm_1_link"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/><child link="arm_2_link"/>
    <origin xyz="0 0 0.24" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.14" upper="2.14" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/><child link="arm_3_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/><child link="arm_4_link"/>
    <origin xyz="0 0 0.328" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.18" upper="2.18" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/><child link="arm_5_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/><child link="arm_6_link"/>
    <origin xyz="0 0 0.323" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.09" upper="2.09" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/><child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.96" upper="2.96" effort="100" velocity="1"/>
  </joint>
  <joint name="arm_flange_joint" type="fixed">
    <parent link="arm_7_link"/><child link="arm_flange_link"/>
    <origin xyz="0 0 0.0824" rpy="0 0 0"/>
  </joint>
</robot>
