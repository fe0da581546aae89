# Thesis Fig. 4.4.1-4.4.2: elbow3 with actuator torque limits of 14 N m and Cartesian Rescaling.
description: >-
  Thesis Fig. 4.4.1-4.4.2: the 3-DOF elbow arm (K = 4, B = 4, W = 0, Kq = 10) with torque limits
  T1MAX = T2MAX = T3MAX = 14 N m and the Cartesian Rescaling Scheme, gravity on and compensated.
  One joint reaches its limit, the commanded Cartesian force is scaled along its own direction so
  that the other torques are recomputed and none exceeds its limit, and the tool moves on a
  straight line to the target in about 4 s. In the thesis the saturating joint is joint 3 (the
  elbow); with the arm of docs/arms.md it is joint 2 (the shoulder, which carries both
  links and most of the gravity load): joint 3 would saturate first only for a commanded
  acceleration above about 5 m/s^2, an error of more than 1.3 m at K = 4, which does not fit in
  the work volume (see docs/thesis-results.md). Our points: a long 0.68 m move from low and out to
  high and in, whose initial force asks the shoulder for more than 14 N m.
robot:
  model: elbow3
  payload: 0.0                  # W
  torque_limits: [14, 14, 14]   # T1MAX, T2MAX, T3MAX [N m]
start: [0.275, 0.476, 0.0]
target: [0.45, 0.0, 0.45]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 10.0     # Kq
  saturation: rescale
simulation:
  dt: 0.004
  duration: 8.0
  integrator: euler
success:
  tolerance: 0.002
