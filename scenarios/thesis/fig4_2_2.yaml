# Thesis Fig. 4.2.2-4.2.3: planar2 goes around a circular obstacle on its straight path.
description: >-
  Thesis Fig. 4.2.2-4.2.3: the 2-DOF planar arm (K = 4, B = 4, Kc = 0, Kq = 0) with a repulsive
  field of range R = 0.1 m, Ko = 500 and damping Bo = 20 around a circular obstacle that lies on
  the straight path from I to D. The resultant of attraction and repulsion bends the path around
  the obstacle: the tool never touches it, reaches the target in about 11 s without oscillation,
  and the joints stay within their limits. The thesis prints neither the points nor the obstacle;
  ours: a 0.57 m move and a circle of radius 0.05 m whose centre is 2 cm off the straight line
  (exactly on it, the field would balance the attraction by symmetry).
robot:
  model: planar2
start: [0.50, 0.0]
target: [0.10, 0.40]
obstacles:
  - {center: [0.315, 0.215], radius: 0.05}
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 500, range: 0.1, damping: 20}   # Ko, R, Bo
  joint_limit_damping: 0.0
simulation:
  dt: 0.004
  duration: 20.0
  integrator: euler
success:
  tolerance: 0.002
