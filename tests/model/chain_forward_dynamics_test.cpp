// chainForwardDynamics and chainEnergy (src/model/chain_forward_dynamics.cpp): q̈ of random arms
// against MuJoCo (relative 1e-6), energy conservation of an unforced undamped run, the thesis
// elbow arm written as a URDF against the built-in elbow3 (Model<3>, include/impnav/model/), and
// no heap allocation in any chain algorithm (tests/support/alloc_counter.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>

#include "impnav/model/chain_loader.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"
#include "support/alloc_counter.hpp"
#include "support/chain_helpers.hpp"
#include "support/elbow3_urdf.hpp"
#include "support/random_chain.hpp"

namespace impnav {
namespace {

using namespace testsupport;

TEST(ChainForwardDynamics, QddMatchesMujoco) {
  std::mt19937 rng(31337);
  double worst = 0.0;
  for (int dof = 2; dof <= 7; ++dof) {
    for (int trial = 0; trial < 4; ++trial) {
      const RandomArm arm = randomArm(rng, dof, trial != 3, trial != 2);
      const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
      MujocoChain mj(mjcfOf(arm));
      ChainData d = makeChainData(c);
      for (int s = 0; s < 5; ++s) {
        const Eigen::VectorXd q = randomQ(rng, arm), qd = randomQ(rng, arm, 2.0),
                              tau = 5.0 * randomQ(rng, arm, 1.0);
        chainForwardDynamics(c, d, chainVec(q), chainVec(qd), chainVec(tau));
        mj.forward(q, qd, tau);
        const Eigen::VectorXd a = d.qdd;
        const double rel = (a - mj.qdd()).cwiseAbs().maxCoeff() / (1.0 + a.cwiseAbs().maxCoeff());
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-6) << "dof " << dof;
      }
    }
  }
  std::printf("qdd: worst relative difference vs MuJoCo = %.3g\n", worst);
}

// RK4 on q̈ = M⁻¹ (−bias): the energy of an unforced, undamped arm stays constant.
TEST(ChainForwardDynamics, EnergyIsConservedWithoutTorque) {
  std::mt19937 rng(2024);
  for (int dof : {2, 4, 7}) {
    const RandomArm arm = randomArm(rng, dof);
    const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
    ChainData d = makeChainData(c);
    ChainVec q = chainVec(randomQ(rng, arm, 1.0)), qd = chainVec(randomQ(rng, arm, 1.0));
    const ChainVec zero = ChainVec::Zero(dof);
    const double e0 = chainEnergy(c, d, q, qd);
    auto acc = [&](const ChainVec& qq, const ChainVec& vv) {
      chainForwardDynamics(c, d, qq, vv, zero);
      return ChainVec(d.qdd);
    };
    const double dt = 2e-4;
    double scale = 0.0;
    for (int k = 0; k < 5000; ++k) {  // 1 s
      const ChainVec a1 = acc(q, qd);
      const ChainVec v2 = qd + 0.5 * dt * a1, a2 = acc(q + 0.5 * dt * qd, v2);
      const ChainVec v3 = qd + 0.5 * dt * a2, a3 = acc(q + 0.5 * dt * v2, v3);
      const ChainVec v4 = qd + dt * a3, a4 = acc(q + dt * v3, v4);
      q += dt / 6.0 * (qd + 2.0 * v2 + 2.0 * v3 + v4);
      qd += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
      scale = std::max(scale, 0.5 * qd.dot(d.M * qd));
    }
    ASSERT_GT(scale, 0.1) << "the arm must actually move";
    const double e1 = chainEnergy(c, d, q, qd);
    EXPECT_LT(std::abs(e1 - e0), 1e-7 * (1.0 + scale)) << "dof " << dof << ": " << e0 << " -> " << e1;
  }
}

TEST(ChainForwardDynamics, Elbow3UrdfEqualsBuiltInElbow3) {
  const ArmParameters<3> p = elbow3Parameters();
  const Chain c = loadUrdfString(elbow3Urdf(p), "elbow3.urdf");
  EXPECT_EQ(c.tool_link, "tool");
  expectChainIsClosedFormElbow3(c, p, 50, 3);
}

TEST(ChainForwardDynamics, AccelerationFromTermsEqualsForwardDynamics) {
  std::mt19937 rng(12);
  for (int dof = 2; dof <= 7; ++dof) {
    RandomArm arm = randomArm(rng, dof);
    Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
    for (int i = 0; i < dof; ++i) {
      c.joints[i].viscous = 0.2;
      c.joints[i].coulomb = 0.1;
    }
    ChainData a = makeChainData(c), b = makeChainData(c);
    const ChainVec q = chainVec(randomQ(rng, arm)), qd = chainVec(randomQ(rng, arm)),
                   tau = chainVec(randomQ(rng, arm));
    chainForwardDynamics(c, a, q, qd, tau);
    chainKinematics(c, b, q);
    chainMassMatrix(c, b);
    chainBias(c, b, qd);
    b.llt.compute(b.M);
    chainAccelerationFromTerms(c, b, qd, tau);
    EXPECT_LT((a.qdd - b.qdd).cwiseAbs().maxCoeff(), 1e-12 * (1.0 + a.qdd.cwiseAbs().maxCoeff()));
  }
}

TEST(ChainForwardDynamics, NoAlgorithmAllocates) {
  std::mt19937 rng(8);
  const RandomArm arm = randomArm(rng, 7);
  const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
  ChainData d = makeChainData(c);
  const ChainVec q = chainVec(randomQ(rng, arm)), qd = chainVec(randomQ(rng, arm)),
                 tau = chainVec(randomQ(rng, arm));
  ChainVec out = ChainVec::Zero(7);
  const std::size_t n = countAllocations([&] {
    for (int k = 0; k < 10; ++k) {
      chainKinematics(c, d, q);
      chainJacobians(c, d);
      chainJdotQd(c, d, qd);
      chainMassMatrix(c, d);
      chainBias(c, d, qd);
      chainInverseDynamics(c, d, qd, tau, out);
      chainFriction(c, qd, out);
      chainForwardDynamics(c, d, q, qd, tau);
      chainAccelerationFromTerms(c, d, qd, tau);
      out[0] += chainEnergy(c, d, q, qd);
    }
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(d.qdd.allFinite() && out.allFinite());
}

}  // namespace
}  // namespace impnav
