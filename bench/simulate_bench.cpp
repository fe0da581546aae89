// Whole runs of simulate() (src/sim/simulate.cpp): the cost against dt and against the simulated
// duration, per run and per step (counter per_step, in seconds), recording every step as
// `impnav run` does.
//
// The scene is scenarios/examples/04_obstacle_repulsion.yaml built in code: elbow3 around one
// sphere with repulsion (Ko = 5000, R = 0.05 m, Bo = 10) and joint-limit dampers.
#include <benchmark/benchmark.h>

#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav::bench {
namespace {

Scenario<3> repulsionScenario(double dt, double duration) {
  Scenario<3> sc;
  sc.name = "bench";
  sc.arm = elbow3Parameters();
  sc.start_x = Vec<3>(0.42, 0.20, 0.30);
  sc.start_q = inverseKinematics(buildModel(sc.arm), sc.start_x);
  sc.target.position = Vec<3>(0.40, -0.20, 0.27);
  sc.obstacles = {{Vec<3>(0.4, 0.0, 0.25), 0.05}};
  sc.controller.repulsion.enabled = true;
  sc.controller.repulsion.gain = 5000.0;
  sc.controller.repulsion.range = 0.05;
  sc.controller.repulsion.damping = 10.0;
  sc.controller.joint_limit_damping = 10.0;
  sc.dt = dt;
  sc.duration = duration;
  return sc;
}

void run(benchmark::State& state, const Scenario<3>& sc) {
  long steps = 0;
  for (auto _ : state) {
    SimResult<3> r = simulate(sc);
    steps = r.metrics.steps;
    benchmark::DoNotOptimize(r);
  }
  state.counters["steps"] = static_cast<double>(steps);
  // seconds of CPU time per simulated step (printed with an SI prefix: 290n = 290 ns)
  state.counters["per_step"] = benchmark::Counter(
      static_cast<double>(steps),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// 2 s simulated, dt = range(0) µs.
void BM_Simulate_elbow3_dt(benchmark::State& state) {
  run(state, repulsionScenario(static_cast<double>(state.range(0)) * 1e-6, 2.0));
}
BENCHMARK(BM_Simulate_elbow3_dt)->Arg(250)->Arg(1000)->Arg(4000)->Unit(benchmark::kMicrosecond);

// range(0) s simulated at the default dt = 4 ms.
void BM_Simulate_elbow3_duration(benchmark::State& state) {
  run(state, repulsionScenario(0.004, static_cast<double>(state.range(0))));
}
BENCHMARK(BM_Simulate_elbow3_duration)->Arg(1)->Arg(5)->Arg(20)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace impnav::bench
