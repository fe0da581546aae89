// chainMassMatrix (src/model/chain_crba.cpp): M of random arms against the first-principles sum
// M = Σ m Jvᵀ Jv + Jωᵀ I Jω to 1e-9 and against MuJoCo on the same arm's MJCF (relative 1e-6:
// MuJoCo diagonalises full tensors to about 1e-8); symmetric and positive definite.
#include <gtest/gtest.h>

#include <random>

#include "impnav/model/chain_loader.hpp"
#include "support/chain_helpers.hpp"
#include "support/random_chain.hpp"

namespace impnav {
namespace {

using namespace testsupport;

TEST(ChainCrba, RandomArmsMatchFirstPrinciplesAndMujoco) {
  std::mt19937 rng(424242);
  double worst_fp = 0.0, worst_mj = 0.0;
  for (int dof = 2; dof <= 7; ++dof) {
    for (int trial = 0; trial < 4; ++trial) {
      const RandomArm arm = randomArm(rng, dof, trial != 3, trial != 2);
      const Chain c = loadUrdfString(urdfOf(arm), "random.urdf", optionsOf(arm));
      MujocoChain mj(mjcfOf(arm));
      ASSERT_EQ(mj.nv(), dof);
      ChainData d = makeChainData(c);
      for (int s = 0; s < 5; ++s) {
        const Eigen::VectorXd q = randomQ(rng, arm);
        chainKinematics(c, d, chainVec(q));
        chainMassMatrix(c, d);
        const Eigen::MatrixXd M = d.M;
        const FirstPrinciples fp = firstPrinciples(arm, q);
        worst_fp = std::max(worst_fp, maxAbs(M - fp.M));
        EXPECT_LT(maxAbs(M - fp.M), 1e-9) << "dof " << dof;
        EXPECT_EQ(M, M.transpose());
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues().minCoeff(), 0.0);
        mj.forward(q, Eigen::VectorXd::Zero(dof), Eigen::VectorXd::Zero(dof));
        const double rel = maxAbs(M - mj.M()) / maxAbs(M);
        worst_mj = std::max(worst_mj, rel);
        EXPECT_LT(rel, 1e-6) << "dof " << dof;
      }
    }
  }
  RecordProperty("worst_abs_vs_first_principles", std::to_string(worst_fp));
  RecordProperty("worst_rel_vs_mujoco", std::to_string(worst_mj));
  std::printf("M: worst |M - first principles| = %.3g, worst relative vs MuJoCo = %.3g\n", worst_fp,
              worst_mj);
}

TEST(ChainCrba, PrismaticChainIsTheMovedMass) {
  // Two orthogonal sliders carrying one body: M = diag(m1 + m2, m2) exactly.
  const std::string urdf = R"(<robot name="xy">
  <link name="base"/>
  <link name="a"><inertial><mass value="2"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><origin xyz="0.3 0.1 0"/><mass value="0.5"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="x" type="prismatic"><parent link="base"/><child link="a"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
  <joint name="y" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="10" velocity="1"/></joint>
</robot>)";
  const Chain c = loadUrdfString(urdf, "xy.urdf");
  ChainData d = makeChainData(c);
  ChainVec q(2);
  q << 0.3, -0.2;
  chainKinematics(c, d, q);
  chainMassMatrix(c, d);
  EXPECT_NEAR(d.M(0, 0), 2.5, 1e-15);
  EXPECT_NEAR(d.M(1, 1), 0.5, 1e-15);
  EXPECT_NEAR(d.M(0, 1), 0.0, 1e-15);
}

}  // namespace
}  // namespace impnav
