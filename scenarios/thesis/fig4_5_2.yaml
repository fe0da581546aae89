# Thesis Fig. 4.5.2-4.5.3: the trap of 4.3.2 left by the Coastal Navigation Scheme.
description: >-
  Thesis Fig. 4.5.2-4.5.3: the scene of Fig. 4.3.2 (Bo = 20) with the Coastal Navigation Scheme,
  Kc = 4. After the tool has rested at E for 2 s the trap is detected, attraction and repulsion
  are switched off and a force tangent to the closest obstacle drives the tool around the circles
  until the line of sight to the target is free; the impedance controller then takes it to the
  target (the thesis: within about 8 s; some oscillation when the scheme switches). No joint
  limits: the arm stretches out around the outer end of O2 and its elbow goes through the
  stretched pose (q2 < 0), which is why Fig. 4.6.1 adds dampers. The thesis does not print the
  points; ours (shared by fig4_3_1, fig4_3_2, fig4_5_2, fig4_6_1a and fig4_6_1): the tool starts
  above the two circles and the target lies straight below them, so the attraction pulls the tool
  into the concave seam between the circles, where the fields of O1, O2 and the attraction balance
  at E = (0.43, 0.116).
robot:
  model: planar2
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
  navigation: {gain: 4.0}          # Kc (Coastal Navigation Scheme)
simulation:
  dt: 0.004
  duration: 25.0
  integrator: euler
success:
  tolerance: 0.002
