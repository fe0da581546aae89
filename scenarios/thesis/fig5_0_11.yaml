# Thesis Fig. 5.0.11-5.0.12: the scene of 4.3.4 with friction in the joints that the controller
# does not compensate.
description: >-
  Thesis Fig. 5.0.11-5.0.12: the scene of Fig. 4.3.4 (Bo = 10) plus friction in every joint,
  Coulomb c = 0.05 and viscous v = 0.05, that the controller does not compensate (Fx = 0). The
  thesis: the trajectory is less smooth but the tool avoids the obstacle and reaches the target.
  Here the tool avoids the sphere, but uncompensated Coulomb friction leaves a dead band: near the
  target the attraction asks the base joint for less than c = 0.05 N m, the joint sticks, and the
  tool stops about 1.6 cm from the target, outside the 2 mm tolerance (see
  docs/thesis-results.md). The thesis does not print the points; ours (shared by fig4_2_4,
  fig4_3_4 and fig5_0_11): a 0.5 m move along -y whose straight line passes 1 cm above the
  sphere's centre, so the sphere lies squarely on the path.
robot:
  model: elbow3
  payload: 0.0                  # W
  friction: {viscous: 0.05, coulomb: 0.05}   # v [N m s/rad], c [N m], every joint
start: [0.40, 0.25, 0.27]
target: [0.40, -0.25, 0.25]
obstacles:
  - {center: [0.4, 0.0, 0.25], radius: 0.05}   # (X, Y, Z)s, Rs
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 5000, range: 0.05, damping: 10.0}   # Ko, R, Bo
  joint_limit_damping: 10.0     # Kq
  compensation: {inertia: 1.0, coriolis: true, gravity: true, friction: false}   # Fx = 0
simulation:
  dt: 0.004
  duration: 30.0
  integrator: euler
success:
  tolerance: 0.002
