# Whole-arm avoidance (docs/whole-arm.md): the bundled Panda swings its tool out to the side and
# down, and its forearm (panda_link5), which rides high above the tool, would sweep through a bar
# lying across its way. The tool's own straight path passes 20 cm below the bar: the thesis'
# tool-point repulsion would never see it. The repulsion acts on every collision capsule of the
# arm (the law and keys of the thesis' repulsion), and pushes the forearm under the bar; without
# `controller.repulsion` the same run drives the forearm 5.6 cm into it.
description: >-
  Panda: the tool moves out, sideways and down while a bar lies across the sweep of the forearm;
  whole-arm repulsion keeps every link clear of it and the tool reaches its target.
robot:
  model: panda
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}   # Franka's "ready" posture [rad]
target: [0.35, 0.45, 0.30]          # tool point [m], base frame (panda_link0)
obstacles:
  # a bar (capsule, radius 2 cm) along x, 70 cm above the base, across the forearm's path
  - {shape: capsule, from: [-0.15, 0.22, 0.70], to: [0.30, 0.22, 0.70], radius: 0.02}
controller:
  stiffness: 9.0                    # K [1/s^2]
  damping: 6.0                      # B [1/s]
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
  repulsion: {gain: 3000, range: 0.05, damping: 10}   # Ko [1/(m s^2)], R [m], Bo [1/s], every link
  # self_collision is on by default for the bundled arms (non-adjacent links repel each other)
simulation:
  dt: 0.002
  duration: 6.0
success:
  tolerance: 0.002
