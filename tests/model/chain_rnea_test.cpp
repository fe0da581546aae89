// chainBias and chainInverseDynamics (src/model/chain_rnea.cpp): bias C q̇ + G of random arms
// against MuJoCo's qfrc_bias on the same arm's MJCF (relative 1e-6), and τ = M q̈ + bias.
#include <gtest/gtest.h>

#include <random>

#include "impnav/model/chain_loader.hpp"
#include "support/chain_helpers.hpp"
#include "support/random_chain.hpp"

namespace impnav {
namespace {

using namespace testsupport;

TEST(ChainRnea, BiasMatchesMujoco) {
  std::mt19937 rng(99);
  double worst = 0.0;
  for (int dof = 2; dof <= 7; ++dof) {
    for (int trial = 0; trial < 4; ++trial) {
      const RandomArm arm = randomArm(rng, dof, trial != 3, trial != 2);
      const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
      ASSERT_EQ(c.gravity, arm.gravity);
      MujocoChain mj(mjcfOf(arm));
      ChainData d = makeChainData(c);
      for (int s = 0; s < 5; ++s) {
        const Eigen::VectorXd q = randomQ(rng, arm), qd = randomQ(rng, arm, 2.0);
        chainKinematics(c, d, chainVec(q));
        chainBias(c, d, chainVec(qd));
        mj.forward(q, qd, Eigen::VectorXd::Zero(dof));
        const Eigen::VectorXd b = d.bias;
        const double rel = (b - mj.bias()).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff());
        worst = std::max(worst, rel);
        EXPECT_LT(rel, 1e-6) << "dof " << dof;
      }
    }
  }
  std::printf("bias: worst relative difference vs MuJoCo = %.3g\n", worst);
}

TEST(ChainRnea, InverseDynamicsIsMassMatrixTimesQddPlusBias) {
  std::mt19937 rng(5);
  for (int dof = 2; dof <= 7; ++dof) {
    const RandomArm arm = randomArm(rng, dof);
    const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
    ChainData d = makeChainData(c);
    const Eigen::VectorXd q = randomQ(rng, arm), qd = randomQ(rng, arm), qdd = randomQ(rng, arm);
    chainKinematics(c, d, chainVec(q));
    chainMassMatrix(c, d);
    chainBias(c, d, chainVec(qd));
    ChainVec tau(dof);
    chainInverseDynamics(c, d, chainVec(qd), chainVec(qdd), tau);
    const Eigen::VectorXd expected = Eigen::MatrixXd(d.M) * qdd + Eigen::VectorXd(d.bias);
    EXPECT_LT((Eigen::VectorXd(tau) - expected).cwiseAbs().maxCoeff(),
              1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
  }
}

}  // namespace
}  // namespace impnav
