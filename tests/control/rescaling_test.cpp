// rescaleTorque (include/impnav/control/rescaling.hpp) is one algorithm for every vector type:
// on random inputs the chain arms' dynamic-size form (ChainVec) gives bit for bit the thesis
// arms' fixed-size rescaleTorque<N> (its behaviour is tested in controller_test.cpp).
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "impnav/control/rescaling.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {
namespace {

template <int N>
void compareOnRandomInputs(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> pick(0.0, 1.0);
  int rescaled = 0, bias_saturated = 0, untouched = 0;
  for (int s = 0; s < 2000; ++s) {
    Vec<N> tau0, a, lim;
    const bool mild = pick(rng) < 0.2;  // within the limits
    for (int i = 0; i < N; ++i) {
      lim[i] = 0.5 + 20.0 * pick(rng);
      if (mild) {
        tau0[i] = 0.5 * lim[i] * u(rng);
        a[i] = 0.4 * lim[i] * u(rng);
        continue;
      }
      tau0[i] = 1.2 * lim[i] * u(rng);  // sometimes beyond the limit alone
      a[i] = 40.0 * u(rng) * (pick(rng) < 0.5 ? 0.05 : 1.0);
      if (pick(rng) < 0.05) a[i] = 0.0;
    }
    const RescaleResult<N> f = rescaleTorque<N>(tau0, a, lim);
    const ChainVec t0 = tau0, aa = a, ll = lim;
    const BasicRescaleResult<ChainVec> d = rescaleTorque(t0, aa, ll);
    ASSERT_EQ(d.tau.size(), N);
    for (int i = 0; i < N; ++i) ASSERT_EQ(d.tau[i], f.tau[i]) << "sample " << s << " joint " << i;
    ASSERT_EQ(d.scale, f.scale) << "sample " << s;
    ASSERT_EQ(d.rescaled, f.rescaled);
    ASSERT_EQ(d.bias_saturated, f.bias_saturated);
    rescaled += f.rescaled && !f.bias_saturated;
    bias_saturated += f.bias_saturated;
    untouched += !f.rescaled;
  }
  // every branch was exercised
  EXPECT_GT(rescaled, 100);
  EXPECT_GT(bias_saturated, 100);
  EXPECT_GT(untouched, 200);
}

TEST(Rescaling, DynamicSizeGivesTheFixedSizeResultBitForBit) {
  compareOnRandomInputs<2>(1);
  compareOnRandomInputs<3>(2);
  compareOnRandomInputs<7>(3);
}

TEST(Rescaling, InfiniteLimitsLeaveTheTorqueAlone) {
  ChainVec tau0(3), a(3), lim(3);
  tau0 << 1.0, -2.0, 3.0;
  a << 100.0, -50.0, 7.0;
  lim.setConstant(std::numeric_limits<double>::infinity());
  const BasicRescaleResult<ChainVec> r = rescaleTorque(tau0, a, lim);
  EXPECT_FALSE(r.rescaled);
  EXPECT_EQ(r.scale, 1.0);
  EXPECT_TRUE(r.tau.isApprox(tau0 + a));
}

}  // namespace
}  // namespace impnav
