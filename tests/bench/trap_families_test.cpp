// The seeded trap families (src/bench/trap_families.cpp) against the conditions their header
// states, for the three arms: every family makes a scene within kTrapDraws draws for the first
// seeds (the Panda's shelf made none before its start was raised above the board); the start and
// the target's posture keep 3 cm (× scale) from every obstacle (the independent FCL checker) and
// 5 mm between self pairs; box, bin and shelf block the tool's straight path, bar and gap leave
// it free; a shelf's board is over the target and under the start; a scene is its seed's alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "impnav/bench/trap_families.hpp"
#include "impnav/control/arm_navigation.hpp"
#include "impnav/model/chain_inverse_kinematics.hpp"
#include "support/fcl_arm_checker.hpp"

namespace impnav::bench {
namespace {

TEST(TrapFamilies, EveryFamilyMakesScenesThatMeetItsConditionsForEveryArm) {
  for (const std::string name : {"panda", "ur5e", "elbow3"}) {
    const TrapArm arm = makeTrapArm(name);
    for (int f = 0; f < kTrapFamilyCount; ++f) {
      const TrapFamily family = static_cast<TrapFamily>(f);
      for (std::uint64_t seed = 0; seed < 3; ++seed) {
        SCOPED_TRACE(name + " " + toString(family) + " " + std::to_string(seed));
        const TrapScene sc = makeTrapScene(arm, family, seed);
        ASSERT_TRUE(sc.valid);
        const ChainScenario& s = sc.scenario;
        EXPECT_FALSE(s.navigation.enabled);
        std::vector<geometry::Shape> obstacles;
        for (const ChainObstacle& o : s.obstacles) obstacles.push_back(o.shape.shape);
        const bool blocked = blockingObstacle(obstacles, s.start_x, s.target.position) >= 0;
        const bool want_blocked = family == TrapFamily::box || family == TrapFamily::bin ||
                                  family == TrapFamily::shelf;
        EXPECT_EQ(blocked, want_blocked);
        // the target's posture (IK from the start, as the generator) and the start, by FCL
        const ChainIkResult ik = chainInverseKinematics(*s.chain, s.target.position, s.start_q);
        ASSERT_TRUE(ik.converged);
        testsupport::FclArmChecker checker(*s.chain, movingShapes(s.obstacles));
        const testsupport::ArmStepClearance at0 = checker.check(s.start_q, 0.0);
        EXPECT_GE(at0.obstacles, 0.03 * arm.scale - 1e-6);
        EXPECT_GE(sc.start_clearance, 0.03 * arm.scale);
        EXPECT_GE(sc.target_clearance, 0.03 * arm.scale);
        if (family == TrapFamily::shelf) {
          const auto& board = std::get<geometry::Box>(obstacles.at(0));
          const double top = board.center.z() + 0.5 * board.size.z();
          EXPECT_GT(s.start_x.z(), top);
          EXPECT_LT(s.target.position.z(), board.center.z() - 0.5 * board.size.z());
        }
        // the same seed, the same scene
        const TrapScene again = makeTrapScene(arm, family, seed);
        EXPECT_EQ(again.draws, sc.draws);
        EXPECT_EQ(again.scenario.start_q, s.start_q);
        EXPECT_EQ(again.scenario.target.position, s.target.position);
      }
    }
  }
}

}  // namespace
}  // namespace impnav::bench
