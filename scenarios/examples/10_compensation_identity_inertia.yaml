# No inertia model at all: Mx = I, tau = J^T F (+ the compensated bias terms).
description: >-
  elbow3 whose controller has no inertia model (inertia: none); gravity is still compensated.
robot:
  model: elbow3
  joint_stops: false   # without an inertia model the elbow swings past q3 = 0; no stop there
start: [0.30, 0.20, 0.25]
target: [0.50, -0.10, 0.35]
controller:
  compensation:
    inertia: none     # the word none: the identity instead of the arm's inertia
    gravity: true
