# A target on a circle in the plane z = const around `position` (thesis 3.5.2):
# Xd(t) = position + radius (cos(omega t), sin(omega t), 0).
description: >-
  elbow3 tracks a target on a 4 cm circle at 0.3 rad/s; the tracking error falls to about a
  millimetre.
robot:
  model: elbow3
start: [0.30, 0.20, 0.30]
target:
  position: [0.45, 0.0, 0.25]   # the circle's centre [m]
  motion:
    type: circle
    radius: 0.04                # [m], > 0
    omega: 0.3                  # [rad/s], any sign
controller:
  joint_limit_damping: 10.0
simulation:
  duration: 30.0
