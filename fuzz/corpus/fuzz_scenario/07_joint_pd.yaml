# The joint-space PD baseline (thesis 3.1.5): tau = Kp (q_target - q) - Kv qdot with the target's
# joints from inverse kinematics. It has no repulsion, navigation or rescaling. The start is given
# as joint angles here.
description: >-
  planar2 under joint-space PD reaches the target on a visibly curved path (thesis Fig. 3.1.5).
robot:
  model: planar2
start: {joints: [0.2, 1.2]}   # [rad]; the tool point comes from forward kinematics
target: [0.30, 0.35]
controller:
  type: joint_pd
  stiffness: 4.0              # Kp
  damping: 4.0                # Kv
