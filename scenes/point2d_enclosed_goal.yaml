name: point2d_enclosed_goal
description: >
  The point robot (a sphere of radius 0.05 moving in the plane z = 0) must reach a goal inside a
  closed square room. The four walls (boxes 0.05 thick, overlapping at the corners) form a closed
  annulus around the goal; any continuous path from the start, outside, to the goal, inside, must
  cross it, and there the sphere meets a wall. Infeasible by construction.
expect: infeasible
twin: point2d_open_goal.yaml
robot:
  urdf: robots/point2d/point2d.urdf
  active_joints: [x, y]
obstacles:
  - {name: wall_south, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.175, 0]}}
  - {name: wall_north, type: box, size: [0.5, 0.05, 0.2], pose: {xyz: [0.4, 0.625, 0]}}
  - {name: wall_west,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.175, 0.4, 0]}}
  - {name: wall_east,  type: box, size: [0.05, 0.5, 0.2], pose: {xyz: [0.625, 0.4, 0]}}
start: [-0.6, -0.6]
goal: [0.4, 0.4]
