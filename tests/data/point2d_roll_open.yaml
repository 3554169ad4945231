name: point2d_roll_open
description: >
  Feasible twin of point2d_roll_enclosed: the east wall has a door 0.2 wide.
expect: feasible
robot:
  urdf: robots/point2d_roll.urdf
  active_joints: [x, y, roll]
obstacles:
  - {name: wall_south, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.175, 0]}}
  - {name: wall_north, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.625, 0]}}
  - {name: wall_west,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.175, 0.4, 0]}}
  - {name: wall_east_lower, type: box, size: [0.05, 0.15, 0.2], pose: {xyz: [0.625, 0.225, 0]}}
  - {name: wall_east_upper, type: box, size: [0.05, 0.15, 0.2], pose: {xyz: [0.625, 0.575, 0]}}
start: [-0.6, -0.6, 0.5]
goal: [0.4, 0.4, -1.0]
