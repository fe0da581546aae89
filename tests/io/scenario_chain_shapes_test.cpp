// Obstacle shapes, moving obstacles and the whole-arm repulsion keys of chain scenarios
// (src/io/scenario_scene.cpp parseShapeObstacles, src/io/scenario_chain.cpp): every shape is read
// into its geometry::Shape, the repulsion keys reach ChainScenario::repulsion, and every bad
// input is one Error naming the key. (The same bad inputs through the real CLI:
// tests/apps/run_chain_shapes_cli_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/joint_limit_repulsion.hpp"
#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "impnav/model/parameters.hpp"
#include "support/elbow3_urdf.hpp"
#include "support/scenario_errors.hpp"

namespace impnav {
namespace {

constexpr const char* kPanda = "robot: {model: panda}\n"
                               "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                               "target: [0.45, 0.15, 0.40]\n";


ChainScenario chainOf(const std::string& yaml) { return testsupport::chainScenarioOf(yaml, "shapes.yaml"); }
using testsupport::expectScenarioError;

TEST(ScenarioChainShapes, EveryShapeIsReadIntoItsGeometry) {
  const ChainScenario s = chainOf(std::string(kPanda) +
      "obstacles:\n"
      "  - {center: [0.6, 0.5, 0.4], radius: 0.05}\n"
      "  - {shape: sphere, center: [0.6, -0.5, 0.4], radius: 0.04, velocity: [0, 0.1, 0]}\n"
      "  - {shape: box, center: [0.7, 0, 0.2], size: [0.1, 0.2, 0.02],\n"
      "     orientation: {rpy: [0, 0, 1.5707963267948966]}}\n"
      "  - {shape: capsule, from: [0.8, -0.2, 0.3], to: [0.8, 0.2, 0.3], radius: 0.03}\n"
      "  - {shape: cylinder, center: [-0.5, 0.2, 0.3], axis: [0, 0, 2], height: 0.4, radius: 0.04}\n"
      "  - {shape: plane, point: [0, 0, -0.2], normal: [0, 0, 3]}\n");
  ASSERT_EQ(s.obstacles.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(s.obstacles[i].index, static_cast<int>(i));
    EXPECT_EQ(s.obstacles[i].label, fmt::format("obstacles[{}]", i));
  }
  const auto& sp = std::get<geometry::Sphere>(s.obstacles[0].shape.shape);
  EXPECT_EQ(sp.center, Vec3(0.6, 0.5, 0.4));
  EXPECT_EQ(sp.radius, 0.05);
  EXPECT_FALSE(s.obstacles[0].moving());
  EXPECT_TRUE(s.obstacles[1].moving());
  EXPECT_EQ(s.obstacles[1].shape.velocity, Vec3(0, 0.1, 0));
  const auto& box = std::get<geometry::Box>(s.obstacles[2].shape.shape);
  EXPECT_EQ(box.size, Vec3(0.1, 0.2, 0.02));
  // yaw 90°: the box's x axis along the base's y
  EXPECT_LT((box.rotation.col(0) - Vec3::UnitY()).norm(), 1e-12);
  const auto& cap = std::get<geometry::Capsule>(s.obstacles[3].shape.shape);
  EXPECT_EQ(cap.a, Vec3(0.8, -0.2, 0.3));
  EXPECT_EQ(cap.b, Vec3(0.8, 0.2, 0.3));
  const auto& cyl = std::get<geometry::Cylinder>(s.obstacles[4].shape.shape);
  EXPECT_EQ(cyl.axis, Vec3::UnitZ());  // normalised
  EXPECT_EQ(cyl.height, 0.4);
  const auto& plane = std::get<geometry::HalfSpace>(s.obstacles[5].shape.shape);
  EXPECT_EQ(plane.normal, Vec3::UnitZ());
  EXPECT_EQ(plane.point, Vec3(0, 0, -0.2));
  // Self-collision is on by default for an arm with collision shapes; no obstacle repulsion
  // without the key.
  EXPECT_TRUE(s.repulsion.self.enabled);
  EXPECT_FALSE(s.repulsion.obstacles.enabled);
}

TEST(ScenarioChainShapes, RepulsionAndSelfCollisionKeys) {
  ChainScenario s = chainOf(std::string(kPanda) +
                            "controller: {repulsion: {gain: 3000, range: 0.05, damping: 10},\n"
                            "             self_collision: {gain: 2000, range: 0.02}}\n");
  EXPECT_TRUE(s.repulsion.obstacles.enabled);
  EXPECT_EQ(s.repulsion.obstacles.gain, 3000.0);
  EXPECT_EQ(s.repulsion.obstacles.range, 0.05);
  EXPECT_EQ(s.repulsion.obstacles.damping, 10.0);
  EXPECT_TRUE(s.repulsion.self.enabled);
  EXPECT_EQ(s.repulsion.self.gain, 2000.0);
  EXPECT_EQ(s.repulsion.self.range, 0.02);
  EXPECT_EQ(s.repulsion.self.damping, ChainScenario::defaultArmRepulsion().self.damping);
  s = chainOf(std::string(kPanda) + "controller: {self_collision: false}\n");
  EXPECT_FALSE(s.repulsion.self.enabled);
  s = chainOf(std::string(kPanda) + "controller: {repulsion: {gain: 1, range: 0.1}}\n");
  EXPECT_EQ(s.repulsion.obstacles.damping, 0.0);
}

// controller.joint_limit_repulsion (control/joint_limit_repulsion.hpp): off by default; true
// gives the default gains; a map the keys it names over them; a bad value is an error naming it.
TEST(ScenarioChainShapes, JointLimitRepulsionKey) {
  const RepulsionParams d = defaultJointLimitRepulsion();
  ChainScenario s = chainOf(kPanda);
  EXPECT_FALSE(s.joint_limit_repulsion.enabled);
  s = chainOf(std::string(kPanda) + "controller: {joint_limit_repulsion: true}\n");
  EXPECT_TRUE(s.joint_limit_repulsion.enabled);
  EXPECT_EQ(s.joint_limit_repulsion.gain, d.gain);
  EXPECT_EQ(s.joint_limit_repulsion.range, d.range);
  EXPECT_EQ(s.joint_limit_repulsion.damping, d.damping);
  s = chainOf(std::string(kPanda) + "controller: {joint_limit_repulsion: {range: 0.3, damping: 5}}\n");
  EXPECT_TRUE(s.joint_limit_repulsion.enabled);
  EXPECT_EQ(s.joint_limit_repulsion.gain, d.gain);
  EXPECT_EQ(s.joint_limit_repulsion.range, 0.3);
  EXPECT_EQ(s.joint_limit_repulsion.damping, 5.0);
  s = chainOf(std::string(kPanda) + "controller: {joint_limit_repulsion: false}\n");
  EXPECT_FALSE(s.joint_limit_repulsion.enabled);
  expectScenarioError(std::string(kPanda) + "controller: {joint_limit_repulsion: {range: 0}}\n",
              "controller.joint_limit_repulsion.range", "");
  expectScenarioError(std::string(kPanda) + "controller: {joint_limit_repulsion: {stiffness: 3}}\n",
              "controller.joint_limit_repulsion.stiffness", "unknown key");
  expectScenarioError(std::string(kPanda) + "controller: {joint_limit_repulsion: 3}\n",
              "controller.joint_limit_repulsion", "expected true, false or");
  const std::string e = "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\ntarget: [0.50, -0.10, 0.25]\n";
  expectScenarioError(e + "controller: {joint_limit_repulsion: true}\n", "controller.joint_limit_repulsion",
              "unknown key");
}

TEST(ScenarioChainShapes, NavigationKeys) {
  // absent: off (traps are still detected with the defaults)
  ChainScenario s = chainOf(std::string(kPanda) + "controller: {repulsion: {gain: 3000, range: 0.05}}\n");
  EXPECT_FALSE(s.navigation.enabled);
  EXPECT_EQ(s.navigation.trap_speed, NavigationParams{}.trap_speed);
  EXPECT_EQ(s.navigation.trap_time, NavigationParams{}.trap_time);
  s = chainOf(std::string(kPanda) +
              "controller: {repulsion: {gain: 3000, range: 0.05},\n"
              "             navigation: {gain: 1.5, trap_speed: 0.01, trap_time: 1.5}}\n");
  EXPECT_TRUE(s.navigation.enabled);
  EXPECT_EQ(s.navigation.gain, 1.5);
  EXPECT_EQ(s.navigation.trap_speed, 0.01);
  EXPECT_EQ(s.navigation.trap_time, 1.5);
}

// A sphere around the posed capsule of `link` at the ready posture (its centre on the capsule's
// axis): the start penetrates it.
std::string sphereOnLink(const std::string& link) {
  const Chain arm = loadBundledArm("panda");
  ChainVec q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, q);
  for (const ChainShape& s : arm.shapes)
    if (s.link == link) {
      const Vec3 c = bodyPose(kin, s.body).apply(s.origin);
      return fmt::format("obstacles:\n  - {{center: [0.9, 0.9, 0.9], radius: 0.01}}\n"
                         "  - {{shape: sphere, center: [{:.17g}, {:.17g}, {:.17g}], radius: 0.01}}\n",
                         c[0], c[1], c[2]);
    }
  ADD_FAILURE() << "no shape on " << link;
  return "";
}

TEST(ScenarioChainShapes, AStartThatPenetratesNamesTheObstacleAndTheLink) {
  // (the first link in the file's order whose shape holds that point is named)
  expectScenarioError(std::string(kPanda) + sphereOnLink("panda_link3"), "start",
              "the arm's link 'panda_link");
  expectScenarioError(std::string(kPanda) + sphereOnLink("panda_link3"), "start",
              "touches or penetrates obstacles[1] (center (");
  // The half-space above z = 0.6 m (normal down): the tool point (z = 0.49 m) is free, the
  // forearm (up to 0.79 m) is not.
  expectScenarioError(std::string(kPanda) + "obstacles: [{shape: plane, point: [0, 0, 0.6], normal: [0, 0, -1]}]\n",
              "start", "touches or penetrates obstacles[0] (a plane)");
}

// A posture within the limits where a self pair (not excluded) penetrates: found from a fixed
// seed among random postures.
ChainVec selfPenetratingPosture(std::string& links) {
  const Chain arm = loadBundledArm("panda");
  // the loader's self pairs: no robot.home, pairs within 2R at q = 0 left out
  const ArmRepulsionModel model =
      makeArmRepulsionModel(arm, 0, {}, 2.0 * ChainScenario::defaultArmRepulsion().self.range);
  ChainData kin = makeChainData(arm);
  std::vector<geometry::Shape> posed(arm.shapes.size());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 5000; ++trial) {
    ChainVec q(7);
    for (int i = 0; i < 7; ++i)
      q[i] = arm.joints[i].q_min + u(rng) * (arm.joints[i].q_max - arm.joints[i].q_min);
    chainKinematics(arm, kin, q);
    poseChainShapes(arm, kin, model.shapes, posed);
    for (const ShapePair& p : model.self_pairs) {
      const double d = geometry::signedDistance(posed[static_cast<std::size_t>(p.a)],
                                                posed[static_cast<std::size_t>(p.b)]).distance;
      if (d > 0.0) continue;
      if (d > -0.005) break;  // the first touching pair must be clearly inside
      links = fmt::format("'{}' and '{}'", arm.shapes[static_cast<std::size_t>(p.a)].link,
                          arm.shapes[static_cast<std::size_t>(p.b)].link);
      return q;
    }
  }
  return {};
}

