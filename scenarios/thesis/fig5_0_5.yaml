# Thesis Fig. 5.0.5-5.0.6: no centrifugal/Coriolis compensation (Vx = 0).
description: >-
  Thesis Fig. 5.0.5-5.0.6: the 3-DOF elbow arm (K = 4, B = 4, W = 0, Kq = 5) whose controller
  leaves out the centrifugal and Coriolis terms (Vx = 0, with the J' q' term of the decoupling).
  The terms grow with the speed, so the path bows away from the straight line in mid-move and
  straightens as the arm slows; the target is still reached. Same start and target as our fig3_1_3
  (the fully compensated run), so the two compare directly.
robot:
  model: elbow3
  payload: 0.0                  # W
start: [0.30, 0.20, 0.30]
target: [0.45, -0.05, 0.25]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 5.0     # Kq
  compensation: {inertia: 1.0, coriolis: false, gravity: true, friction: true}
simulation:
  dt: 0.004
  duration: 10.0
  integrator: euler
success:
  tolerance: 0.002
