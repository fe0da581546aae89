// `impnav run` on the bundled arms (scenarios/examples/15_panda_reach.yaml, 16_ur5e_reach.yaml,
// 18, 19, 20_panda_rescaling.yaml):
// exit 0, the target reached below the tolerance, the outputs of a run folder with n joints'
// columns and no non-finite number.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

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

// Cartesian Rescaling on an arm from a file through the CLI (scenarios/examples/
// 20_panda_rescaling.yaml: a fast pose move beyond the Panda's effort limits): summary.json names
// the scheme, counts the `rescaled` rows (as many as trajectory.csv flags), no `saturated` row,
// every applied torque within the file's limits; the same file with `saturation: none` is clipped
// (`saturated`, torque_limit_exceeded) and leaves the straight line farther.
TEST(RunChainCli, PandaRescalesItsWhole6DCommandWithinTheEffortLimits) {
  const path dir = test::scratchDir(), out = dir / "out";
  const path file = path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples" / "20_panda_rescaling.yaml";
  std::string yaml = test::readText(file);
  const std::string key = "\n  saturation: rescale";  // the controller's key (not a comment)
  const std::size_t at = yaml.find(key);
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, key.size(), "\n  saturation: none");
  test::writeText(dir / "clipped.yaml", yaml);
  const CliResult r = test::runCli({"run", file.string(), (dir / "clipped.yaml").string(), "--out",
                                    out.string(), "--no-plots"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json s =
      nlohmann::json::parse(test::readText(out / "20_panda_rescaling" / "summary.json"));
  const nlohmann::json c = nlohmann::json::parse(test::readText(out / "clipped" / "summary.json"));
  EXPECT_EQ(s["controller"]["saturation"], "rescale");
  EXPECT_FALSE(c["controller"].contains("saturation"));
  EXPECT_EQ(s["reached"], true);
  EXPECT_EQ(c["reached"], true);
  const long rescaled = s["flags_count"]["rescaled"].get<long>();
  EXPECT_GT(rescaled, 0);
  EXPECT_EQ(s["flags_count"]["saturated"], 0);
  EXPECT_EQ(s["torque_limit_exceeded"], false);
  EXPECT_GT(c["flags_count"]["saturated"].get<long>(), 0);
  EXPECT_EQ(c["torque_limit_exceeded"], true);
  const std::vector<double> limits = {87, 87, 87, 87, 12, 12, 12};
  for (std::size_t i = 0; i < limits.size(); ++i)
    EXPECT_LE(s["max_abs_torque"][i].get<double>(), limits[i]) << i;
  EXPECT_GT(c["max_path_deviation"].get<double>(), 10.0 * s["max_path_deviation"].get<double>());
  const std::string csv = test::readText(out / "20_panda_rescaling" / "trajectory.csv");
  long rows = 0;
  for (std::size_t p = csv.find("rescaled"); p != std::string::npos; p = csv.find("rescaled", p + 1))
    ++rows;
  EXPECT_EQ(rows, rescaled);  // every step is recorded (record_every 1)
}

// Joint velocity limits through the CLI: a stiff reach of the Panda (K = 100, B = 20) goes beyond
// the file's velocity limits: summary.json says how far (the peak of max_i |q̇_i| / v_max,i, as
// trajectory.csv's qd columns have it at every step) and where; the done line says so. The
// example's gentle reach stays within them and its line says nothing of it.
TEST(RunChainCli, AReachBeyondTheVelocityLimitsIsReported) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "fast.yaml",
                  "robot: {model: panda}\n"
                  "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                  "target: [0.45, 0.15, 0.40]\n"
                  "controller: {stiffness: 100, damping: 20}\n"
                  "simulation: {dt: 0.002, duration: 1.0}\n");
  const path gentle = path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples" / "15_panda_reach.yaml";
  const CliResult r = test::runCli(
      {"run", (dir / "fast.yaml").string(), gentle.string(), "--out", out.string(), "--no-plots"},
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json s = nlohmann::json::parse(test::readText(out / "fast" / "summary.json"));
  const double ratio = s["max_joint_speed_ratio"].get<double>();
  EXPECT_GT(ratio, 1.0);
  EXPECT_EQ(s["joint_speed_limit_exceeded"], true);
  EXPECT_GT(s["joint_speed_limit_steps"].get<long>(), 0);
  const std::string joint = s["max_joint_speed_joint"].get<std::string>();
  ASSERT_EQ(joint.rfind("panda_joint", 0), 0u) << joint;
  const int k = std::stoi(joint.substr(11));  // panda_jointK is the K-th joint: column qdK
  const double limit = k <= 4 ? 2.175 : 2.61;  // robots/panda.urdf
  // the recorded rows' peak |qdK| / limit
  const std::string csv = test::readText(out / "fast" / "trajectory.csv");
  const std::vector<std::string> rows = test::lines(csv);
  std::size_t column = 0;
  {
    std::size_t at = 0, c = 0;
    const std::string& header = rows[0];
    while (at != std::string::npos) {
      const std::size_t next = header.find(',', at);
      if (header.substr(at, next == std::string::npos ? next : next - at) == "qd" + std::to_string(k))
        column = c;
      at = next == std::string::npos ? next : next + 1;
      ++c;
    }
  }
  ASSERT_GT(column, 0u);
  double peak = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::size_t at = 0;
    for (std::size_t c = 0; c < column; ++c) at = rows[i].find(',', at) + 1;
    peak = std::max(peak, std::abs(std::stod(rows[i].substr(at))) / limit);
  }
  EXPECT_NEAR(ratio, peak, 1e-12 * peak);
  EXPECT_NE(r.err.find("fast: done, "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(fmt::format("joint speeds over their limits in {} steps",
                                   s["joint_speed_limit_steps"].get<long>())),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("limit of " + joint), std::string::npos) << r.err;
  const nlohmann::json g =
      nlohmann::json::parse(test::readText(out / "15_panda_reach" / "summary.json"));
  EXPECT_LT(g["max_joint_speed_ratio"].get<double>(), 1.0);
  EXPECT_EQ(g["joint_speed_limit_steps"], 0);
  const std::string gentle_line = r.err.substr(r.err.find("15_panda_reach: done"));
  EXPECT_EQ(gentle_line.substr(0, gentle_line.find('\n')).find("joint speeds"), std::string::npos);
}

}  // namespace
}  // namespace impnav
