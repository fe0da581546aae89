// The benchmark's collision checker (src/bench/arm_collision.cpp) against FCL: the clearances of
// random postures in a generated scene agree, and isFree says what the clearance says.
#include "impnav/bench/arm_collision.hpp"

#include <gtest/gtest.h>

#include <random>

#include "impnav/bench/scene_families.hpp"
#include "support/fcl_arm_checker.hpp"

namespace impnav::bench {
namespace {

TEST(ArmCollision, ClearancesAgreeWithFclOnRandomPostures) {
  for (const char* name : {"panda", "ur5e"}) {
    const BenchArm arm = makeBenchArm(name);
    const Chain& chain = *arm.chain;
    const BenchProblem p = makeProblem(arm, SceneFamily::shelf, 1);
    ASSERT_TRUE(p.valid);
    ArmCollision check(chain, p.obstacles, std::vector<ChainVec>{arm.home});
    std::vector<geometry::MovingShape> obstacles;
    for (const geometry::Shape& s : p.obstacles) obstacles.push_back({s, Vec3::Zero()});
    testsupport::FclArmChecker fcl(chain, obstacles);
    std::vector<std::pair<int, int>> self;
    for (const ShapePair& sp : check.selfPairs()) self.emplace_back(sp.a, sp.b);
    fcl.setSelfPairs(self);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.6, 0.6);
    int free = 0, touching = 0;
    for (int k = 0; k < 40; ++k) {
      ChainVec q = p.start_q + (p.target_q - p.start_q) * (k / 39.0);
      for (int i = 0; i < chain.dof; ++i)
        q[i] = std::clamp(q[i] + u(rng), chain.joints[i].q_min, chain.joints[i].q_max);
      const ArmClearance ours = check.clearance(q);
      const testsupport::ArmStepClearance theirs = fcl.check(q, 0.0);
      SCOPED_TRACE(std::string(name) + " posture " + std::to_string(k));
      // Apart: the distances agree (FCL's GJK on the UR5e's cylinders to about 1e-4 m,
      // docs/geometry.md). Penetrating: the signs agree (FCL's contact depth is not the
      // minimal translation impnav reports, so the depths are not compared).
      for (const auto& [a, b] : {std::pair{ours.obstacles, theirs.obstacles}, std::pair{ours.self, theirs.self}}) {
        if (a > 1e-4 || b > 1e-4) {
          EXPECT_NEAR(a, b, 2e-4);
        } else {
          EXPECT_LE(a, 1e-4);
          EXPECT_LE(b, 1e-4);
        }
      }
      const bool is_free = check.isFree(q, 0.0, 0.0);
      EXPECT_EQ(is_free, ours.obstacles > 0.0 && ours.self > 0.0);
      if (is_free) ++free; else ++touching;
    }
    EXPECT_GT(free, 0) << name;
    EXPECT_GT(touching, 0) << name;  // the postures do cover both cases
  }
}

}  // namespace
}  // namespace impnav::bench
