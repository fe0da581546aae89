# A gain study: 400 random controller settings × 5 random scenes × navigation on/off (4000 runs) on
# elbow3, for how large the repulsion gain must be next to the attraction (docs/schemes.md,
# "Choosing Ko"). runs.csv holds every run's gains, start, target and `collided`; binning the
# runs that ran to their end (status 0) by Ko R² / (K |target − start|) gives the table there.
#
#   impnav sweep scenarios/bench/gain-study-elbow3.yaml --out out/gain-study
name: gain-study-elbow3
description: >-
  Random gains, steps and integrators on random sphere scenes: when does the bounded repulsive
  field keep the tool out?
seed: 7
base:
  robot: {model: elbow3}
  start: [0.25, 0.25, 0.30]
  target: [0.50, -0.10, 0.25]
  controller:
    repulsion: {gain: 5000, range: 0.05, damping: 10}
    navigation: {gain: 1.0}
    saturation: rescale
  simulation: {duration: 15}
random:
  samples: 400
  controller.stiffness: {log_uniform: [0.5, 100]}
  controller.damping: {log_uniform: [0.5, 40]}
  controller.repulsion.gain: {log_uniform: [100, 50000]}
  controller.repulsion.range: {uniform: [0.02, 0.15]}
  controller.repulsion.damping: {uniform: [0, 30]}
  controller.navigation.gain: {log_uniform: [0.1, 10]}
  controller.joint_limit_damping: {uniform: [0, 30]}
  simulation.dt: {log_uniform: [0.0005, 0.01]}
  simulation.integrator: {choice: [euler, semi_implicit, rk4]}
scenes:
  count: 5
  obstacles: [1, 5]
  radius: [0.02, 0.08]
variants:
  - name: nav
  - name: nav_off
    controller: {navigation: null}
