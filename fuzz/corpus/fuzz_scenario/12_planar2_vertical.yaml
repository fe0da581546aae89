# planar2 moving in a vertical plane: gravity is the 2-vector in the arm's plane (thesis A.2.3.3).
description: >-
  planar2 as a vertical arm (gravity -9.81 m/s^2 along y), compensated by the controller.
robot:
  model: planar2
  gravity: [0, -9.81]               # [m/s^2] in the arm's plane; default [0, 0] (horizontal)
  joint_limits: [[-3.14159, 3.14159], [0.0, 3.0]]
start: [0.40, -0.20]
target: [0.15, 0.45]
