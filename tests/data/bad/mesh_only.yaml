robot:
  urdf: mesh_only.urdf
start: [0]
goal: [0.5]
