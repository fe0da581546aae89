# Thesis Fig. 3.1.3-3.1.4: elbow3 under Cartesian impedance, no obstacles.
description: >-
  Thesis Fig. 3.1.3-3.1.4: the 3-DOF elbow arm under Cartesian impedance control (K = 4, B = 4,
  payload W = 0, joint-limit dampers Kq = 10) moves on a straight line in 3-D and reaches the
  target in about 3.5 s with no oscillation of the tool, the joints or the torques. The thesis
  does not print the points; ours are 0.30 m apart, well inside the joint limits, with gravity on
  and fully compensated.
robot:
  model: elbow3
  payload: 0.0            # W
start: [0.30, 0.20, 0.30]
target: [0.45, -0.05, 0.25]
controller:
  type: impedance
  stiffness: 4.0          # K
  damping: 4.0            # B
  joint_limit_damping: 10.0   # Kq
  saturation: none
simulation:
  dt: 0.004
  duration: 8.0
  integrator: euler
success:
  tolerance: 0.002
