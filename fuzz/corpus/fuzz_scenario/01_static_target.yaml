# The smallest useful scenario: a planar arm, a static target, every other block at its default
# (impedance controller K = 4, B = 4; dt = 4 ms for 15 s; Euler; tolerance 2 mm).
description: >-
  planar2 moves its tool point to a static target on a straight line (thesis Fig. 3.1.1).
robot:
  model: planar2
start: [0.45, 0.10]     # tool point [m]; the joints come from inverse kinematics
target: [0.20, 0.35]    # a bare list: a static target [m]
