# Thesis Fig. 5.0.3-5.0.4: the controller's inertia model at 150 % of the true one.
description: >-
  Thesis Fig. 5.0.3-5.0.4: the same arm with the controller's inertia at 150 % of the true one (Mx
  = 150 % of the actual Mx): the arm gets about 1.5 times the commanded acceleration (damping
  ratio 1.22), so it stops at the target without overshoot, on a quasi-straight path. Same start
  and target as our fig3_1_3 (the fully compensated run), so the two compare directly. Kq (not in
  the caption) is 10 as in Fig. 3.1.3; it never acts on this path.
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
  compensation: {inertia: 1.5, coriolis: true, gravity: true, friction: true}
simulation:
  dt: 0.004
  duration: 10.0
  integrator: euler
success:
  tolerance: 0.002
