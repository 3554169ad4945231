robot:
  urdf: ../../../scenes/robots/planar3/planar3.urdf
  active_joints: [joint1, joint2]
start: [0, 0]
goal: [0.5, 0.5]
