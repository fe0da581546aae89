# Thesis Fig. 5.0.1-5.0.2: the controller's inertia model at 50 % of the true one.
description: >-
  Thesis Fig. 5.0.1-5.0.2: the 3-DOF elbow arm under impedance control (K = 4, B = 4, W = 0) whose
  controller uses 50 % of the arm's true inertia (Mx = 50 % of the actual Mx); everything else is
  compensated exactly. The arm gets only about half the commanded acceleration, as if K and B were
  halved (damping ratio 0.71): it overshoots the target slightly, then stops there, on a
  quasi-straight path. Same start and target as our fig3_1_3 (the fully compensated run), so the
  two compare directly. Kq (not in the caption) is 10 as in Fig. 3.1.3; it never acts on this
  path.
robot:
  model: elbow3
  payload: 0.0                  # W
start: [0.30, 0.20, 0.30]
target: [0.45, -0.05, 0.25]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 10.0     # Kq
  compensation: {inertia: 0.5, coriolis: true, gravity: true, friction: true}
simulation:
  dt: 0.004
  duration: 10.0
  integrator: euler
success:
  tolerance: 0.002
