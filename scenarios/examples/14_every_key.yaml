# The example of the file contract (docs/scenario-format.md) with every key it names; only the
# name differs, so that it does not collide with the thesis scenario fig4_2_4.
name: contract_example
description: >-
  3-DOF arm goes around a sphere on its way to a target moving on a circle, with torque limits
  and Cartesian Rescaling.
robot:
  model: elbow3
  gravity: [0, 0, -9.81]
  payload: 0.0
  friction: {viscous: 0.0, coulomb: 0.0}
  joint_limits: [[-1.92, 1.92], [-0.47, 1.484], [-2.13, 0.0]]
  torque_limits: [14, 14, 14]
start: [0.25, 0.25, 0.30]
target:
  position: [0.50, -0.10, 0.25]
  motion:
    type: circle
    radius: 0.04
    omega: 0.3
obstacles:
  - {center: [0.4, 0.0, 0.25], radius: 0.05}
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  repulsion: {gain: 5000, range: 0.05, damping: 0.0}
  joint_limit_damping: 10.0
  saturation: rescale
  navigation: {gain: 1.0}
  compensation:
    inertia: 1.0
    coriolis: true
    gravity: true
    friction: true
simulation:
  dt: 0.004
  duration: 15.0
  integrator: euler
success:
  tolerance: 0.002
