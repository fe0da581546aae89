# Actuator torque limits and Cartesian Rescaling (thesis 3.4.1b): the commanded Cartesian force is
# scaled along its own direction until every joint torque is within its limit, so the path stays
# straight. With `saturation: none` the actuators clip instead and the path bends.
description: >-
  planar2 with torque limits of 3.0 and 1.4 N m; Cartesian Rescaling keeps the torques within
  them and the path straight (thesis Fig. 3.4.1b).
robot:
  model: planar2
  torque_limits: [3.0, 1.4]   # [N m] per joint; the actuators can never exceed them
start: [0.50, 0.10]
target: [0.10, 0.40]
controller:
  stiffness: 4.0
  damping: 4.0
  saturation: rescale         # none | rescale
