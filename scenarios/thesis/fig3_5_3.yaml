# Thesis Fig. 3.5.3: a target on a circle of radius 0.04 m at omega = 3.0 rad/s.
description: >-
  Thesis Fig. 3.5.3: the same circle (radius 0.04 m) at 3 rad/s is never intercepted: K = 4, B =
  4, M = 1 have a natural frequency of 2 rad/s, below the target's angular rate. The linear closed
  loop leaves a steady error of amplitude r w^2 / |K - w^2 + i B w| = 27.7 mm, far beyond the 2 mm
  tolerance. Same arm, start and circle centre as our fig3_5_2.
robot:
  model: planar2
start: [0.45, -0.05]
target:
  position: [0.30, 0.20]        # the circle's centre; the target starts at (0.34, 0.20)
  motion:
    type: circle
    radius: 0.04
    omega: 3.0                  # [rad/s]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
simulation:
  dt: 0.004
  duration: 30.0
  integrator: euler
success:
  tolerance: 0.002
