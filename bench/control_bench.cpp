// Controller-side benchmarks: one control step, and one closed-loop step (control + actuator
// clipping + plant step), as simulate() runs them (src/sim/simulate.cpp).
//
// The scenes: the impedance controller with full compensation (inertia, Coriolis, gravity,
// friction), repulsion (Ko = 5000, R = 0.05 m, Bo = 10, as scenarios/examples/04), joint-limit
// dampers, Cartesian Rescaling on with finite torque limits, navigation off. The tool is 3 cm
// from the closest obstacle's surface, so the repulsion is active; the other obstacles are
// farther, seeded. The cost curve against the number of obstacles is
// BM_ControlStep_elbow3_obstacles/<n>
// (and _0obstacles: no sensing at all).
#include <benchmark/benchmark.h>

#include "impnav/model/dynamics.hpp"

#include <random>
#include <span>
#include <vector>

#include "bench_arms.hpp"
#include "impnav/control/controller.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/sim/integrators.hpp"

namespace impnav::bench {
namespace {

ControllerParams benchController() {
  ControllerParams p;
  p.stiffness = 4.0;
  p.damping = 4.0;
  p.repulsion.enabled = true;
  p.repulsion.gain = 5000.0;
  p.repulsion.range = 0.05;
  p.repulsion.damping = 10.0;
  p.joint_limit_damping = 10.0;
  p.saturation = Saturation::rescale;
  return p;
}

// One obstacle 3 cm from the tool's surface-side, then n - 1 farther ones (seeded).
template <int N>
std::vector<Obstacle<N>> benchObstacles(const Vec<N>& tool, int n) {
  std::vector<Obstacle<N>> obstacles;
  if (n <= 0) return obstacles;
  Vec<N> dir = Vec<N>::Zero();
  dir[0] = 0.6;
  dir[1] = -0.8;  // unit
  obstacles.push_back({tool + 0.08 * dir, 0.05});  // surface 0.03 m from the tool
  std::mt19937_64 rng(20240501);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  while (static_cast<int>(obstacles.size()) < n) {
    Vec<N> c;
    for (int i = 0; i < N; ++i) c[i] = u(rng);
    if ((c - tool).norm() < 0.2) continue;  // keep the first one the closest
    obstacles.push_back({c, 0.04});
  }
  return obstacles;
}

template <int N>
struct Scene {
  Model<N> model;
  ControllerParams params = benchController();
  Target<N> target;
  std::vector<Obstacle<N>> obstacles;
  Vec<N> q, qd;
};

Scene<3> elbow3Scene(int n_obstacles) {
  auto arm = elbow3BenchParameters();
  arm.tau_max = Vec<3>(8.0, 15.0, 6.0);  // finite, so Cartesian Rescaling has work to do
  arm.viscous = Vec<3>::Constant(0.05);
  Scene<3> s{buildModel(arm), benchController(), {}, {}, Vec<3>(0.3, 0.2, -1.0),
             Vec<3>(0.4, -0.3, 0.5)};
  s.target.position = Vec<3>(0.40, -0.20, 0.27);
  s.obstacles = benchObstacles<3>(toolPosition(s.model, s.q), n_obstacles);
  return s;
}

Scene<2> planar2Scene(int n_obstacles) {
  auto arm = planar2BenchParameters();
  arm.tau_max = Vec<2>(3.0, 1.4);  // scenarios/examples/06
  Scene<2> s{buildModel(arm), benchController(), {}, {}, Vec<2>(0.3, 1.2), Vec<2>(0.4, -0.3)};
  s.target.position = Vec<2>(0.10, 0.40);
  s.obstacles = benchObstacles<2>(toolPosition(s.model, s.q), n_obstacles);
  return s;
}

template <int N>
void controlOnly(benchmark::State& state, Scene<N> s) {
  ControlState<N> cs;
  ArmTerms<N> terms;
  const std::span<const Obstacle<N>> obstacles(s.obstacles);
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.q);
    benchmark::DoNotOptimize(s.qd);
    ControlOutput<N> out =
        controlStep<N>(s.model, s.params, s.target, obstacles, s.q, s.qd, 0.0, kBenchDt, cs, terms);
    benchmark::DoNotOptimize(out);
  }
}

// Control at the sensed state, the actuators clip, the plant (the same arm) takes one Euler step:
// exactly the loop of simulate() (src/sim/simulate.cpp).
template <int N>
void closedLoop(benchmark::State& state, Scene<N> s) {
  ControlState<N> cs;
  ArmTerms<N> terms;
  const std::span<const Obstacle<N>> obstacles(s.obstacles);
  const PlantState<N> s0{s.q, s.qd, 0.0};
  for (auto _ : state) {
    PlantState<N> plant = s0;
    benchmark::DoNotOptimize(plant);
    const ControlOutput<N> out = controlStep<N>(s.model, s.params, s.target, obstacles, plant.q,
                                                plant.qd, plant.t, kBenchDt, cs, terms);
    const Vec<N> tau = clipTorque(s.model.params, out.tau);
    // As simulate() does: the controller's arm terms give the plant's start-of-step acceleration.
    const Vec<N> qdd0 = accelerationFromTerms(s.model, terms, plant.qd, tau);
    integrateFrom(s.model, plant, tau, qdd0, kBenchDt, Integrator::euler);
    benchmark::DoNotOptimize(plant);
  }
}

void BM_ControlStep_elbow3_10obstacles(benchmark::State& state) {
  controlOnly<3>(state, elbow3Scene(10));
}
void BM_ControlStep_elbow3_obstacles(benchmark::State& state) {
  controlOnly<3>(state, elbow3Scene(static_cast<int>(state.range(0))));
  state.SetComplexityN(state.range(0));
}
void BM_ControlStep_elbow3_0obstacles(benchmark::State& state) {
  controlOnly<3>(state, elbow3Scene(0));
}
void BM_ControlStep_planar2(benchmark::State& state) { controlOnly<2>(state, planar2Scene(10)); }
void BM_ClosedLoopStep_elbow3(benchmark::State& state) { closedLoop<3>(state, elbow3Scene(10)); }
void BM_ClosedLoopStep_planar2(benchmark::State& state) { closedLoop<2>(state, planar2Scene(10)); }

BENCHMARK(BM_ControlStep_elbow3_10obstacles);
BENCHMARK(BM_ControlStep_planar2);
BENCHMARK(BM_ClosedLoopStep_elbow3);
BENCHMARK(BM_ClosedLoopStep_planar2);
BENCHMARK(BM_ControlStep_elbow3_0obstacles);
BENCHMARK(BM_ControlStep_elbow3_obstacles)
    ->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50)->Arg(100)
    ->Complexity(benchmark::oN);

}  // namespace
}  // namespace impnav::bench
