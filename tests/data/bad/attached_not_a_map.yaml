robot:
  urdf: ../../../scenes/robots/point2d/point2d.urdf
  attached: [{center: [0, 0, 0], radius: 0.1}]
  active_joints: [x, y]
start: [0, 0]
goal: [0.5, 0.5]
