# Thesis Fig. 4.5.5-4.5.6: the Surface Navigation Scheme gets elbow3 out of the trap in front of
# a sphere with the target straight behind it.
description: >-
  Thesis Fig. 4.5.5-4.5.6: the 3-DOF elbow arm (K = 4, B = 4, R = 0.05 m, W = 0, Ko = 5000, Bo =
  10) in front of a sphere of radius 0.08 m at (0.4, 0, 0.25), with the Surface Navigation Scheme
  Ks = 1 (the caption's "Kc = 1"). Start, sphere centre and target are on one line, so attraction
  and repulsion balance in front of the sphere: a trap. After 2 s at rest there it is detected,
  attraction and repulsion are switched off and the SNS force Ks Vs/|Vs| drives the tool around
  the sphere until the line of sight to the target is free; the impedance controller then takes it
  to the target. The thesis does not print the points; ours are 0.25 m either side of the centre
  along y. Kq (not in this caption) is 10, as in the other elbow3 captions of chapter 4. With the
  target exactly behind the sphere the SNS tangent is defined only by the sub-millimetre drift of
  the Euler-integrated arm off the line; that drift picks the side (here toward the base) and the
  scheme does not stall.
robot:
  model: elbow3
  payload: 0.0                  # W
start: [0.40, 0.25, 0.25]
target: [0.40, -0.25, 0.25]
obstacles:
  - {center: [0.4, 0.0, 0.25], radius: 0.08}   # (X, Y, Z)s, Rs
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
