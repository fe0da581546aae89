# An arm from a file: the bundled Franka Emika Panda (robots/panda.urdf, tool point = the TCP of
# the Franka Hand). Seven joints for a 3-D tool point: the controller damps the null space and
# holds the joints near the start posture there (docs/arms-from-files.md).
description: >-
  Panda reaches from its ready posture to a point in front of it, the joints held near the
  ready posture in the null space.
robot:
  model: panda
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}   # Franka's "ready" posture [rad]
target: [0.45, 0.15, 0.40]        # tool point [m], base frame (panda_link0)
controller:
  stiffness: 9.0                  # K [1/s^2]
  damping: 6.0                    # B [1/s] (critically damped)
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
simulation:
  dt: 0.002
  duration: 5.0
success:
  tolerance: 0.002
