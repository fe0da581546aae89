// chainInverseKinematics (src/model/chain_inverse_kinematics.cpp): FK(IK(x)) = x on random
// reachable points of the bundled arms, inside the joint limits; an unreachable point is reported
// as not converged; a joint range that excludes the only solutions is respected.
#include <gtest/gtest.h>

#include <random>

#include "impnav/model/chain_inverse_kinematics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "support/elbow3_urdf.hpp"

namespace impnav {
namespace {

Vec3 toolAt(const Chain& c, const ChainVec& q) {
  ChainData d = makeChainData(c);
  chainKinematics(c, d, q);
  return d.tool_p;
}

bool withinLimits(const Chain& c, const ChainVec& q) {
  for (int i = 0; i < c.dof; ++i)
    if (q[i] < c.joints[i].q_min || q[i] > c.joints[i].q_max) return false;
  return true;
}

// Reachable by construction: the tool point of a random posture within the limits.
void checkRandomPoints(const Chain& c, unsigned seed, int points) {
  std::mt19937 rng(seed);
  for (int k = 0; k < points; ++k) {
    ChainVec q(c.dof);
    for (int i = 0; i < c.dof; ++i) {
      std::uniform_real_distribution<double> u(std::max(c.joints[i].q_min, -3.0),
                                               std::min(c.joints[i].q_max, 3.0));
      q[i] = u(rng);
    }
    const Vec3 x = toolAt(c, q);
    const ChainIkResult ik = chainInverseKinematics(c, x, chainMidRange(c));
    ASSERT_TRUE(ik.converged) << "point " << k << " " << x.transpose() << ": error " << ik.error;
    EXPECT_LT((toolAt(c, ik.q) - x).norm(), 1e-9);
    EXPECT_TRUE(withinLimits(c, ik.q)) << ik.q.transpose();
  }
}

TEST(ChainInverseKinematics, PandaReachesRandomReachablePoints) {
  checkRandomPoints(loadBundledArm("panda"), 11, 20);
}

TEST(ChainInverseKinematics, Ur5eReachesRandomReachablePoints) {
  checkRandomPoints(loadBundledArm("ur5e"), 12, 20);
}

TEST(ChainInverseKinematics, AnUnreachablePointIsNotConverged) {
  const Chain c = loadBundledArm("panda");
  const ChainIkResult ik = chainInverseKinematics(c, Vec3(1.5, 0, 0.3), chainMidRange(c));
  EXPECT_FALSE(ik.converged);
  EXPECT_GT(ik.error, 0.3);  // the Panda reaches about 0.86 m from the shoulder
  EXPECT_TRUE(withinLimits(c, ik.q));
  EXPECT_EQ(ik.starts, ChainIkOptions{}.restarts + 1);
}

// The elbow arm reaches a point with the elbow up or down (q3 of either sign); with q3 limited
// to q3 <= -0.05 the solver must return the allowed branch, even from a seed on the other side.
TEST(ChainInverseKinematics, TheLimitsChooseTheBranch) {
  ArmParameters<3> p = elbow3Parameters();
  p.q_min = Vec<3>(-3.0, -3.0, -3.0);
  p.q_max = Vec<3>(3.0, 3.0, -0.05);
  const Chain c = loadUrdfString(testsupport::elbow3Urdf(p), "elbow.urdf");
  ChainVec q_other(3), seed(3);
  q_other << 0.2, 0.1, 1.0;  // the elbow on the forbidden side
  seed << 0.2, 0.1, 1.0;
  const Vec3 x = toolAt(c, q_other);
  const ChainIkResult ik = chainInverseKinematics(c, x, seed);
  ASSERT_TRUE(ik.converged) << ik.error;
  EXPECT_LE(ik.q[2], -0.05);
  EXPECT_LT((toolAt(c, ik.q) - x).norm(), 1e-9);
}

}  // namespace
}  // namespace impnav
