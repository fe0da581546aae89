// MuJoCo 2.2's mj_step on the same arms, in the same binary as impnav's benchmarks.
//
// The MJCF is the tests' (tests/support/mujoco_arm.hpp, written from the same ArmParameters);
// contacts, constraints and passive forces are disabled there, and the energy computation that
// the tests switch on is switched off here (it is not part of a plain step). The default
// integrator is MuJoCo's semi-implicit Euler; `_rk4` sets mjINT_RK4. Every iteration starts from
// the same state with the same applied torque, as in plant_bench.cpp. Setup also checks that
// MuJoCo's q̈ matches impnav's at that state (else the benchmark reports an error instead of a
// time for a different machine).
#include <benchmark/benchmark.h>

#include <string>

#include "bench_arms.hpp"
#include "impnav/model/dynamics.hpp"
#include "support/mujoco_arm.hpp"

namespace impnav::bench {
namespace {

template <int N>
void mjStep(benchmark::State& state, const ArmParameters<N>& params, const Vec<N>& q,
            const Vec<N>& qd, const Vec<N>& tau, mjtIntegrator integrator) {
  testsupport::MujocoArm<N> arm(params);
  mjModel* m = const_cast<mjModel*>(arm.model());
  m->opt.enableflags &= ~mjENBL_ENERGY;
  m->opt.timestep = kBenchDt;
  m->opt.integrator = integrator;
  arm.forward(q, qd, tau);
  const Vec<N> ref = forwardDynamics(buildModel(testsupport::mujocoEquivalent(params)), q, qd, tau);
  if ((arm.qdd() - ref).norm() > 1e-9 * ref.norm()) {
    state.SkipWithError("MuJoCo's qdd differs from impnav's: not the same arm");
    return;
  }
  mjData* d = arm.data();
  for (auto _ : state) {
    for (int i = 0; i < N; ++i) {
      d->qpos[i] = q[i];
      d->qvel[i] = qd[i];
      d->qfrc_applied[i] = tau[i];
    }
    d->time = 0.0;
    mj_step(m, d);
    benchmark::DoNotOptimize(d->qpos[0]);
    benchmark::ClobberMemory();
  }
}

void BM_MjStep_elbow3(benchmark::State& state) {
  mjStep<3>(state, elbow3BenchParameters(), kElbow3Q, kElbow3Qd, kElbow3Tau, mjINT_EULER);
}
void BM_MjStep_elbow3_rk4(benchmark::State& state) {
  mjStep<3>(state, elbow3BenchParameters(), kElbow3Q, kElbow3Qd, kElbow3Tau, mjINT_RK4);
}
void BM_MjStep_planar2(benchmark::State& state) {
  mjStep<2>(state, planar2BenchParameters(), kPlanar2Q, kPlanar2Qd, kPlanar2Tau, mjINT_EULER);
}
void BM_MjStep_planar2_rk4(benchmark::State& state) {
  mjStep<2>(state, planar2BenchParameters(), kPlanar2Q, kPlanar2Qd, kPlanar2Tau, mjINT_RK4);
}
BENCHMARK(BM_MjStep_elbow3);
BENCHMARK(BM_MjStep_elbow3_rk4);
BENCHMARK(BM_MjStep_planar2);
BENCHMARK(BM_MjStep_planar2_rk4);

}  // namespace
}  // namespace impnav::bench
