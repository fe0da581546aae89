// The benchmark's problem generator (src/bench/scene_families.cpp): every family makes valid
// problems for both bundled arms whose start and target postures are free per the independent
// checker (FCL, fcl_check/impnav_fcl/arm_checker.hpp), whose target posture reaches the target point,
// and which depend on the seed alone.
#include "impnav/bench/scene_families.hpp"

#include <gtest/gtest.h>

#include "impnav/bench/arm_collision.hpp"
#include "impnav/core/error.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "support/fcl_arm_checker.hpp"

namespace impnav::bench {
namespace {

std::vector<geometry::MovingShape> moving(const std::vector<geometry::Shape>& shapes) {
  std::vector<geometry::MovingShape> out;
  for (const geometry::Shape& s : shapes) out.push_back({s, Vec3::Zero()});
  return out;
}

void expectInsideLimits(const Chain& chain, const ChainVec& q) {
  for (int i = 0; i < chain.dof; ++i) {
    EXPECT_GE(q[i], chain.joints[i].q_min) << "joint " << i;
    EXPECT_LE(q[i], chain.joints[i].q_max) << "joint " << i;
  }
}

class SceneFamilies : public ::testing::TestWithParam<const char*> {};

TEST_P(SceneFamilies, EveryFamilyMakesProblemsFreeAndReachablePerFcl) {
  const BenchArm arm = makeBenchArm(GetParam());
  const Chain& chain = *arm.chain;
  ChainData kin = makeChainData(chain);
  ArmCollision pairs_of(chain, {}, std::vector<ChainVec>{arm.home});
  std::vector<std::pair<int, int>> self;
  for (const ShapePair& p : pairs_of.selfPairs()) self.emplace_back(p.a, p.b);
  for (int f = 0; f < kFamilyCount; ++f) {
    const auto family = static_cast<SceneFamily>(f);
    const BenchProblem p = makeProblem(arm, family, 0);
    SCOPED_TRACE(std::string(arm.name) + " " + toString(family));
    ASSERT_TRUE(p.valid) << p.draws << " draws";
    EXPECT_FALSE(p.obstacles.empty());
    expectInsideLimits(chain, p.start_q);
    expectInsideLimits(chain, p.target_q);
    chainKinematics(chain, kin, p.target_q);
    EXPECT_LT((kin.tool_p - p.target).norm(), 1e-6);
    const auto obstacles = moving(p.obstacles);
    testsupport::FclArmChecker fcl(chain, obstacles);
    fcl.setSelfPairs(self);
    const testsupport::ArmStepClearance at_start = fcl.check(p.start_q, 0.0);
    const testsupport::ArmStepClearance at_target = fcl.check(p.target_q, 0.0);
    // the generator asks 3 cm at the start, 1.5 cm at the target and 5 mm between self pairs of
    // its own checker; FCL's distances agree with it to well under a millimetre
    EXPECT_FALSE(at_start.collision);
    EXPECT_FALSE(at_target.collision);
    EXPECT_GT(at_start.obstacles, 0.029);
    EXPECT_GT(at_target.obstacles, 0.014);
    EXPECT_GT(at_start.self, 0.004);
    EXPECT_GT(at_target.self, 0.004);
    // the start is not already at the target
    chainKinematics(chain, kin, p.start_q);
    EXPECT_GT((kin.tool_p - p.target).norm(), 0.1);
  }
}

INSTANTIATE_TEST_SUITE_P(BundledArms, SceneFamilies, ::testing::Values("panda", "ur5e"));

TEST(SceneFamilyGenerator, AProblemDependsOnItsSeedAlone) {
  const BenchArm arm = makeBenchArm("panda");
  const BenchProblem a = makeProblem(arm, SceneFamily::bars, 7);
  const BenchProblem b = makeProblem(arm, SceneFamily::bars, 7);
  const BenchProblem c = makeProblem(arm, SceneFamily::bars, 8);
  ASSERT_TRUE(a.valid && c.valid);
  EXPECT_EQ(a.seed, problemSeed("panda", SceneFamily::bars, 7));
  EXPECT_NE(a.seed, c.seed);
  EXPECT_EQ(a.start_q, b.start_q);
  EXPECT_EQ(a.target_q, b.target_q);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const auto& ca = std::get<geometry::Capsule>(a.obstacles[i]);
    const auto& cb = std::get<geometry::Capsule>(b.obstacles[i]);
    EXPECT_EQ(ca.a, cb.a);
    EXPECT_EQ(ca.radius, cb.radius);
  }
  EXPECT_NE(a.target, c.target);
}

// Panda cage 38 broke a condition in each of its first 200 draws (the limit was 200, and the
// problem was not made): with more draws from the same stream it is made, free per FCL; a
// problem made within 200 draws is the same as before (the draws before it are the same).
TEST(SceneFamilyGenerator, AProblemNeedingMoreThan200DrawsIsMade) {
  const BenchArm arm = makeBenchArm("panda");
  const BenchProblem p = makeProblem(arm, SceneFamily::cage, 38);
  ASSERT_TRUE(p.valid);
  EXPECT_GT(p.draws, 200);
  EXPECT_LE(p.draws, kMaxDraws);
  ArmCollision pairs_of(*arm.chain, {}, std::vector<ChainVec>{arm.home});
  testsupport::FclArmChecker fcl(*arm.chain, std::span<const geometry::Shape>(p.obstacles));
  fcl.setSelfPairs(std::span<const ShapePair>(pairs_of.selfPairs()));
  const testsupport::ArmStepClearance at_target = fcl.check(p.target_q, 0.0);
  EXPECT_FALSE(at_target.collision);
  EXPECT_GT(at_target.obstacles, 0.014);
  EXPECT_GT(at_target.self, 0.004);
}

TEST(SceneFamilyGenerator, NamesRoundTripAndUnknownOnesAreRefused) {
  for (int f = 0; f < kFamilyCount; ++f)
    EXPECT_EQ(sceneFamilyFrom(toString(static_cast<SceneFamily>(f))), static_cast<SceneFamily>(f));
  EXPECT_THROW(sceneFamilyFrom("bookshelf"), Error);
  EXPECT_THROW(makeBenchArm("kuka"), Error);
}

}  // namespace
}  // namespace impnav::bench
