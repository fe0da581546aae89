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

// chainPointJacobian: a point fixed in each body (random arms with prismatic joints among them),
// against central differences of the point moved with its body; the base's points do not move.
TEST(ChainKinematics, PointJacobianOfEveryBodyMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int dof = 2; dof <= 7; ++dof) {
    const RandomArm arm = randomArm(rng, dof);
    const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
    ChainData d = makeChainData(c), e = makeChainData(c);
    const Eigen::VectorXd q = randomQ(rng, arm);
    chainKinematics(c, d, chainVec(q));
    ChainJacobian Jp;
    for (int body = -1; body < dof; ++body) {
      const Vec3 local(u(rng), u(rng), u(rng));  // the point in the body frame
      auto world = [&](const ChainData& k) {
        return body < 0 ? local : Vec3(k.R[static_cast<std::size_t>(body)] * local +
                                       k.p[static_cast<std::size_t>(body)]);
      };
      chainPointJacobian(c, d, body, world(d), Jp);
      ASSERT_EQ(Jp.cols(), dof);
      const double h = 1e-6;
      for (int i = 0; i < dof; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        chainKinematics(c, e, chainVec(qp));
        const Vec3 xp = world(e);
        chainKinematics(c, e, chainVec(qm));
        const Vec3 fd = (xp - world(e)) / (2 * h);
        EXPECT_LT((fd - Jp.col(i)).cwiseAbs().maxCoeff(), 1e-7)
            << "dof " << dof << " body " << body << " col " << i;
        if (i > body) {
          EXPECT_EQ(Jp.col(i).norm(), 0.0);
        }
      }
    }
    // the last body's point at the tool point is the tool Jacobian
    chainJacobians(c, d);
    chainPointJacobian(c, d, dof - 1, d.tool_p, Jp);
    EXPECT_LT((Jp - d.J).cwiseAbs().maxCoeff(), 1e-12);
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