TEST(ScenarioChainShapes, AStartThatPenetratesItselfNamesTheLinks) {
  std::string links;
  const ChainVec q = selfPenetratingPosture(links);
  ASSERT_EQ(q.size(), 7) << "no self-penetrating posture found";
  const std::string head = fmt::format(
      "robot: {{model: panda}}\nstart: {{joints: [{:.17g}, {:.17g}, {:.17g}, {:.17g}, {:.17g}, "
      "{:.17g}, {:.17g}]}}\ntarget: [0.45, 0.15, 0.40]\n",
      q[0], q[1], q[2], q[3], q[4], q[5], q[6]);
  // The first penetrating pair in the self-pair order is the one named.
  expectScenarioError(head, "start", "the arm's links " + links + " touch or penetrate each other");
  // Switched off, the same start loads.
  EXPECT_NO_THROW(parseScenario(head + "controller: {self_collision: false}\n", "ok.yaml"));
}

TEST(ScenarioChainShapes, DegenerateShapesNameTheKey) {
  const std::string p = kPanda;
  auto obs = [&](const std::string& item) {
    return p + "obstacles:\n  - {center: [0.9, 0.9, 0.9], radius: 0.01}\n  - {center: [0.9, -0.9, 0.9], radius: 0.01}\n  - " + item + "\n";
  };
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 0.2], size: [0.1, 0, 0.1]}"), "obstacles[2].size",
              "every edge length must be > 0 (at least 1e-09 m), got (0.1, 0, 0.1)");
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 0.2], size: [0.1, -0.2, 0.1]}"), "obstacles[2].size",
              "every edge length must be > 0");
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 0.2], size: [0.1, 0.1]}"), "obstacles[2].size",
              "expected 3");
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 0.2], size: [0.1, 0.1, 0.1], orientation: "
                  "{quaternion: [0, 0, 0, 0]}}"),
              "obstacles[2].orientation.quaternion", "not a unit quaternion");
  expectScenarioError(obs("{shape: sphere, center: [0.8, 0, 0.2], radius: 0}"), "obstacles[2].radius",
              "must be a number > 0");
  expectScenarioError(obs("{shape: capsule, from: [0.8, 0, 0.2], to: [0.8, 0, 0.2], radius: 0.02}"),
              "obstacles[2].to", "zero-length capsule");
  expectScenarioError(obs("{shape: capsule, from: [0.8, 0, 0.2], to: [0.8, 0.1, 0.2], radius: -1}"),
              "obstacles[2].radius", "> 0");
  expectScenarioError(obs("{shape: cylinder, center: [0.8, 0, 0.2], axis: [0, 0, 0], height: 0.1, radius: 0.02}"),
              "obstacles[2].axis", "the axis must not be zero");
  expectScenarioError(obs("{shape: cylinder, center: [0.8, 0, 0.2], axis: [0, 0, 1], height: 0, radius: 0.02}"),
              "obstacles[2].height", "> 0");
  expectScenarioError(obs("{shape: plane, point: [0, 0, -0.1], normal: [0, 0, 0]}"), "obstacles[2].normal",
              "the normal must not be zero");
  expectScenarioError(obs("{shape: plane, point: [0, 0, .nan], normal: [0, 0, 1]}"), "obstacles[2].point[2]",
              "NaN and infinity are not allowed");
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 0.2], size: [0.1, 0.1, .inf]}"), "obstacles[2].size[2]",
              "NaN and infinity are not allowed");
  expectScenarioError(obs("{shape: sphere, center: [0.8, 0, 0.2], radius: 0.02, velocity: [1e9, 0, 0]}"),
              "obstacles[2].velocity", "speeds beyond");
  expectScenarioError(obs("{shape: torus, center: [0.8, 0, 0.2]}"), "obstacles[2].shape", "torus");
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 0.2], radius: 0.1}"), "obstacles[2].radius",
              "not a key of a box (a box has center, size and orientation)");
  expectScenarioError(obs("{shape: capsule, from: [0.8, 0, 0.2], radius: 0.1}"), "obstacles[2].to",
              "missing");
  expectScenarioError(obs("{shape: box, center: [0.8, 0, 2000], size: [0.1, 0.1, 0.1]}"),
              "obstacles[2].center", "beyond ±1000 m");
}

