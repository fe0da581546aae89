# Thesis Fig. 4.3.4-4.3.5: as 4.2.4 with damping Bo = 10 in the repulsive field.
description: >-
  Thesis Fig. 4.3.4-4.3.5: the scene of Fig. 4.2.4 with damping Bo = 10 in the repulsive field (K
  = 4, B = 4, R = 0.05 m, W = 0, Kq = 10, Ko = 5000, sphere (0.4, 0, 0.25) of radius 0.05 m): the
  tool avoids the sphere without oscillation, further from it and slower than without damping (the
  thesis: within about 15 s), and reaches the target. The thesis does not print the points; ours
  (shared by fig4_2_4, fig4_3_4 and fig5_0_11): a 0.5 m move along -y whose straight line passes 1
  cm above the sphere's centre, so the sphere lies squarely on the path.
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
  repulsion: {gain: 5000, range: 0.05, damping: 10.0}   # Ko, R, Bo
  joint_limit_damping: 10.0     # Kq
simulation:
  dt: 0.004
  duration: 20.0
  integrator: euler
success:
  tolerance: 0.002
