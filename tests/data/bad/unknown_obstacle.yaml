robot:
  urdf: ../../../scenes/robots/point2d/point2d.urdf
obstacles:
  - {name: ok, type: box, size: [0.1, 0.1, 0.1]}
  - {name: cone, type: cone, radius: 0.1}
start: [0, 0]
goal: [0.5, 0.5]
