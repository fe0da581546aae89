// The FCL trajectory checker (tests/support/fcl_arm_checker.hpp) against the controller's own
// geometry (chain_shapes + geometry/distance): two independent computations of the Panda's
// clearances agree at random postures, and a posture driven into an obstacle is a collision.
#include <gtest/gtest.h>

#include <random>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "support/fcl_arm_checker.hpp"

namespace impnav {
namespace {

TEST(FclArmChecker, AgreesWithTheControllersGeometryOnThePanda) {
  const Chain arm = loadBundledArm("panda");
  const std::vector<geometry::MovingShape> obs{
      {geometry::Box{Vec3(0.45, 0.1, 0.3), Vec3(0.2, 0.3, 0.02), Mat3::Identity()}, Vec3::Zero()},
      {geometry::Sphere{Vec3(0.2, -0.3, 0.5), 0.05}, Vec3(0.0, 0.1, 0.0)},
      {geometry::Capsule{Vec3(-0.3, 0.3, 0.4), Vec3(0.1, 0.3, 0.4), 0.02}, Vec3::Zero()},
      {geometry::HalfSpace{Vec3(0, 0, -0.1), Vec3::UnitZ()}, Vec3::Zero()}};
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, obs.size());
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  testsupport::FclArmChecker checker(arm, obs);
  std::vector<std::pair<int, int>> pairs;
  for (const ShapePair& p : model.self_pairs) pairs.emplace_back(p.a, p.b);
  checker.setSelfPairs(pairs);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int collisions = 0;
  for (int s = 0; s < 40; ++s) {
    ChainVec q(7);
    for (int i = 0; i < 7; ++i) {
      const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
      q[i] = j.q_min + (j.q_max - j.q_min) * u(rng);
    }
    const double t = 0.5 * s / 40.0;
    chainKinematics(arm, kin, q);
    poseArm(arm, model, d, kin);
    armClearance(model, d, obs, t);
    const testsupport::ArmStepClearance f = checker.check(q, t);
    // apart: the distances agree to FCL's GJK tolerance; penetrating: both negative
    if (d.clearance > 1e-6) {
      EXPECT_NEAR(f.obstacles, d.clearance, 1e-6) << "posture " << s;
      EXPECT_EQ(f.shape, d.closest_shape);
    } else {
      EXPECT_LT(f.obstacles, 0.0);
      ++collisions;
    }
    if (d.self_clearance > 1e-6) {
      EXPECT_NEAR(f.self, d.self_clearance, 1e-6) << "posture " << s;
    } else {
      EXPECT_LT(f.self, 0.0);
    }
    EXPECT_EQ(f.collision, d.clearance < 0.0 || d.self_clearance < 0.0) << "posture " << s;
  }
  EXPECT_GT(collisions, 0);  // both kinds of postures were seen
  EXPECT_LT(collisions, 40);
}

}  // namespace
}  // namespace impnav
