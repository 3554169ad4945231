<?xml version="1.0"?>
<!-- A PackBot-style 5-DoF arm (no public kinematic data exists; these are our choices): turret yaw 0.25 m above the tracked chassis top, shoulder pitch, upper arm 0.45 m, elbow pitch, forearm 0.40 m, wrist pitch, 0.10 m to the wrist roll, 0.06 m to the tool frame. The chassis (0.70 x 0.52 x 0.18 m) is an obstacle of every packbot scene. Collision spheres in spheres.yaml. -->
<robot name="packbot">
  <link name="chassis_top"/>
  <link name="turret_link"/>
  <link name="upper_arm_link"/>
  <link name="forearm_link"/>
  <link name="wrist_link"/>
  <link name="gripper_link"/>
  <link name="tool_link"/>
  <joint name="turret_joint" type="revolute">
    <parent link="chassis_top"/><child link="turret_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="shoulder_joint" type="revolute">
    <parent link="turret_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1.6" upper="2.2" effort="100" velocity="1"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="0 0 0.45" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="100" velocity="1"/>
  </joint>
  <joint name="wrist_pitch_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_link"/>
    <origin xyz="0 0 0.4" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0" upper="2.0" effort="100" velocity="1"/>
  </joint>
  <joint name="wrist_roll_joint" type="revolute">
    <parent link="wrist_link"/><child link="gripper_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="100" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="gripper_link"/><child link="tool_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
</robot>
