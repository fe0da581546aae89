# Thesis Fig. 3.4.1-3.4.2, curve (b): planar2 with actuator torque limits, saturation: rescale.
description: >-
  Thesis Fig. 3.4.1-3.4.2 curve (b): the 2-DOF planar arm under Cartesian impedance (K = 4, B = 4,
  Kc = 0, Kq = 0) with actuator torque limits TMAX1 = 3.0 N m and TMAX2 = 1.4 N m. (b) Cartesian
  Rescaling: the commanded force is scaled along its own direction until both torques are within
  their limits, so the torques stay within them and the path stays straight (only its pace
  changes). The thesis does not print the points; ours are a long (0.82 m) move between two nearly
  stretched poses 90 degrees apart, whose initial force asks joint 1 for about twice its limit
  (6.1 N m), so that the limit is hit for the first 0.17 s. Same points in fig3_4_1a and
  fig3_4_1b.
robot:
  model: planar2
  torque_limits: [3.0, 1.4]   # TMAX1, TMAX2 [N m]
start: [0.41, 0.41]
target: [0.41, -0.41]
controller:
  type: impedance
  stiffness: 4.0
  damping: 4.0
  joint_limit_damping: 0.0    # Kq
  saturation: rescale
simulation:
  dt: 0.004
  duration: 8.0
  integrator: euler
success:
  tolerance: 0.002