TEST(ScenarioChainShapes, TargetInsideAShapeIsRefused) {
  expectScenarioError(std::string(kPanda) +
                  "obstacles: [{shape: box, center: [0.45, 0.15, 0.40], size: [0.05, 0.05, 0.05]}]\n",
              "target", "inside (or on) obstacles[0] (a box)");
}

TEST(ScenarioChainShapes, RepulsionOrSelfCollisionNeedCollisionGeometry) {
  // elbow3 written as a URDF without <collision>: the repulsion has nothing to act on.
  const std::filesystem::path dir = std::filesystem::path(IMPNAV_TEST_TMP) / "scenario_chain_shapes";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "elbow.urdf", std::ios::binary) << testsupport::elbow3Urdf(elbow3Parameters());
  const std::string head = "robot: {file: '" + (dir / "elbow.urdf").string() +
                           "'}\nstart: {joints: [0.3, 0.5, -1]}\ntarget: [0.5, -0.1, 0.25]\n";
  const ChainScenario s = chainOf(head);
  ASSERT_FALSE(s.hasShapes());
  EXPECT_FALSE(s.repulsion.self.enabled);
  expectScenarioError(head + "controller: {repulsion: {gain: 1, range: 0.1}}\n", "controller.repulsion",
              "needs the arm's collision geometry");
  expectScenarioError(head + "controller: {self_collision: true}\n", "controller.self_collision",
              "needs the arm's collision geometry");
  // Without collision shapes an obstacle of any shape is sensed from the tool point.
  const ChainScenario b = chainOf(head + "obstacles: [{shape: box, center: [0.4, 0.3, 0.1], size: [0.1, 0.1, 0.1]}]\n");
  EXPECT_EQ(b.obstacles.size(), 1u);
}

TEST(ScenarioChainShapes, ThesisArmsKeepSpheresOnly) {
  const std::string e = "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\ntarget: [0.50, -0.10, 0.25]\n";
  EXPECT_NO_THROW(parseScenario(e + "obstacles: [{shape: sphere, center: [0.4, 0, 0.6], radius: 0.05}]\n",
                                "ok.yaml"));
  expectScenarioError(e + "obstacles: [{shape: box, center: [0.4, 0, 0.6], size: [0.1, 0.1, 0.1]}]\n",
              "obstacles[0].shape", "elbow3 takes sphere obstacles only");
  expectScenarioError(e + "obstacles: [{center: [0.4, 0, 0.6], radius: 0.05, velocity: [0, 0.1, 0]}]\n",
              "obstacles[0].velocity", "a moving obstacle is for arms from files");
  expectScenarioError(e + "controller: {self_collision: true}\n", "controller.self_collision", "unknown key");
}

}  // namespace
}  // namespace impnav
