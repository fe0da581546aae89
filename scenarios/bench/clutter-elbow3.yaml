# The clutter benchmark of elbow3: 1000 seeded scenes, each a random start and target in front
# of the arm with 1 to 5 spheres placed across the straight segment between them, run under four
# controllers on the same scenes (docs/sweeps.md; results in docs/performance.md).
#
#   impnav sweep scenarios/bench/clutter-elbow3.yaml --out out/clutter-elbow3
#
# Gains as in the thesis' figures: K = B = 4 (3.2.1), Kq = 10 (3.3.1), repulsion R = 0.05 m,
# Ko = 5000, Bo = 10 (Fig. 4.3.4), Surface Navigation Ks = 1 (4.5); the joint-space PD baseline
# Kp = Kv = 4 (Fig. 3.1.5).
name: clutter-elbow3
description: >-
  elbow3 among 1 to 5 spheres across its straight path: repulsion, repulsion with damping,
  Surface Navigation, and the joint-space PD baseline on the same 1000 scenes.
seed: 1
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]        # replaced by every scene's random start and target
  target: [0.40, -0.20, 0.27]
  controller:
    stiffness: 4.0                 # K
    damping: 4.0                   # B
    joint_limit_damping: 10.0      # Kq
  simulation: {dt: 0.004, duration: 20.0}
  success: {tolerance: 0.002}
scenes:
  count: 1000
  obstacles: [1, 5]
  radius: [0.03, 0.06]             # m
  along: [0.2, 0.8]                # where on the start-target segment the centres lie
  lateral: 0.03                    # m, sideways jitter of a centre off the segment (at most)
  # margin (default): repulsion range + tolerance = 0.052 m between an obstacle's surface and
  # the start or the target
  endpoints:
    region: {min: [0.20, -0.35, 0.05], max: [0.55, 0.35, 0.45]}
    distance: [0.25, 0.50]         # m between start and target
    joint_margin: 0.1              # rad inside every joint limit
    min_singular_value: 0.05       # m/rad: away from the stretched and the on-axis singularities
variants:
  - name: repulsion
    controller: {repulsion: {gain: 5000, range: 0.05, damping: 0}}
  - name: repulsion+damping
    controller: {repulsion: {gain: 5000, range: 0.05, damping: 10}}
  - name: navigation
    controller:
      repulsion: {gain: 5000, range: 0.05, damping: 10}
      navigation: {gain: 1.0}      # Ks
  - name: joint_pd
    controller: {type: joint_pd}   # Kp = K, Kv = B; no repulsion
