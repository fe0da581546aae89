# One spherical obstacle and the repulsion of thesis 4.2-4.3: inside the range R of the closest
# obstacle surface point Xo, Fo = Ko (r - R)^2 (X - Xo)/r - Bo Xdot.
description: >-
  elbow3 goes around a sphere of radius 5 cm that lies on its straight path (after thesis
  Fig. 4.3.4: R = 0.05, Ko = 5000, Bo = 10, Kq = 10).
robot:
  model: elbow3
start: [0.42, 0.20, 0.30]
target: [0.40, -0.20, 0.27]
obstacles:                      # spheres for elbow3: center [x, y, z] [m], radius [m]
  - {center: [0.4, 0.0, 0.25], radius: 0.05}
controller:
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 5000, range: 0.05, damping: 10.0}   # Ko, R [m], Bo
  joint_limit_damping: 10.0
