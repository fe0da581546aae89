// Plant-side benchmarks: the generic reference algorithms, one call each.
#include <benchmark/benchmark.h>

#include "impnav/model/dynamics.hpp"
#include "impnav/sim/integrators.hpp"

namespace {

void BM_MassMatrix_elbow3_generic(benchmark::State& state) {
  const auto arm = impnav::elbow3Model();
  impnav::Vec<3> q(0.3, -0.7, 1.1);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(impnav::massMatrix(arm, q));
  }
}
BENCHMARK(BM_MassMatrix_elbow3_generic);

void BM_ForwardDynamics_elbow3_generic(benchmark::State& state) {
  const auto arm = impnav::elbow3Model();
  impnav::Vec<3> q(0.3, -0.7, 1.1), qd(0.5, -1.2, 2.0), tau(1, -2, 0.5);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(impnav::forwardDynamics(arm, q, qd, tau));
  }
}
BENCHMARK(BM_ForwardDynamics_elbow3_generic);

}  // namespace
