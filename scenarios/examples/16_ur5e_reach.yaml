# An arm from a file: the bundled Universal Robots UR5e (robots/ur5e.urdf, tool point = the
# flange, base = UR's Base frame). The start is a tool point, solved by numerical inverse
# kinematics from robot.home; the target moves on a line.
description: >-
  UR5e starts at a tool point solved by inverse kinematics and follows a target moving on a line.
robot:
  model: ur5e
  home: [0, -1.57, 1.57, -1.57, -1.57, 0]    # the IK seed [rad]
start: [-0.45, -0.20, 0.45]       # tool point [m]; the joints come from inverse kinematics
target:
  position: [-0.45, 0.10, 0.35]
  motion: {type: line, velocity: [0.0, 0.02, 0.0]}
controller:
  stiffness: 9.0
  damping: 6.0
simulation:
  dt: 0.002
  # 10 s, not 5: the forearm and wrist 3 come within 1.9 cm while the arm tracks, the
  # self-collision law (R = 3 cm, on by default) holds them apart and the tool reaches the moving
  # target at 4.97 s (2.39 s without it). 5 s ended mid-approach (final error 1.96 mm against the
  # 2 mm tolerance); by 10 s the tracking has settled (final error < 1e-7 m). docs/whole-arm.md.
  duration: 10.0
