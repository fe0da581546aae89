# The joint-space PD baseline (thesis 3.1.5): tau = Kp (q_target - q) - Kv qdot (+ gravity and
# friction as `compensation` says), the target's joints from inverse kinematics. It has no
# repulsion or navigation. The start is given as joint angles here.
description: >-
  planar2 under joint-space PD reaches the target on a visibly curved path (thesis Fig. 3.1.5).
robot:
  model: planar2
start: {joints: [-0.38, 1.15]}   # [rad]; the tool point, (0.494, 0.098), from forward kinematics
target: [0.25, 0.30]
controller:
  type: joint_pd
  stiffness: 4.0              # Kp
  damping: 4.0                # Kv
