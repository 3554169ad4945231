name: malformed
robot: {urdf: ../../../scenes/robots/point2d/point2d.urdf
start: [0, 0]
