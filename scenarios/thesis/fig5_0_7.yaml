# Thesis Fig. 5.0.7-5.0.8: no gravity compensation (Gx = 0).
description: >-
  Thesis Fig. 5.0.7-5.0.8: the 3-DOF elbow arm (K = 4, B = 4, W = 0, Kq = 5) whose controller does
  not compensate gravity (Gx = 0): the attraction of K = 4 per unit mass is far too weak to hold
  the arm up, so it falls away from its path and never reaches the target. The caption's points
  are (X, Y, Z)p = (0.5, 0.3, 0.35) and (X, Y, Z)H = (0.3, 0.2, 0.25); we start at P and aim at H.
  P is 0.6046 m from the shoulder, 4.6 mm beyond the reach of the arm of docs/arms.md (L2
  + L3 = 0.6 m), so our start is P pulled 1 cm toward the shoulder, (0.492, 0.295, 0.347). The arm
  falls through its stretched singularity (the damped inverse keeps the torques bounded) and hangs
  far below the target.
robot:
  model: elbow3
  payload: 0.0                  # W
  joint_stops: false            # as the thesis' plant: the falling arm passes q3 = 0
start: [0.492, 0.295, 0.347]
target: [0.3, 0.2, 0.25]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 5.0      # Kq
  compensation: {inertia: 1.0, coriolis: true, gravity: false, friction: true}   # Gx = 0
simulation:
  dt: 0.004
  duration: 10.0
  integrator: euler
success:
  tolerance: 0.002
