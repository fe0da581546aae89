# Thesis Fig. 4.2.4-4.2.5: elbow3 goes around a sphere on its straight path, no damping in the
# repulsion.
description: >-
  Thesis Fig. 4.2.4-4.2.5: the 3-DOF elbow arm (K = 4, B = 4, W = 0, Kq = 10) with a repulsive
  field of range R = 0.05 m and Ko = 5000, without damping (Bo = 0), around a sphere of radius
  0.05 m at (0.4, 0, 0.25) that lies on the straight path: the tool avoids the sphere and reaches
  the target (the thesis: within about 8 s; some minor oscillation just before the avoidance), the
  joints within their limits. The thesis does not print the points; ours (shared by fig4_2_4,
  fig4_3_4 and fig5_0_11): a 0.5 m move along -y whose straight line passes 1 cm above the
  sphere's centre, so the sphere lies squarely on the path.
robot:
  model: elbow3
  payload: 0.0                  # W
start: [0.40, 0.25, 0.27]
target: [0.40, -0.25, 0.25]
obstacles:
  - {center: [0.4, 0.0, 0.25], radius: 0.05}   # (X, Y, Z)s, Rs
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 5000, range: 0.05, damping: 0.0}   # Ko, R, Bo
  joint_limit_damping: 10.0     # Kq
simulation:
  dt: 0.004
  duration: 20.0
  integrator: euler
success:
  tolerance: 0.002
