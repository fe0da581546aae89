# Thesis Fig. 4.3.1 (and curve a of 4.3.3): planar2 trapped between two obstacles, no damping in
# the repulsive field.
description: >-
  Thesis Fig. 4.3.1 and curve (a) of Fig. 4.3.3: the 2-DOF planar arm (K = 4, B = 4, R = 0.1 m, Ko
  = 500, Bo = 0, Kq = 0) moves toward a target behind two touching circular obstacles O1 (0.38,
  0.04) and O2 (0.48, 0.04) of radius 0.05 m. The resultant of attraction and repulsion brings it
  into a concave potential trap: without damping in the repulsive field it overshoots and
  oscillates about the local equilibrium E, settles there and never reaches the target. The thesis
  does not print the points; ours (shared by fig4_3_1, fig4_3_2, fig4_5_2, fig4_6_1a and
  fig4_6_1): the tool starts above the two circles and the target lies straight below them, so the
  attraction pulls the tool into the concave seam between the circles, where the fields of O1, O2
  and the attraction balance at E = (0.43, 0.116).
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
  repulsion: {gain: 500, range: 0.1, damping: 0.0}   # Ko, R, Bo
  joint_limit_damping: 0.0          # Kq
simulation:
  dt: 0.004
  duration: 20.0
  integrator: euler
success:
  tolerance: 0.002
