name: point2d_roll_offset
description: >
  point2d_roll_enclosed holding a small sphere 0.03 off the roll axis: the roll now moves
  collision geometry, so a proof that holds it is not a proof of this scene.
expect: infeasible
robot:
  urdf: robots/point2d_roll.urdf
  active_joints: [x, y, roll]
  attached: {body: [{center: [0.03, 0, 0], radius: 0.01}]}
obstacles:
  - {name: wall_south, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.175, 0]}}
  - {name: wall_north, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.625, 0]}}
  - {name: wall_west,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.175, 0.4, 0]}}
  - {name: wall_east,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.625, 0.4, 0]}}
start: [-0.6, -0.6, 0.5]
goal: [0.4, 0.4, -1.0]
