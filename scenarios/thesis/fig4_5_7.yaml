# Thesis Fig. 4.5.7-4.5.8: the Surface Navigation Scheme takes elbow3 past two stacked spheres.
description: >-
  Thesis Fig. 4.5.7-4.5.8: the 3-DOF elbow arm (K = 4, B = 4, R = 0.05 m, W = 0, Ko = 5000, Bo =
  10, Kq = 10) and two overlapping spheres of radius 0.05 m stacked at (0.4, 0, 0.33) and (0.4, 0,
  0.27), with the Surface Navigation Scheme Ks = 1 (the caption's "Kc = 1"). The attraction pulls
  the tool into the concave seam between the spheres, where it is trapped; the SNS force drives it
  around them until the line of sight is free, and it bypasses both and reaches the target. The
  thesis does not print the points; ours are 0.25 m either side of the spheres along y, at the
  height of the seam (z = 0.30).
robot:
  model: elbow3
  payload: 0.0                  # W
start: [0.40, 0.25, 0.30]
target: [0.40, -0.25, 0.30]
obstacles:
  - {center: [0.4, 0.0, 0.33], radius: 0.05}   # (X, Y, Z)s1, Rs1
  - {center: [0.4, 0.0, 0.27], radius: 0.05}   # (X, Y, Z)s2, Rs2
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 5000, range: 0.05, damping: 10.0}   # Ko, R, Bo
  joint_limit_damping: 10.0     # Kq
  navigation: {gain: 1.0}       # Ks (Surface Navigation Scheme)
simulation:
  dt: 0.004
  duration: 20.0
  integrator: euler
success:
  tolerance: 0.002
