name: point2d_thin_room_open
description: >
  point2d_thin_room with a door through its south band (x 0.35-0.45): feasible.
expect: feasible
robot:
  urdf: robots/point2d_tiny.urdf
  active_joints: [x, y]
obstacles:
  - {name: west, type: box, size: [0.1480, 0.5980, 0.2], pose: {xyz: [0.17500, 0.40000, 0]}}
  - {name: south_west, type: box, size: [0.2490, 0.1480, 0.2], pose: {xyz: [0.22550, 0.17500, 0]}}
  - {name: south_east, type: box, size: [0.2490, 0.1480, 0.2], pose: {xyz: [0.57450, 0.17500, 0]}}
  - {name: north_west, type: box, size: [0.1540, 0.1480, 0.2], pose: {xyz: [0.17800, 0.62500, 0]}}
  - {name: north_notch, type: box, size: [0.0220, 0.0092, 0.2], pose: {xyz: [0.26600, 0.55560, 0]}}
  - {name: north_east, type: box, size: [0.4220, 0.1480, 0.2], pose: {xyz: [0.48800, 0.62500, 0]}}
  - {name: east_south, type: box, size: [0.1480, 0.2710, 0.2], pose: {xyz: [0.62500, 0.23650, 0]}}
  - {name: east_notch, type: box, size: [0.0127, 0.0320, 0.2], pose: {xyz: [0.55735, 0.38800, 0]}}
  - {name: east_north, type: box, size: [0.1480, 0.2950, 0.2], pose: {xyz: [0.62500, 0.55150, 0]}}
start: [-0.6, -0.6]
goal: [0.4, 0.4]
