# The conclusions' sampling-time claim: the 5.0.5 case at dt = 1 ms.
description: >-
  Thesis chapter 6 (conclusions): a shorter sampling time gives a path closer to a straight line
  when some terms are not compensated. This is fig5_0_5 (Vx = 0, K = 4, B = 4, Kq = 5) with the
  sampling time, and the Euler step, at 1 ms.
robot:
  model: elbow3
  payload: 0.0                  # W
start: [0.30, 0.20, 0.30]
target: [0.45, -0.05, 0.25]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 5.0     # Kq
  compensation: {inertia: 1.0, coriolis: false, gravity: true, friction: true}
simulation:
  dt: 0.001
  duration: 10.0
  integrator: euler
success:
  tolerance: 0.002
