robot:
  urdf: ../../../scenes/robots/point2d/point2d.urdf
start: [0, zero]
goal: [0.5, 0.5]
