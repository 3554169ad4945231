name: point2d_thin_room
description: >
  The room of point2d_enclosed_goal for a point robot of radius 0.001: its obstacle region is
  the room's band of collision, [0.10, 0.70]^2 less (0.25, 0.55)^2, and the band is thin at two
  short stretches of its outer side (north, above x 0.255-0.277, to y 0.5612; east, beside y
  0.372-0.404, to x 0.5647). Between the surfaces of tests/data/point2d_enclosed_goal_chord.proof
  that certify tries: its own level's vertices are inside both stretches, its first shifted
  level meets free space at three vertices beside the east one, and the patch at its corner
  chord (with --patch-step 4) meets it above the north one; so certify must pull that shifted
  level back (tests/cli: certify-pulled-back). A fixture for certify, not a planning benchmark.
  Infeasible by construction: the band is closed.
expect: infeasible
twin: point2d_thin_room_open.yaml
robot:
  urdf: robots/point2d_tiny.urdf
  active_joints: [x, y]
obstacles:
  - {name: west, type: box, size: [0.1480, 0.5980, 0.2], pose: {xyz: [0.17500, 0.40000, 0]}}
  - {name: south, type: box, size: [0.5980, 0.1480, 0.2], pose: {xyz: [0.40000, 0.17500, 0]}}
  - {name: north_west, type: box, size: [0.1540, 0.1480, 0.2], pose: {xyz: [0.17800, 0.62500, 0]}}
  - {name: north_notch, type: box, size: [0.0220, 0.0092, 0.2], pose: {xyz: [0.26600, 0.55560, 0]}}
  - {name: north_east, type: box, size: [0.4220, 0.1480, 0.2], pose: {xyz: [0.48800, 0.62500, 0]}}
  - {name: east_south, type: box, size: [0.1480, 0.2710, 0.2], pose: {xyz: [0.62500, 0.23650, 0]}}
  - {name: east_notch, type: box, size: [0.0127, 0.0320, 0.2], pose: {xyz: [0.55735, 0.38800, 0]}}
  - {name: east_north, type: box, size: [0.1480, 0.2950, 0.2], pose: {xyz: [0.62500, 0.55150, 0]}}
start: [-0.6, -0.6]
goal: [0.4, 0.4]
