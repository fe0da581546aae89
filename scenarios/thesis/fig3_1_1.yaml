# Thesis Fig. 3.1.1-3.1.2: planar2 under Cartesian impedance, no obstacles.
description: >-
  Thesis Fig. 3.1.1-3.1.2: the 2-DOF planar arm under Cartesian impedance control (K = 4, B = 4,
  Kc = 0, Ko = 0) moves its tool point from I to D on a straight line, without overshoot or
  oscillation, in about 3.5 s. The thesis does not print I and D; ours are 0.32 m apart in the
  middle of the work volume (the critically damped error (1 + 2t) e^(-2t) of a 0.32 m move falls
  under the 2 mm tolerance at about 3.6 s).
robot:
  model: planar2
start: [0.50, 0.10]
target: [0.25, 0.30]
controller:
  type: impedance
  stiffness: 4.0          # K
  damping: 4.0            # B
  joint_limit_damping: 0.0
  saturation: none
simulation:
  dt: 0.004
  duration: 8.0
  integrator: euler
success:
  tolerance: 0.002
