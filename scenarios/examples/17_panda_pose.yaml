# A pose target for an arm from a file: the bundled Panda brings its gripper to a point in front
# of it pointing straight down. The target has an orientation, so the controller holds the whole
# pose (6-D impedance: tool point and tool orientation, docs/poses.md); the one joint the pose
# leaves free (7 joints, 6 pose coordinates) holds the arm near Franka's ready posture in the
# null space, without disturbing the pose.
description: >-
  Panda: from a tilted gripper to a grasp pose pointing straight down, turned 0.4 rad about the
  vertical; the arm held near the ready posture in the null space.
robot:
  model: panda
start: {joints: [0.0, -0.3, 0.0, -1.9, 0.0, 1.0, 0.785]}   # gripper tilted 0.6 rad from vertical
target:
  position: [0.45, 0.15, 0.35]      # tool point [m], base frame (panda_link0)
  orientation: {rpy: [3.14159265358979, 0.0, 0.4]}   # tool z straight down, yaw 0.4 rad [rad]
controller:
  stiffness: 9.0                    # K [1/s^2]
  damping: 6.0                      # B [1/s] (critically damped)
  orientation: {stiffness: 9.0, damping: 6.0}        # Ko [1/s^2], Bo [1/s]
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
simulation:
  dt: 0.002
  duration: 4.0
  integrator: rk4
success:
  tolerance: 0.002                  # [m]
  rotation_tolerance: 0.01          # [rad]
