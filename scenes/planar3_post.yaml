name: planar3_post
description: >
  The planar 3-DoF arm must swing its first joint from +1.0 to -1.0 rad. A post (a cylinder of
  radius 0.05 along z) stands at (0.25, 0, 0), on the first link's path at angle 0: whenever
  joint1 = 0 the link's sphere centred 0.25 m out sits on the post's axis, whatever joints 2 and
  3 do. joint1 is limited to [-2.5, 2.5], so it cannot go the other way round through +-pi; by
  continuity it must pass 0. Infeasible by construction.
expect: infeasible
twin: planar3_post_far.yaml
robot:
  urdf: robots/planar3/planar3.urdf
  active_joints: [joint1, joint2, joint3]
obstacles:
  - {name: post, type: cylinder, radius: 0.05, length: 0.4, pose: {xyz: [0.25, 0, 0]}}
start: [1.0, 0.0, 0.0]
goal: [-1.0, 0.0, 0.0]
