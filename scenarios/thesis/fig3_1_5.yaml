# Thesis Fig. 3.1.5-3.1.6: planar2 under joint-space PD, the baseline the impedance controller
# is compared with.
description: >-
  Thesis Fig. 3.1.5-3.1.6: the 2-DOF planar arm under a joint-space PD controller (Kp = 4, Kv = 4)
  with the target's joints from inverse kinematics. Each joint servoes to its own goal
  independently, so the tool reaches the target on a visibly curved path, with torques somewhat
  higher than those of the impedance controller of Fig. 3.1.1. Same start and target as our
  fig3_1_1, so that the two runs compare directly.
robot:
  model: planar2
start: [0.50, 0.10]
target: [0.25, 0.30]
controller:
  type: joint_pd
  stiffness: 4.0          # Kp
  damping: 4.0            # Kv
simulation:
  dt: 0.004
  duration: 8.0
  integrator: euler
success:
  tolerance: 0.002
