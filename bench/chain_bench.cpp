// The bundled Panda (robots/panda.urdf, 7 joints, chain arms of include/impnav/model/chain.hpp)
// against MuJoCo 2.2's mj_step on the very same arm (its MJCF written from the loaded Chain by
// tests/support/chain_mjcf.hpp; contacts, constraints and passive forces off), in the same run.
//
//   BM_ChainKinematics_panda   tool frame, J, Jr and J̇ q̇
//   BM_ChainDynamics_panda     kinematics + M (CRBA) + bias (RNEA) + q̈ (Cholesky)
//   BM_MjStep_panda            one mj_step (semi-implicit Euler), from the same state each time
//   BM_ChainImpedance_panda    the control step alone (control/chain_impedance.hpp: Λ, null space)
//   BM_ChainImpedance6D_panda  the same with a pose target (control/chain_pose_impedance.hpp:
//                              orientation error, 6 x 6 Λ by eigen-decomposition, 6-D null space)
//   BM_ClosedLoopStep_panda    control step + plant q̈ + semi-implicit Euler, no obstacles
//   BM_ClosedLoopStep_panda_shared   the same with the plant = the controller's model, so the
//                              plant's q̈ reuses the controller's M factor and bias
//                              (chainAccelerationFromTerms)
//
// Setup checks that MuJoCo's q̈ equals impnav's at the benchmark state (relative 1e-6; MuJoCo
// diagonalises the full tensors), else the benchmark reports an error instead of a time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

#include "bench_arms.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/core/rotation.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "support/chain_mjcf.hpp"
#include "support/mujoco_arm.hpp"

namespace impnav::bench {
namespace {

struct PandaState {
  ChainVec q, qd, tau;
  PandaState() : q(7), qd(7), tau(7) {
    q << 0.1, -0.785, 0.2, -2.356, 0.3, 1.571, 0.785;  // near Franka's "ready" pose
    qd << 0.3, -0.2, 0.4, 0.1, -0.5, 0.2, 0.6;
    tau << 1.0, -2.0, 0.5, 3.0, 0.2, -0.1, 0.05;
  }
};

void BM_ChainKinematics_panda(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  ChainData d = makeChainData(arm);
  PandaState s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    chainKinematics(arm, d, s.q);
    chainJacobians(arm, d);
    chainJdotQd(arm, d, s.qd);
    benchmark::DoNotOptimize(d.J);
    benchmark::DoNotOptimize(d.Jdot_qd);
  }
}
BENCHMARK(BM_ChainKinematics_panda);

void BM_ChainDynamics_panda(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  ChainData d = makeChainData(arm);
  PandaState s;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    benchmark::DoNotOptimize(s.qd);
    chainForwardDynamics(arm, d, s.q, s.qd, s.tau);
    benchmark::DoNotOptimize(d.qdd);
  }
}
BENCHMARK(BM_ChainDynamics_panda);

void BM_MjStep_panda(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  mjModel* m = testsupport::loadMjcfString(testsupport::mjcfOfChain(arm));
  mjData* d = mj_makeData(m);
  m->opt.timestep = kBenchDt;
  PandaState s;
  for (int i = 0; i < 7; ++i) {
    d->qpos[i] = s.q[i];
    d->qvel[i] = s.qd[i];
    d->qfrc_applied[i] = s.tau[i];
  }
  mj_forward(m, d);
  ChainData cd = makeChainData(arm);
  chainForwardDynamics(arm, cd, s.q, s.qd, s.tau);
  double diff = 0.0;
  for (int i = 0; i < 7; ++i) diff = std::max(diff, std::abs(d->qacc[i] - cd.qdd[i]));
  if (diff > 1e-6 * (1.0 + cd.qdd.cwiseAbs().maxCoeff())) {
    state.SkipWithError("MuJoCo's qdd differs from impnav's: not the same arm");
  } else {
    for (auto _ : state) {
      for (int i = 0; i < 7; ++i) {
        d->qpos[i] = s.q[i];
        d->qvel[i] = s.qd[i];
        d->qfrc_applied[i] = s.tau[i];
      }
      d->time = 0.0;
      mj_step(m, d);
      benchmark::DoNotOptimize(d->qpos[0]);
      benchmark::ClobberMemory();
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}
BENCHMARK(BM_MjStep_panda);

ChainTarget pandaTarget() {
  ChainTarget t;
  t.position = Vec3(0.45, 0.1, 0.45);
  return t;
}

void BM_ChainImpedance_panda(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainImpedanceParams p;
  PandaState s;
  p.posture = s.q;
  p.nullspace_stiffness = 2.0;
  const ChainTarget t = pandaTarget();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    chainImpedanceTorque(arm, p, c, s.q, s.qd, t);
    benchmark::DoNotOptimize(c.tau);
  }
}
BENCHMARK(BM_ChainImpedance_panda);

void BM_ChainImpedance6D_panda(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainImpedanceParams p;
  PandaState s;
  p.posture = s.q;
  p.nullspace_stiffness = 2.0;
  ChainTarget t = pandaTarget();
  t.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(kPi, 0.0, 0.3)), Vec3::Zero(),
                                         Vec3::Zero()};  // gripper pointing down
  chainImpedanceTorque(arm, p, c, s.q, s.qd, t);
  if (c.singular) {
    state.SkipWithError("the benchmark state is near a singularity: not the regular 6-D step");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    chainImpedanceTorque(arm, p, c, s.q, s.qd, t);
    benchmark::DoNotOptimize(c.tau);
  }
}
BENCHMARK(BM_ChainImpedance6D_panda);

void BM_ClosedLoopStep_panda(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  ChainImpedanceParams p;
  PandaState s;
  p.posture = s.q;
  p.nullspace_stiffness = 2.0;
  const ChainTarget t = pandaTarget();
  for (auto _ : state) {
    ChainVec q = s.q, qd = s.qd;  // every step from the same state, as BM_MjStep_panda
    benchmark::DoNotOptimize(q);
    chainImpedanceTorque(arm, p, c, q, qd, t);
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    qd += kBenchDt * plant.qdd;
    q += kBenchDt * qd;
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(qd);
  }
}
BENCHMARK(BM_ClosedLoopStep_panda);

void BM_ClosedLoopStep_panda_shared(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainImpedanceParams p;
  PandaState s;
  p.posture = s.q;
  p.nullspace_stiffness = 2.0;
  const ChainTarget t = pandaTarget();
  for (auto _ : state) {
    ChainVec q = s.q, qd = s.qd;
    benchmark::DoNotOptimize(q);
    chainImpedanceTorque(arm, p, c, q, qd, t);
    chainAccelerationFromTerms(arm, c.model, qd, c.tau);
    qd += kBenchDt * c.model.qdd;
    q += kBenchDt * qd;
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(qd);
  }
}
BENCHMARK(BM_ClosedLoopStep_panda_shared);

}  // namespace
}  // namespace impnav::bench
