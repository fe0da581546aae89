// Whole-arm repulsion in the closed loop (src/control/arm_repulsion.cpp with
// chainImpedanceTorque, the Panda's forward dynamics): seeded scenes where the tool's straight
// path is free but a link's is not (tests/support/whole_arm_scenes.hpp: a bar across the
// forearm's sweep, a shelf over the elbow and wrist, a table under the elbow and forearm, a
// sphere crossing the arm's path). In each, the impedance controller alone collides (FCL on its
// trajectory, by construction of the scene), and with the whole-arm repulsion every link's
// clearance stays positive, checked by FCL on the recorded trajectory, and no self pair touches.
// One seed per family here (each scene costs ~0.3 s); tests/tools/whole_arm_rates.cpp runs
// many and docs/whole-arm.md has the rates, failures included.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "impnav/model/chain_loader.hpp"
#include "support/whole_arm_scenes.hpp"

namespace impnav {
namespace {

using testsupport::ArmSceneFamily;

class WholeArmScene : public ::testing::TestWithParam<ArmSceneFamily> {};

TEST_P(WholeArmScene, EveryLinkStaysClearWhereTheImpedanceAloneCollides) {
  const Chain arm = loadBundledArm("panda");
  const testsupport::ArmScene sc = testsupport::makeArmScene(arm, GetParam(), 1);
  ASSERT_TRUE(sc.valid) << "no scene for seed 1";
  EXPECT_LT(sc.baseline_clearance, 0.0) << "the scene must make the impedance alone collide";
  const testsupport::ArmLoopOutcome o =
      testsupport::runArmLoop(arm, sc, true, testsupport::sceneRepulsion());
  ASSERT_TRUE(o.finite);
  EXPECT_GT(o.min_clearance, 0.0) << toString(GetParam()) << ": " << o.closest_link;
  EXPECT_GT(o.min_self_clearance, 0.0);
  // A passing sphere leaves: the arm then reaches its target. A static obstacle may hold a link
  // short of it (the field balances the attraction, or a local minimum: the rates and the
  // failures are in docs/whole-arm.md), so only the final error is printed for those.
  std::printf("%s seed 1: baseline clearance %.3f m, clearance %.4f m (%s), self %.4f m, final "
              "error %.4f m\n",
              toString(GetParam()), sc.baseline_clearance, o.min_clearance, o.closest_link.c_str(),
              o.min_self_clearance, o.final_error);
  if (GetParam() == ArmSceneFamily::crossing) {
    EXPECT_TRUE(o.reached) << o.final_error;
  }
}

INSTANTIATE_TEST_SUITE_P(Panda, WholeArmScene,
                         ::testing::Values(ArmSceneFamily::bar, ArmSceneFamily::shelf,
                                           ArmSceneFamily::table, ArmSceneFamily::crossing),
                         [](const ::testing::TestParamInfo<ArmSceneFamily>& p) {
                           return std::string(toString(p.param));
                         });

}  // namespace
}  // namespace impnav
