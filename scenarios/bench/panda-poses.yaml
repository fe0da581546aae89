# Grasp poses for an arm from a file: the bundled Panda sent from a tilted gripper to 100 random
# tool points in front of it, each pointing straight down at a random yaw, with and without the
# null-space posture, and at three orientation gains (600 runs, 13 s of CPU). runs.csv
# holds every run's target, time_to_reach and final_rotation_error; a target the IK cannot reach
# within the joint limits is an invalid run (status 2) with the reason (docs/sweeps.md).
#
#   impnav sweep scenarios/bench/panda-poses.yaml --out out/panda-poses
name: panda-poses
description: >-
  Panda: random grasp poses (point and yaw) with and without the null-space posture, three
  orientation gains: how often and how fast is the pose reached?
seed: 1
base: ../examples/17_panda_pose.yaml
grid:
  controller.orientation: [{stiffness: 4, damping: 4}, {stiffness: 9, damping: 6},
                           {stiffness: 25, damping: 10}]
random:
  samples: 100
  target.position: {uniform: [[0.30, -0.30, 0.20], [0.60, 0.30, 0.55]]}
  target.orientation.rpy[2]: {uniform: [-1.5, 1.5]}
variants:
  - name: posture
  - name: no_posture
    controller.nullspace: {posture: null, stiffness: null}
