// Plant-side benchmarks: the arm terms (generic reference vs closed forms), forward dynamics,
// and one plant step (forward dynamics + integrator) per integrator.
//
// Every iteration starts from the same state (copied, and hidden from the optimiser with
// DoNotOptimize), so that the numbers are per step at a representative state, not along a
// trajectory that may drift towards a singular pose.
#include <benchmark/benchmark.h>

#include "bench_arms.hpp"
#include "impnav/model/arm_terms.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/sim/integrators.hpp"

namespace impnav::bench {
namespace {

template <int N>
void armTerms(benchmark::State& state, const Model<N>& arm, Vec<N> q, Vec<N> qd, bool generic) {
  ArmTerms<N> out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(qd);
    if (generic)
      computeArmTermsGeneric(arm, q, qd, out);
    else
      computeArmTerms(arm, q, qd, out);
    benchmark::DoNotOptimize(out);
  }
}

void BM_ArmTerms_elbow3_generic(benchmark::State& state) {
  armTerms<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, true);
}
void BM_ArmTerms_elbow3_closed_form(benchmark::State& state) {
  armTerms<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, false);
}
void BM_ArmTerms_planar2_generic(benchmark::State& state) {
  armTerms<2>(state, buildModel(planar2BenchParameters()), kPlanar2Q, kPlanar2Qd, true);
}
void BM_ArmTerms_planar2_closed_form(benchmark::State& state) {
  armTerms<2>(state, buildModel(planar2BenchParameters()), kPlanar2Q, kPlanar2Qd, false);
}
BENCHMARK(BM_ArmTerms_elbow3_generic);
BENCHMARK(BM_ArmTerms_elbow3_closed_form);
BENCHMARK(BM_ArmTerms_planar2_generic);
BENCHMARK(BM_ArmTerms_planar2_closed_form);

template <int N>
void forwardDyn(benchmark::State& state, const Model<N>& arm, Vec<N> q, Vec<N> qd, Vec<N> tau,
                bool generic) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    benchmark::DoNotOptimize(qd);
    benchmark::DoNotOptimize(tau);
    Vec<N> qdd = generic ? forwardDynamics(arm, q, qd, tau) : forwardDynamicsFast(arm, q, qd, tau);
    benchmark::DoNotOptimize(qdd);
  }
}

void BM_ForwardDynamics_elbow3_generic(benchmark::State& state) {
  forwardDyn<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, kElbow3Tau, true);
}
void BM_ForwardDynamics_elbow3_closed_form(benchmark::State& state) {
  forwardDyn<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, kElbow3Tau,
                false);
}
BENCHMARK(BM_ForwardDynamics_elbow3_generic);
BENCHMARK(BM_ForwardDynamics_elbow3_closed_form);

void BM_MassMatrix_elbow3_generic(benchmark::State& state) {
  const auto arm = buildModel(elbow3BenchParameters());
  Vec<3> q = kElbow3Q;
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    Mat<3> M = massMatrix(arm, q);
    benchmark::DoNotOptimize(M);
  }
}
BENCHMARK(BM_MassMatrix_elbow3_generic);

// One plant step: forward dynamics (closed forms unless `generic`) + the integrator.
template <int N>
void plantStep(benchmark::State& state, const Model<N>& arm, const Vec<N>& q, const Vec<N>& qd,
               Vec<N> tau, Integrator integrator, bool generic) {
  PlantState<N> s0{q, qd, 0.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(s0);
    benchmark::DoNotOptimize(tau);
    PlantState<N> s = s0;
    Vec<N> qdd = generic ? integrateGeneric(arm, s, tau, kBenchDt, integrator)
                         : integrate(arm, s, tau, kBenchDt, integrator);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(qdd);
  }
}

void BM_PlantStep_elbow3(benchmark::State& state) {
  plantStep<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, kElbow3Tau,
               Integrator::euler, false);
}
void BM_PlantStep_elbow3_rk4(benchmark::State& state) {
  plantStep<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, kElbow3Tau,
               Integrator::rk4, false);
}
void BM_PlantStep_elbow3_generic(benchmark::State& state) {
  plantStep<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, kElbow3Tau,
               Integrator::euler, true);
}
void BM_PlantStep_elbow3_rk4_generic(benchmark::State& state) {
  plantStep<3>(state, buildModel(elbow3BenchParameters()), kElbow3Q, kElbow3Qd, kElbow3Tau,
               Integrator::rk4, true);
}
void BM_PlantStep_planar2(benchmark::State& state) {
  plantStep<2>(state, buildModel(planar2BenchParameters()), kPlanar2Q, kPlanar2Qd, kPlanar2Tau,
               Integrator::euler, false);
}
void BM_PlantStep_planar2_rk4(benchmark::State& state) {
  plantStep<2>(state, buildModel(planar2BenchParameters()), kPlanar2Q, kPlanar2Qd, kPlanar2Tau,
               Integrator::rk4, false);
}
void BM_PlantStep_planar2_generic(benchmark::State& state) {
  plantStep<2>(state, buildModel(planar2BenchParameters()), kPlanar2Q, kPlanar2Qd, kPlanar2Tau,
               Integrator::euler, true);
}
BENCHMARK(BM_PlantStep_elbow3);
BENCHMARK(BM_PlantStep_elbow3_rk4);
BENCHMARK(BM_PlantStep_elbow3_generic);
BENCHMARK(BM_PlantStep_elbow3_rk4_generic);
BENCHMARK(BM_PlantStep_planar2);
BENCHMARK(BM_PlantStep_planar2_rk4);
BENCHMARK(BM_PlantStep_planar2_generic);

}  // namespace
}  // namespace impnav::bench
