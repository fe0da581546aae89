// `impnav run` on the bundled arms (scenarios/examples/15_panda_reach.yaml, 16_ur5e_reach.yaml):
// exit 0, the target reached below the tolerance, the outputs of a run folder with n joints'
// columns and no non-finite number.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/hardening_support.hpp"

namespace impnav {
namespace {

using test::CliResult;
using test::fs::path;

void expectReached(const std::string& example, int dof) {
  const path dir = test::scratchDir(), out = dir / "out";
  const path file = path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples" / (example + ".yaml");
  const CliResult r = test::runCli({"run", file.string(), "--out", out.string(), "--no-plots"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("reached the target"), std::string::npos) << r.err;
  const nlohmann::json s = nlohmann::json::parse(test::readText(out / example / "summary.json"));
  EXPECT_EQ(s["dof"], dof);
  EXPECT_EQ(s["reached"], true);
  EXPECT_LT(s["final_error"].get<double>(), s["tolerance"].get<double>());
  EXPECT_EQ(s["max_abs_torque"].size(), static_cast<std::size_t>(dof));
  const std::string csv = test::readText(out / example / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,x,y,z,target_x,target_y,target_z,q1,", 0), 0u) << header;
  EXPECT_NE(header.find(",tau" + std::to_string(dof) + ",clearance,mode,"), std::string::npos)
      << header;
  EXPECT_EQ(header.find(",q" + std::to_string(dof + 1) + ","), std::string::npos) << header;
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(csv.find(bad), std::string::npos) << bad;
  EXPECT_TRUE(test::fs::exists(out / example / ".impnav-run"));
}

TEST(RunChainCli, PandaReachesItsTarget) { expectReached("15_panda_reach", 7); }

TEST(RunChainCli, Ur5eReachesItsMovingTarget) { expectReached("16_ur5e_reach", 6); }

// Whole-arm avoidance through the CLI (scenarios/examples/18_panda_bar.yaml,
// 19_panda_moving_sphere.yaml): reached with every link clear (the recorded whole-arm clearance
// positive), the closest link named in the last column, the obstacle written with its shape.
void expectClearReach(const std::string& example, const std::string& shape) {
  const path dir = test::scratchDir(), out = dir / "out";
  const path file = path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples" / (example + ".yaml");
  const CliResult r = test::runCli({"run", file.string(), "--out", out.string(), "--no-plots"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(test::readText(out / example / "summary.json"));
  EXPECT_EQ(s["reached"], true);
  EXPECT_GT(s["min_clearance"].get<double>(), 0.0);
  EXPECT_GT(s["min_self_clearance"].get<double>(), 0.0);
  EXPECT_EQ(s["controller"]["repulsion"]["range"], 0.05);
  EXPECT_TRUE(s["controller"]["self_collision"].is_object());
  if (shape == "sphere") {
    EXPECT_FALSE(s["obstacles"][0].contains("shape"));
    EXPECT_EQ(s["obstacles"][0]["velocity"].size(), 3u);
  } else {
    EXPECT_EQ(s["obstacles"][0]["shape"], shape);
  }
  const std::string csv = test::readText(out / example / "trajectory.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.substr(header.size() - 13), ",closest_link") << header;
  EXPECT_NE(csv.find(",panda_link5\n"), std::string::npos);
  for (const char* bad : {"nan", "inf"}) EXPECT_EQ(csv.find(bad), std::string::npos) << bad;
}

TEST(RunChainCli, PandaKeepsEveryLinkClearOfABarAndReaches) {
  expectClearReach("18_panda_bar", "capsule");
}

TEST(RunChainCli, PandaDucksUnderAMovingBallAndReaches) {
  expectClearReach("19_panda_moving_sphere", "sphere");
}

}  // namespace
}  // namespace impnav
