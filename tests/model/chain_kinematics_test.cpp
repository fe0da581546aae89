// chainKinematics, chainJacobians, chainJdotQd (src/model/chain_kinematics.cpp) on random arms
// (tests/support/random_chain.hpp, 2-7 joints, read from URDF and from MJCF): tool point,
// rotation and Jacobians against a first-principles evaluation to 1e-9, J against central finite
// differences of the tool point, J̇ q̇ against finite differences of J q̇ along q̇.
#include <gtest/gtest.h>

#include <random>

#include "impnav/model/chain_loader.hpp"
#include "support/chain_helpers.hpp"
#include "support/random_chain.hpp"

namespace impnav {
namespace {

using namespace testsupport;

constexpr double kTol = 1e-9;  // x, R, J, Jr against first principles

TEST(ChainKinematics, RandomArmsMatchFirstPrinciples) {
  std::mt19937 rng(20261214);
  for (int dof = 2; dof <= 7; ++dof) {
    for (int trial = 0; trial < 4; ++trial) {
      const RandomArm arm = randomArm(rng, dof, trial != 3, trial != 2);
      const ChainOptions tool = optionsOf(arm);
      const Chain from_urdf = loadUrdfString(urdfOf(arm), "random.urdf", tool);
      const Chain from_mjcf = loadMjcfString(mjcfOf(arm), "random.xml", tool);
      ASSERT_EQ(from_urdf.dof, dof);
      ASSERT_EQ(from_mjcf.dof, dof);
      for (int s = 0; s < 5; ++s) {
        const Eigen::VectorXd q = randomQ(rng, arm);
        const FirstPrinciples fp = firstPrinciples(arm, q);
        for (const Chain* c : {&from_urdf, &from_mjcf}) {
          ChainData d = makeChainData(*c);
          chainKinematics(*c, d, chainVec(q));
          chainJacobians(*c, d);
          EXPECT_LT((d.tool_p - fp.x).cwiseAbs().maxCoeff(), kTol) << c->source << " dof " << dof;
          EXPECT_LT((d.tool_R - fp.R).cwiseAbs().maxCoeff(), kTol) << c->source;
          EXPECT_LT(maxAbs(Eigen::MatrixXd(d.J) - fp.J), kTol) << c->source;
          EXPECT_LT(maxAbs(Eigen::MatrixXd(d.Jr) - fp.Jr), kTol) << c->source;
        }
      }
    }
  }
}

TEST(ChainKinematics, JacobiansMatchFiniteDifferences) {
  std::mt19937 rng(7);
  for (int dof = 2; dof <= 7; ++dof) {
    const RandomArm arm = randomArm(rng, dof);
    const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
    ChainData d = makeChainData(c), e = makeChainData(c);
    const Eigen::VectorXd q = randomQ(rng, arm);
    chainKinematics(c, d, chainVec(q));
    chainJacobians(c, d);
    const double h = 1e-6;
    for (int i = 0; i < dof; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      chainKinematics(c, e, chainVec(qp));
      const Vec3 xp = e.tool_p;
      const Mat3 Rp = e.tool_R;
      chainKinematics(c, e, chainVec(qm));
      const Vec3 fd = (xp - e.tool_p) / (2 * h);
      EXPECT_LT((fd - d.J.col(i)).cwiseAbs().maxCoeff(), 1e-7) << "dof " << dof << " col " << i;
      // angular: skew(ω) = Ṙ Rᵀ
      const Mat3 W = (Rp - e.tool_R) / (2 * h) * d.tool_R.transpose();
      const Vec3 w(W(2, 1), W(0, 2), W(1, 0));
      EXPECT_LT((w - d.Jr.col(i)).cwiseAbs().maxCoeff(), 1e-7) << "dof " << dof << " col " << i;
    }
  }
}

TEST(ChainKinematics, JdotQdMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  for (int dof = 2; dof <= 7; ++dof) {
    const RandomArm arm = randomArm(rng, dof);
    const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
    ChainData d = makeChainData(c), e = makeChainData(c);
    const Eigen::VectorXd q = randomQ(rng, arm);
    const Eigen::VectorXd qd = randomQ(rng, arm, 1.5);
    chainKinematics(c, d, chainVec(q));
    chainJdotQd(c, d, chainVec(qd));
    const double h = 1e-6;
    chainKinematics(c, e, chainVec(q + h * qd));
    chainJacobians(c, e);
    const Vec3 vp = e.J * chainVec(qd), wp = e.Jr * chainVec(qd);
    chainKinematics(c, e, chainVec(q - h * qd));
    chainJacobians(c, e);
    const Vec3 fd = (vp - e.J * chainVec(qd)) / (2 * h);
    const Vec3 fdr = (wp - e.Jr * chainVec(qd)) / (2 * h);
    const double scale = 1.0 + d.Jdot_qd.norm();
    EXPECT_LT((fd - d.Jdot_qd).norm(), 1e-6 * scale) << "dof " << dof;
    EXPECT_LT((fdr - d.Jrdot_qd).norm(), 1e-6 * (1.0 + fdr.norm())) << "dof " << dof;
  }
}

}  // namespace
}  // namespace impnav
