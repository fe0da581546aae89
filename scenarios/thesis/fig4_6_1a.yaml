# Thesis Fig. 4.6.1, the comparison run: the scene of 4.5.2 with joint limits and no dampers.
description: >-
  Comparison run for thesis Fig. 4.6.1 (the thesis shows it in Fig. 4.5.3): the scene of Fig.
  4.5.2 (Kc = 4, Bo = 20) with a work volume that keeps the elbow bent (q2 in [0.3, 3.0]) and no
  joint-limit dampers (Kq = 0). To go around the obstacles the arm stretches and its elbow flips
  through q2 = 0, far outside the work volume; it still reaches the target. The thesis does not
  print the points; ours (shared by fig4_3_1, fig4_3_2, fig4_5_2, fig4_6_1a and fig4_6_1): the
  tool starts above the two circles and the target lies straight below them, so the attraction
  pulls the tool into the concave seam between the circles, where the fields of O1, O2 and the
  attraction balance at E = (0.43, 0.116).
robot:
  model: planar2
  joint_limits: [[-3.14159, 3.14159], [0.3, 3.0]]   # the work volume: the elbow stays bent
  joint_stops: false   # the thesis' plant has no mechanical stops: these limits are a work volume
start: [0.44, 0.30]
target: [0.42, -0.25]
obstacles:                      # O1, O2: two touching circles (caption of Fig. 4.3.1)
  - {center: [0.38, 0.04], radius: 0.05}
  - {center: [0.48, 0.04], radius: 0.05}
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 500, range: 0.1, damping: 20.0}   # Ko, R, Bo
  joint_limit_damping: 0.0          # Kq
  navigation: {gain: 4.0}          # Kc
simulation:
  dt: 0.004
  duration: 25.0
  integrator: euler
success:
  tolerance: 0.002
