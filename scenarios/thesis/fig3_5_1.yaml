# Thesis Fig. 3.5.1: a target moving on a straight line, intercepted.
description: >-
  Thesis Fig. 3.5.1: the impedance controller with target-velocity feed-forward, F = K (Xd - X) +
  B (Xd' - X') with K = 4, B = 4, intercepts a target that starts at D0 and moves on a straight
  line; the tool meets it at D1 and then moves with it. The thesis does not print the points or
  the speed; we use the 2-DOF planar arm, a target starting 0.30 m from the tool and moving at 1.8
  cm/s, whose whole path over the 15 s stays well inside the reach.
robot:
  model: planar2
start: [0.45, -0.05]
target:
  position: [0.25, 0.17]        # D0, where the target is at t = 0
  motion:
    type: line
    velocity: [0.01, 0.015]     # [m/s]; at t = 15 s the target is at (0.40, 0.395)
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
simulation:
  dt: 0.004
  duration: 15.0
  integrator: euler
success:
  tolerance: 0.002
