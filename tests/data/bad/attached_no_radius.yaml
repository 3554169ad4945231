robot:
  urdf: ../../../scenes/robots/point2d/point2d.urdf
  active_joints: [x, y]
  attached:
    body: [{center: [0, 0, 0]}]
start: [0, 0]
goal: [0.5, 0.5]
