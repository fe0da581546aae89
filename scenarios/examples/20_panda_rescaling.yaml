# Cartesian Rescaling for an arm from a file: a fast pose move of the bundled Panda whose command
# is beyond its effort limits for the first few tens of milliseconds (K = Ko = 400 /s^2: the
# wrist joints' 12 N m do not suffice). `saturation: rescale` scales the whole 6-D command, its
# null-space posture included, by one factor within every joint's limit, so the tool stays on the
# straight line and the rotation on its axis (rows flagged `rescaled`); with `saturation: none`
# the actuators would clip joint by joint and the tool would leave the line by millimetres
# (docs/schemes.md, Torque limits).
description: >-
  Panda: a fast move 0.28 m and 0.5 rad to a gripper-down pose with K = 400, its torques kept
  within the effort limits by Cartesian Rescaling of the whole 6-D command.
robot:
  model: panda
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}   # Franka's ready posture
target:
  position: [0.45, -0.15, 0.4]      # tool point [m], base frame (panda_link0)
  orientation: {rpy: [3.14159265, 0.3, 0.4]}   # tool z down, tilted 0.3 rad, yaw 0.4 rad [rad]
controller:
  stiffness: 400.0                  # K [1/s^2]
  damping: 40.0                     # B [1/s] (critically damped)
  orientation: {stiffness: 400.0, damping: 40.0}     # Ko [1/s^2], Bo [1/s]
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0}
  saturation: rescale               # none | rescale
simulation:
  dt: 0.002
  duration: 2.0
  integrator: rk4
success:
  tolerance: 0.002                  # [m]
  rotation_tolerance: 0.01          # [rad]
