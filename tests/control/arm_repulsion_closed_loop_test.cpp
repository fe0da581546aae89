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

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_shapes.hpp"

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
  ASSERT_FALSE(sc.unavoidable()) << "seed 1's obstacle must miss the arm's fixed core";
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

// The fixed core of the Panda: what no joint moves. The base's capsule, link1's (on joint 1's
// axis) and the 9 cm ball around the shoulder (link2's capsule is centred where the axes of joints
// 1 and 2 cross); nothing farther out. Checked at random postures: every core stays inside its
// shape (points along it, at its radius, are inside or on the shape's surface), and it does not
// move.
TEST(WholeArmSceneCore, ThePandasFixedCoreIsTheBaseLink1AndTheShoulderBall) {
  const Chain arm = loadBundledArm("panda");
  const std::vector<testsupport::FixedCore> core = testsupport::armFixedCore(arm);
  ASSERT_EQ(core.size(), 3u);
  EXPECT_EQ(arm.shapes[static_cast<std::size_t>(core[0].shape)].link, "panda_link0");
  EXPECT_EQ(arm.shapes[static_cast<std::size_t>(core[1].shape)].link, "panda_link1");
  EXPECT_EQ(arm.shapes[static_cast<std::size_t>(core[2].shape)].link, "panda_link2");
  EXPECT_NEAR((core[1].a - Vec3(0, 0, 0)).norm() + (core[1].b - Vec3(0, 0, 0.283)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((core[2].a - Vec3(0, 0, 0.333)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((core[2].b - core[2].a).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(core[2].radius, 0.09);
  ChainData kin = makeChainData(arm);
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    ChainVec q(arm.dof);
    for (int i = 0; i < arm.dof; ++i) {
      const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
      q[i] = std::uniform_real_distribution<double>(j.q_min, j.q_max)(rng);
    }
    chainKinematics(arm, kin, q);
    for (const testsupport::FixedCore& c : core) {
      const ChainShape& s = arm.shapes[static_cast<std::size_t>(c.shape)];
      const geometry::Shape posed = geometry::posed(linkShapeOf(s), bodyPose(kin, s.body));
      for (double u : {0.0, 0.5, 1.0}) {
        // the core point, pushed out by its radius in a few directions: still in the shape
        const Vec3 x = c.a + u * (c.b - c.a);
        for (const Vec3& d : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(Vec3(-1, -1, 1).normalized())})
          EXPECT_LE(geometry::signedDistance(geometry::Sphere{x + c.radius * d, 1e-9}, posed).distance,
                    1e-9)
              << s.link << " trial " << trial;
      }
    }
  }
  // an obstacle through the ball is unavoidable, one passing beside it is not
  const geometry::MovingShape through{geometry::Sphere{Vec3(0.3, 0, 0.45), 0.05}, Vec3(-0.1, 0, 0)};
  EXPECT_NEAR(testsupport::fixedCoreClearance(core, through, 6.0), 0.117 - 0.05 - 0.09, 1e-12);
  const geometry::MovingShape beside{geometry::Sphere{Vec3(0.3, 0.2, 0.45), 0.05}, Vec3(-0.1, 0, 0)};
  EXPECT_GT(testsupport::fixedCoreClearance(core, beside, 6.0), 0.0);
}

// The faded mass against the damped one (docs/whole-arm.md, "What fails, and why"): the first
// crossing seed from 0 whose scene is avoidable and where, with the damped mass, the arm whirls
// (joint speeds above 10 rad/s) and a self pair goes inside while the obstacle is kept off — FCL
// on the recorded trajectory. The scene is chosen on the damped run alone; the faded run is
// only asserted on: every link and self pair clear, and slower. The seed is found by that
// condition, not named: a scene is the end of a long floating-point path (draws, inverse
// kinematics, the baseline's run) that gcc and clang round differently, so the same seed makes
// different scenes in the two builds (gcc's: seed 22, where the shoulder pair, link2 at
// ~1/λmax² = 1000 kg, whirls the arm and link6 sinks into link2; clang's makes an unavoidable
// scene from seed 22, and among its seeds 0-49 the only avoidable one with a self pair inside is
// seed 23, the slow squeeze at 3.4 rad/s, the same with either mass: there the test skips, saying
// so).
TEST(WholeArmSceneCrossing, TheFadedMassKeepsClearWhereTheDampedMassWhirlsTheArm) {
  const auto arm = std::make_shared<const Chain>(loadBundledArm("panda"));
  for (std::uint64_t seed = 0; seed < 50; ++seed) {  // the seeds of docs/whole-arm.md's rates
    const testsupport::ArmScene sc = testsupport::makeArmScene(*arm, ArmSceneFamily::crossing, seed);
    if (!sc.valid || sc.unavoidable()) continue;
    ChainScenario s = testsupport::armSceneScenario(arm, sc, true);
    s.repulsion.fade_singular = false;
    const testsupport::ArmScenarioOutcome damped = testsupport::runArmScenario(s);
    if (!(damped.loop.min_self_clearance < 0.0 && damped.loop.min_clearance > 0.0 &&
          damped.fastest > 10.0))
      continue;
    s.repulsion.fade_singular = true;
    const testsupport::ArmScenarioOutcome faded = testsupport::runArmScenario(s);
    for (const auto* o : {&damped, &faded}) {
      EXPECT_TRUE(o->loop.finite);
      std::printf("crossing seed %llu %s: clearance %.4f m, self %.4f m, fastest |qd| %.1f rad/s\n",
                  static_cast<unsigned long long>(seed), o == &faded ? "faded" : "damped",
                  o->loop.min_clearance, o->loop.min_self_clearance, o->fastest);
    }
    EXPECT_GT(faded.loop.min_clearance, 0.0) << "seed " << seed;
    EXPECT_GT(faded.loop.min_self_clearance, 0.0) << "seed " << seed << ": the faded mass lets a self pair in";
    EXPECT_LT(faded.fastest, damped.fastest);
    return;
  }
  // None in this build's scenes (clang 14's, measured, docs/whole-arm.md).
  GTEST_SKIP() << "no avoidable crossing scene among seeds 0-49 where the damped mass whirls the "
                  "arm (> 10 rad/s) and lets a self pair in";
}

// Several pairs at once (docs/whole-arm.md, "Several pairs at once: summed or stacked"): the
// hand squeezed between a crossing sphere and the shoulder. The scene is the crossing scene the
// gcc build makes from seed 23, written out digit for digit so that every compiler runs the same
// one (clang makes another scene from that seed). With the pairs' torques summed, the sphere's
// three pairs on link 7 and the hand take back what the hand–link2 self pair pushes (their
// gradients nearly opposite in the M⁻¹ metric) and the hand sinks into link 2 (FCL, on the
// recorded joints); stacked, every pair's distance gets its own f and every link stays clear, and
// the arm still reaches its target.
TEST(WholeArmSceneCrossing, TheStackedLawKeepsClearWhereTheSummedPairsSqueezeTheHand) {
  const auto arm = std::make_shared<const Chain>(loadBundledArm("panda"));
  testsupport::ArmScene sc;
  sc.family = ArmSceneFamily::crossing;
  sc.seed = 23;
  sc.valid = true;
  sc.q0 = ChainVec(7);
  sc.q0 << -0.13287240862113878, -0.76876771662710874, -0.1061160544929363, -2.4644746899281724,
      0.097897132206029802, 1.4939384742247823, 0.89051851531331583;
  sc.target = Vec3(0.25686881420495944, 0.27607904260065552, 0.39263711899293385);
  sc.obstacles = {{geometry::Sphere{Vec3(0.53050828372689662, -0.010781331001315567,
                                         0.50673527740446189),
                                    0.046171814976295043},
                   Vec3(-0.22905730612826589, -0.011033727192400873, 0.0)}};
  sc.link = "panda_link7";
  ChainScenario s = testsupport::armSceneScenario(arm, sc, true);
  const testsupport::ArmScenarioOutcome summed = testsupport::runArmScenario(s);
  s.repulsion.coupling = PairCoupling::stacked;
  const testsupport::ArmScenarioOutcome stacked = testsupport::runArmScenario(s);
  for (const auto* o : {&summed, &stacked})
    std::printf("squeeze %s: clearance %.4f m (%s), self %.4f m, fastest |qd| %.1f rad/s, final "
                "error %.4f m\n",
                o == &summed ? "summed" : "stacked", o->loop.min_clearance,
                o->loop.closest_link.c_str(), o->loop.min_self_clearance, o->fastest,
                o->loop.final_error);
  EXPECT_GT(summed.loop.min_clearance, 0.0);
  EXPECT_LT(summed.loop.min_self_clearance, 0.0) << "the summed law's squeeze";
  ASSERT_TRUE(stacked.loop.finite);
  EXPECT_GT(stacked.loop.min_clearance, 0.0);
  EXPECT_GT(stacked.loop.min_self_clearance, 0.0);
  EXPECT_TRUE(stacked.loop.reached) << stacked.loop.final_error;
}

INSTANTIATE_TEST_SUITE_P(Panda, WholeArmScene,
                         ::testing::Values(ArmSceneFamily::bar, ArmSceneFamily::shelf,
                                           ArmSceneFamily::table, ArmSceneFamily::crossing),
                         [](const ::testing::TestParamInfo<ArmSceneFamily>& p) {
                           return std::string(toString(p.param));
                         });

}  // namespace
}  // namespace impnav
