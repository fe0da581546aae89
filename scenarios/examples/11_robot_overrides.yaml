# Every physical parameter of the built-in arm can be overridden under `robot:`; what is not
# given keeps the value of docs/arms.md.
description: >-
  A heavier elbow3 with a 0.5 kg payload, friction, its own limits and one unlimited joint.
robot:
  model: elbow3
  base_height: 0.20                 # L1 [m] (elbow3 only)
  links:                            # 3 entries for elbow3, each field optional
    - {mass: 2.5}                   # link 1: the vertical base link (height = base_height)
    - {length: 0.32, mass: 2.2, inertia: [0.001, 0.11, 0.11]}   # com follows: length / 2
    - {length: 0.30, mass: 1.8, com: 0.14}
  gravity: [0, 0, -9.81]            # [m/s^2], base frame
  payload: 0.5                      # [kg] point mass at the tool point
  friction:
    viscous: [0.05, 0.05, 0.02]     # [N m s/rad] per joint
    coulomb: 0.01                   # [N m], every joint
  joint_limits: [[-1.92, 1.92], [-0.47, 1.484], [-2.13, 0.0]]   # [rad], [min, max] per joint
  torque_limits: [14, null, 14]     # [N m]; null = that joint is unlimited
start: [0.30, 0.20, 0.30]
target: [0.50, -0.10, 0.25]
controller:
  joint_limit_damping: 10.0
  saturation: rescale
