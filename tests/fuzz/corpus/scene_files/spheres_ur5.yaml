# Collision spheres of our UR5 model (cuRobo's format: centre in the link frame, metres). Each
# link frame is the DH frame before the link's offset, rotated by its joint; the link body runs
# along the next joint's origin (x by a_i, z by d_i). The spheres are inscribed in tubes of
# radius 0.06 (shoulder), 0.055 (upper arm), 0.045 (forearm) and 0.04 (wrist) around the DH
# segments: our model of the arm's body, smaller than the real castings, so that a collision of
# a sphere is a collision of the robot. The tool carries a 0.05 hand sphere 0.05 past the flange.
collision_spheres:
  shoulder_link:
    - {center: [0, 0, 0.0], radius: 0.06}
    - {center: [0, 0, 0.0445], radius: 0.06}
    - {center: [0, 0, 0.089159], radius: 0.06}
  upper_arm_link:
    - {center: [0.0, 0, 0], radius: 0.055}
    - {center: [-0.085, 0, 0], radius: 0.055}
    - {center: [-0.17, 0, 0], radius: 0.055}
    - {center: [-0.255, 0, 0], radius: 0.055}
    - {center: [-0.34, 0, 0], radius: 0.055}
    - {center: [-0.425, 0, 0], radius: 0.055}
  forearm_link:
    - {center: [-0.065, 0, 0], radius: 0.045}
    - {center: [-0.13, 0, 0], radius: 0.045}
    - {center: [-0.196, 0, 0], radius: 0.045}
    - {center: [-0.262, 0, 0], radius: 0.045}
    - {center: [-0.327, 0, 0], radius: 0.045}
    - {center: [-0.39225, 0, 0], radius: 0.045}
  wrist_1_link:
    - {center: [0, 0, 0.055], radius: 0.04}
    - {center: [0, 0, 0.10915], radius: 0.04}
  wrist_2_link:
    - {center: [0, 0, 0.047], radius: 0.04}
    - {center: [0, 0, 0.09465], radius: 0.04}
  wrist_3_link:
    - {center: [0, 0, 0.041], radius: 0.04}
  tool0:
    - {center: [0, 0, 0.05], radius: 0.05}
