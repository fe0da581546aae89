// Whole-arm avoidance through the scenario path (src/sim/chain_simulate.cpp: armRepulsionTorque
// added to the impedance torque before the actuators' clip, obstacles moved by time, the
// clearance of every link recorded): Panda scenes of tests/support/whole_arm_scenes.hpp run as
// ChainScenarios by simulate(), their recorded joint trajectories judged by FCL
// (tests/support/fcl_arm_checker.hpp), independent of the controller's own geometry.
#include <gtest/gtest.h>

#include <memory>

#include "impnav/model/chain_loader.hpp"
#include "support/whole_arm_scenes.hpp"

namespace impnav {
namespace {

using testsupport::ArmSceneFamily;

std::shared_ptr<const Chain> panda() {
  static const auto arm = std::make_shared<const Chain>(loadBundledArm("panda"));
  return arm;
}

// A bar across the forearm's sweep, the tool's straight path 8 cm clear of it: with the hook the
// recorded trajectory is collision-free for FCL; the same scenario without obstacle repulsion
// collides (so a broken hook fails this test). The recorded clearance column is FCL's distance.
TEST(ChainSimulateWholeArm, BarAcrossTheForearmIsAvoidedOnlyWithTheRepulsion) {
  const testsupport::ArmScene scene = testsupport::makeArmScene(*panda(), ArmSceneFamily::bar, 1);
  ASSERT_TRUE(scene.valid);
  const testsupport::ArmScenarioOutcome with =
      testsupport::runArmScenario(testsupport::armSceneScenario(panda(), scene, true));
  ASSERT_TRUE(with.loop.finite);
  EXPECT_GT(with.loop.min_clearance, 0.0) << with.loop.closest_link;
  EXPECT_GT(with.loop.min_self_clearance, 0.0);
  EXPECT_GT(with.recorded_min_clearance, 0.0);
  EXPECT_LT(with.max_clearance_gap, 1e-6);  // the recorded clearance is the true one
  EXPECT_EQ(with.recorded_closest_link, with.loop.closest_link);
  const testsupport::ArmScenarioOutcome without =
      testsupport::runArmScenario(testsupport::armSceneScenario(panda(), scene, false));
  EXPECT_LT(without.loop.min_clearance, 0.0) << "the scene must make the arm collide without the hook";
  EXPECT_LT(without.recorded_min_clearance, 0.0);
  EXPECT_LT(without.max_clearance_gap, 1e-6);
}

// A sphere moving across the arm's path at 0.15–0.3 m/s: avoided (FCL clearance > 0) and the
// target reached once it has passed.
TEST(ChainSimulateWholeArm, AMovingSphereCrossingTheArmIsAvoided) {
  const testsupport::ArmScene scene =
      testsupport::makeArmScene(*panda(), ArmSceneFamily::crossing, 1);
  ASSERT_TRUE(scene.valid);
  ASSERT_FALSE(scene.obstacles[0].velocity.isZero());
  const testsupport::ArmScenarioOutcome o =
      testsupport::runArmScenario(testsupport::armSceneScenario(panda(), scene, true));
  ASSERT_TRUE(o.loop.finite);
  EXPECT_GT(o.loop.min_clearance, 0.0) << o.loop.closest_link;
  EXPECT_GT(o.loop.min_self_clearance, 0.0);
  EXPECT_LT(o.max_clearance_gap, 1e-6);
  EXPECT_TRUE(o.loop.reached) << o.loop.final_error;
}

}  // namespace
}  // namespace impnav
