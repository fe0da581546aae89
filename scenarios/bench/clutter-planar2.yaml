# The clutter benchmark of planar2: 1000 seeded scenes, each a random start and target with 1 to
# 5 circles placed across the straight segment between them, run under four controllers on the
# same scenes (docs/sweeps.md; results in docs/performance.md).
#
#   impnav sweep scenarios/bench/clutter-planar2.yaml --out out/clutter-planar2
#
# Gains as in the thesis' figures: K = B = 4 (3.2.1), repulsion R = 0.1 m, Ko = 500, Bo = 20
# (Fig. 4.3.2), Coastal Navigation Kc = 4 (Fig. 4.5.2); the joint-space PD baseline Kp = Kv = 4
# (Fig. 3.1.5).
name: clutter-planar2
description: >-
  planar2 among 1 to 5 circles across its straight path: repulsion, repulsion with damping,
  Coastal Navigation, and the joint-space PD baseline on the same 1000 scenes.
seed: 1
base:
  robot: {model: planar2}
  start: [0.25, 0.04]              # replaced by every scene's random start and target
  target: [0.58, 0.04]
  controller:
    stiffness: 4.0                 # K
    damping: 4.0                   # B
  simulation: {dt: 0.004, duration: 20.0}
  success: {tolerance: 0.002}
scenes:
  count: 1000
  obstacles: [1, 5]
  radius: [0.03, 0.06]             # m
  along: [0.3, 0.7]
  lateral: 0.03                    # m
  # margin (default): repulsion range + tolerance = 0.102 m
  endpoints:
    region: {min: [0.05, -0.45], max: [0.55, 0.45]}
    distance: [0.35, 0.55]         # m between start and target
    joint_margin: 0.1              # rad
    min_singular_value: 0.05       # m/rad: away from the stretched (q2 = 0) and folded arm
variants:
  - name: repulsion
    controller: {repulsion: {gain: 500, range: 0.1, damping: 0}}
  - name: repulsion+damping
    controller: {repulsion: {gain: 500, range: 0.1, damping: 20}}
  - name: navigation
    controller:
      repulsion: {gain: 500, range: 0.1, damping: 20}
      navigation: {gain: 4.0}      # Kc
  - name: joint_pd
    controller: {type: joint_pd}   # Kp = K, Kv = B; no repulsion
