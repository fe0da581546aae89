# Two overlapping-range obstacles that trap the arm, and the Coastal Navigation Scheme that gets
# it out (thesis 4.5.2). Navigation needs repulsion: a trap is an equilibrium inside an
# obstacle's range.
description: >-
  planar2 is trapped in front of two circles (thesis Fig. 4.3.2) until the Coastal Navigation
  Scheme (Kc = 4) drives it around them to the target (Fig. 4.5.2).
robot:
  model: planar2
start: [0.25, 0.04]
target: [0.58, 0.04]
obstacles:                      # circles in the arm's plane for planar2
  - {center: [0.38, 0.04], radius: 0.05}
  - {center: [0.48, 0.04], radius: 0.05}
controller:
  repulsion: {gain: 500, range: 0.1, damping: 20}
  navigation:
    gain: 4.0          # Kc (planar2) / Ks (elbow3) [m/s^2]
    trap_speed: 0.025  # optional: slower than this [m/s] ...
    trap_time: 2.0     # optional: ... for this long [s] is a trap
simulation:
  duration: 20.0
