# A controller whose inertia model is 150 % of the plant's (thesis 5.0.3); everything else is
# compensated exactly. The plant is always the arm as specified.
description: >-
  elbow3 with the controller's inertia at 150 % of the true one: no overshoot, a quasi-straight
  path (thesis Fig. 5.0.3).
robot:
  model: elbow3
start: [0.30, 0.20, 0.25]
target: [0.50, -0.10, 0.35]
controller:
  joint_limit_damping: 10.0
  compensation:
    inertia: 1.5      # scale of the controller's inertia model; 0.5 for thesis Fig. 5.0.1
    coriolis: true
    gravity: true
    friction: true
