# Thesis Fig. 5.0.9-5.0.10: viscous friction in the arm that the controller does not compensate.
description: >-
  Thesis Fig. 5.0.9-5.0.10: the 3-DOF elbow arm (K = 4, B = 4, W = 0, Kq = 5) with viscous
  friction v = 0.1 N m s/rad and no Coulomb friction (c = 0) in every joint, which the controller
  does not compensate (Fx = 0). The friction torque is not along the commanded force, so the path
  is not a straight line, and it slows the arm; the target is still reached (viscous friction
  vanishes at rest). Same start and target as our fig3_1_3 (the fully compensated run), so the two
  compare directly.
robot:
  model: elbow3
  payload: 0.0                  # W
  friction: {viscous: 0.1, coulomb: 0.0}   # v [N m s/rad], c [N m], every joint
start: [0.30, 0.20, 0.30]
target: [0.45, -0.05, 0.25]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 5.0     # Kq
  compensation: {inertia: 1.0, coriolis: true, gravity: true, friction: false}
simulation:
  dt: 0.004
  duration: 10.0
  integrator: euler
success:
  tolerance: 0.002
