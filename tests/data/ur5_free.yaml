# The UR5 model alone, all six joints active, no obstacles (the kinematics test).
robot:
  urdf: ../../scenes/robots/ur5/ur5.urdf
  spheres: ../../scenes/robots/ur5/spheres.yaml
start: [0, -1.57, 1.57, 0, 0, 0]
goal: [1.2, -0.8, 1.1, -0.3, 0.6, 0.1]
