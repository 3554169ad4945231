# Collision spheres of our LWA4D model, inscribed in tubes around the link axes: radius 0.06
# for the base and shoulder modules, 0.05 for the upper arm, 0.045 for the forearm, 0.035 for
# the wrist; a 0.05 hand sphere 0.05 past the flange (the gripper's palm).
collision_spheres:
  arm_base_link:
    - {center: [0, 0, 0.07], radius: 0.06}
  arm_1_link:
    - {center: [0, 0, 0.0], radius: 0.06}
    - {center: [0, 0, 0.08], radius: 0.06}
    - {center: [0, 0, 0.16], radius: 0.06}
  arm_3_link:
    - {center: [0, 0, 0.0], radius: 0.06}
    - {center: [0, 0, 0.08], radius: 0.05}
    - {center: [0, 0, 0.164], radius: 0.05}
    - {center: [0, 0, 0.246], radius: 0.05}
  arm_5_link:
    - {center: [0, 0, 0.0], radius: 0.05}
    - {center: [0, 0, 0.08], radius: 0.045}
    - {center: [0, 0, 0.16], radius: 0.045}
    - {center: [0, 0, 0.24], radius: 0.045}
  arm_7_link:
    - {center: [0, 0, 0.0], radius: 0.035}
    - {center: [0, 0, 0.04], radius: 0.035}
  arm_flange_link:
    - {center: [0, 0, 0.05], radius: 0.05}
