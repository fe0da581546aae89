// The hot path allocates nothing: computeArmTerms (closed forms and generic fallback),
// forwardDynamicsFast and integrate with every integrator, counted by the replacement allocator
// of tests/support/alloc_counter.hpp (operator new and, on glibc, malloc, which is how Eigen's
// dynamic matrices allocate). The first call is counted too (no lazy initialisation allowed).
#include <gtest/gtest.h>

#include "impnav/model/arm_terms.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/sim/integrators.hpp"
#include "support/alloc_counter.hpp"

namespace impnav {
namespace {

using testsupport::countAllocations;

template <int N>
void expectNoAllocation(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                        const Vec<N>& tau, const char* what) {
  ArmTerms<N> terms;
  Vec<N> qdd = Vec<N>::Zero();
  EXPECT_EQ(countAllocations([&] { computeArmTerms(model, q, qd, terms); }), 0u)
      << what << ": computeArmTerms";
  EXPECT_EQ(countAllocations([&] { qdd = forwardDynamicsFast(model, q, qd, tau); }), 0u)
      << what << ": forwardDynamicsFast";
  for (Integrator integrator : {Integrator::euler, Integrator::semi_implicit, Integrator::rk4}) {
    PlantState<N> state{q, qd, 0.0};
    EXPECT_EQ(countAllocations([&] {
                for (int k = 0; k < 100; ++k) integrate(model, state, tau, 1e-3, integrator);
              }),
              0u)
        << what << ": integrate " << toString(integrator);
    EXPECT_TRUE(state.q.allFinite());
  }
  EXPECT_TRUE(terms.M.allFinite() && qdd.allFinite());
}

TEST(Allocation, Elbow3HotPathAllocatesNothing) {
  auto p = elbow3Parameters();
  p.viscous = Vec<3>::Constant(0.1);
  p.coulomb = Vec<3>::Constant(0.05);
  const Model<3> model = buildModel(p);
  ASSERT_TRUE(model.closed_form);
  expectNoAllocation(model, Vec<3>(0.3, -0.7, 1.1), Vec<3>(0.5, -1.2, 2.0), Vec<3>(1, -2, 0.5),
                     "elbow3 closed form");
  Model<3> generic = model;
  generic.closed_form = false;
  expectNoAllocation(generic, Vec<3>(0.3, -0.7, 1.1), Vec<3>(0.5, -1.2, 2.0), Vec<3>(1, -2, 0.5),
                     "elbow3 generic");
}

TEST(Allocation, Planar2HotPathAllocatesNothing) {
  auto p = planar2Parameters();
  p.gravity = Vec3(0.0, -9.81, 0.0);
  const Model<2> model = buildModel(p);
  ASSERT_TRUE(model.closed_form);
  expectNoAllocation(model, Vec<2>(0.3, 1.0), Vec<2>(0.5, -0.7), Vec<2>(0.2, -0.1),
                     "planar2 closed form");
  Model<2> generic = model;
  generic.closed_form = false;
  expectNoAllocation(generic, Vec<2>(0.3, 1.0), Vec<2>(0.5, -0.7), Vec<2>(0.2, -0.1),
                     "planar2 generic");
}

// The counter is live in this binary: an allocation in the same position is seen.
TEST(Allocation, CounterSeesAnAllocationInTheHotPathPosition) {
  const Model<3> model = elbow3Model();
  std::size_t n = countAllocations([&] {
    const Model<3> copy = model;  // params.name fits the small-string buffer: no allocation
    auto* heap = new ArmTerms<3>;
    computeArmTerms<3>(copy, Vec<3>::Zero(), Vec<3>::Zero(), *heap);
    delete heap;
  });
  EXPECT_GE(n, 1u);
}

}  // namespace
}  // namespace impnav
