# Friction in the plant that the controller does not cancel, and no Coriolis compensation
# either (after thesis 5.0.5 and 5.0.9).
description: >-
  elbow3 with viscous friction 0.1 N m s/rad in every joint, neither it nor the
  centrifugal/Coriolis terms compensated: the target is reached, not on a straight line.
robot:
  model: elbow3
  friction: {viscous: 0.1, coulomb: 0.0}   # one number for every joint, or a list of 3
start: [0.30, 0.20, 0.25]
target: [0.50, -0.10, 0.35]
controller:
  joint_limit_damping: 5.0
  compensation:
    coriolis: false
    friction: false
