robot:
  urdf: ../../../scenes/robots/point2d/point2d.urdf
obstacle:
  - {name: box, type: box, size: [0.1, 0.1, 0.1]}
start: [0, 0]
goal: [0.5, 0.5]
