# The example scene from the scene-format issue, verbatim but for the robot paths: scenes
# written elsewhere with these field names must load.
name: ur5_6dof_bottle
description: why this problem is infeasible (or feasible)
expect: infeasible            # or feasible
robot:
  urdf: ../../scenes/robots/ur5/ur5.urdf   # relative to this file
  spheres: ../../scenes/robots/ur5/spheres.yaml   # optional; else the URDF's sphere collision elements
  active_joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint]
  fixed_joints: {wrist_3_joint: 0.0}
  limits: {shoulder_pan_joint: [-3.1416, 3.1416]}   # optional overrides
obstacles:
  - {name: table, type: box, size: [1.2, 0.8, 0.05], pose: {xyz: [0.5, 0.0, -0.03], rpy: [0, 0, 0]}}
  - {name: post, type: cylinder, radius: 0.04, length: 0.6, pose: {xyz: [0.4, 0.3, 0.3], quat: [0, 0, 0, 1]}}  # quat is x y z w
  - {name: ball, type: sphere, radius: 0.1, pose: {xyz: [0.3, -0.3, 0.4]}}
start: [0.0, -1.57, 1.57, 0.0, 0.0]
goal:  [1.2, -0.8, 1.1, -0.3, 0.6]
