# A target moving on a straight line, Xd(t) = position + velocity t (thesis 3.5.1).
description: >-
  elbow3 intercepts a target that moves on a straight line at 2.2 cm/s.
robot:
  model: elbow3
start: [0.30, 0.20, 0.30]
target:
  position: [0.45, -0.15, 0.25]   # where the target is at t = 0 [m]
  motion:
    type: line
    velocity: [-0.01, 0.02, 0.0]  # [m/s]; the whole path must stay in the work volume
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 10.0
simulation:
  dt: 0.004
  duration: 15.0
