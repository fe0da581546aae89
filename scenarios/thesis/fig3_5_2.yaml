# Thesis Fig. 3.5.2: a target on a circle of radius 0.04 m at omega = 0.3 rad/s.
description: >-
  Thesis Fig. 3.5.2: the impedance controller (K = 4, B = 4, with target-velocity feed-forward)
  chases a target moving on a circle of radius 0.04 m at 0.3 rad/s and intercepts it at D1: the
  tracking error falls to about a millimetre. The linear closed loop e'' + B e' + K e = Xd''
  leaves a steady error of amplitude r w^2 / |K - w^2 + i B w| = 0.88 mm, within the 2 mm
  tolerance. The thesis does not print the points; we use the 2-DOF planar arm, starting 0.29 m
  from the target's start, and run 30 s (more than one 21 s period after the approach).
robot:
  model: planar2
start: [0.45, -0.05]
target:
  position: [0.30, 0.20]        # the circle's centre; the target starts at (0.34, 0.20)
  motion:
    type: circle
    radius: 0.04
    omega: 0.3                  # [rad/s]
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
