# The simulation, success and singularity settings, and a name of its own.
name: rk4_fine_steps                # the output folder; default: the file's stem
description: >-
  elbow3 integrated with RK4 at 1 ms, every 10th step recorded, reached within 1 mm.
robot:
  model: elbow3
start: [0.30, 0.20, 0.25]
target: [0.50, -0.10, 0.35]
controller:
  singularity:                      # damped inverse of J near singularities
    threshold: 0.005                # epsilon: smallest singular value where damping starts
    damping: 0.005                  # lambda_max: the damping at a singular pose
simulation:
  dt: 0.001                         # [s]
  duration: 10.0                    # [s]
  integrator: rk4                   # euler | semi_implicit | rk4
  record_every: 10                  # write every 10th step to trajectory.csv
success:
  tolerance: 0.001                  # [m]
