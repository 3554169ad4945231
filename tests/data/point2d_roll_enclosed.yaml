name: point2d_roll_enclosed
description: >
  point2d_enclosed_goal with a roll joint about the sphere's vertical axis (robots/point2d_roll.urdf):
  the roll moves no collision geometry, so the problem is that of x and y, infeasible by the
  same closed room.
expect: infeasible
twin: point2d_roll_open.yaml
robot:
  urdf: robots/point2d_roll.urdf
  active_joints: [x, y, roll]
obstacles:
  - {name: wall_south, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.175, 0]}}
  - {name: wall_north, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.625, 0]}}
  - {name: wall_west,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.175, 0.4, 0]}}
  - {name: wall_east,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.625, 0.4, 0]}}
start: [-0.6, -0.6, 0.5]
goal: [0.4, 0.4, -1.0]
