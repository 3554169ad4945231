# Collision spheres of our PackBot-style arm, inscribed in tubes around the link axes: 0.07 for
# the turret, 0.045 for the upper arm, 0.04 for the forearm, 0.035 for the wrist, and a 0.05
# sphere 0.05 past the tool frame for the gripper.
collision_spheres:
  turret_link:
    - {center: [0, 0, 0.07], radius: 0.07}
  upper_arm_link:
    - {center: [0, 0, 0.0], radius: 0.045}
    - {center: [0, 0, 0.09], radius: 0.045}
    - {center: [0, 0, 0.18], radius: 0.045}
    - {center: [0, 0, 0.27], radius: 0.045}
    - {center: [0, 0, 0.36], radius: 0.045}
  forearm_link:
    - {center: [0, 0, 0.0], radius: 0.04}
    - {center: [0, 0, 0.08], radius: 0.04}
    - {center: [0, 0, 0.16], radius: 0.04}
    - {center: [0, 0, 0.24], radius: 0.04}
    - {center: [0, 0, 0.32], radius: 0.04}
  wrist_link:
    - {center: [0, 0, 0.0], radius: 0.035}
  gripper_link:
    - {center: [0, 0, 0.02], radius: 0.035}
  tool_link:
    - {center: [0, 0, 0.05], radius: 0.05}
