robot:
  urdf: no/such/robot.urdf
start: [0, 0]
goal: [0.5, 0.5]
