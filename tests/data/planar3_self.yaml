# The planar arm with self-collision between its first and last links (and no obstacles).
expect: feasible
description: self-collision test robot
robot:
  urdf: ../../scenes/robots/planar3/planar3.urdf
  self_collision: [[link1, link3]]
start: [0, 0, 0]
goal: [0.5, 0.5, 0.5]
