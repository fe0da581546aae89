// The pose keys of a scenario of an arm from a file (src/io/scenario_chain.cpp, docs/poses.md):
// controller.orientation reaches the controller, and an arm of fewer than 6 joints cannot be
// given a target orientation (one Error naming the key).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "support/elbow3_urdf.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioChainPose, OrientationGainsReachTheController) {
  const AnyScenario any = parseScenario(
      "robot: {model: panda}\nstart: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
      "target: {position: [0.45, 0.15, 0.40], orientation: {rpy: [3.14159, 0, 0]}}\n"
      "controller: {orientation: {stiffness: 7.0, damping: 3.0}}\n"
      "success: {rotation_tolerance: 0.02}\n",
      "pose.yaml");
  const ChainScenario& s = std::get<ChainScenario>(any);
  EXPECT_EQ(s.controller.orientation.stiffness, 7.0);
  EXPECT_EQ(s.controller.orientation.damping, 3.0);
  EXPECT_EQ(s.rotation_tolerance, 0.02);
  ASSERT_TRUE(s.target_orientation);
}

TEST(ScenarioChainPose, AnArmOfFewerThanSixJointsCannotHoldAPose) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "scenario_chain_pose";
  fs::create_directories(dir / "arms");
  std::ofstream(dir / "arms" / "elbow.urdf") << testsupport::elbow3Urdf(elbow3Parameters());
  std::ofstream(dir / "s.yaml") << "robot: {file: arms/elbow.urdf}\nstart: {joints: [0.3, 0.5, -1]}\n"
                                   "target: {position: [0.5, -0.1, 0.25], "
                                   "orientation: {quaternion: [1, 0, 0, 0]}}\n";
  try {
    loadScenario(dir / "s.yaml");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.key(), "target.orientation") << m;
    EXPECT_NE(m.find("at least 6 joints"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace impnav
