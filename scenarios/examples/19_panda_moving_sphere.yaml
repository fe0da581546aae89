# A moving obstacle (docs/whole-arm.md): while the bundled Panda reaches in front of it, a ball
# (radius 5 cm) flies across at 0.2 m/s just above the forearm. The repulsion of every link acts
# on the distance's rate relative to the ball (its damper brakes only an approach), so the
# forearm ducks as the ball passes and the arm then settles on its target. Without
# `controller.repulsion` the ball passes 2.7 cm deep through the forearm.
description: >-
  Panda reaches in front of it while a ball moving at 0.2 m/s crosses over its forearm; the arm
  ducks under the ball and reaches the target after it has passed.
robot:
  model: panda
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}   # Franka's "ready" posture [rad]
target: [0.45, 0.15, 0.40]          # tool point [m], base frame (panda_link0)
obstacles:
  - {center: [0.05, -0.4, 0.79], radius: 0.05, velocity: [0, 0.2, 0]}   # [m], [m/s]
controller:
  stiffness: 9.0                    # K [1/s^2]
  damping: 6.0                      # B [1/s]
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
  repulsion: {gain: 3000, range: 0.05, damping: 10}   # Ko [1/(m s^2)], R [m], Bo [1/s], every link
simulation:
  dt: 0.002
  duration: 6.0
success:
  tolerance: 0.002
