name: planar3_post_far
description: >
  Feasible twin of planar3_post: the same post moved out to (1.05, 0, 0), beyond the first two
  links (0.9 m) but within the whole arm's reach (1.2 m): the arm folds its wrist and passes.
expect: feasible
robot:
  urdf: robots/planar3/planar3.urdf
  active_joints: [joint1, joint2, joint3]
obstacles:
  - {name: post, type: cylinder, radius: 0.05, length: 0.4, pose: {xyz: [1.05, 0, 0]}}
start: [1.0, 0.0, 0.0]
goal: [-1.0, 0.0, 0.0]
