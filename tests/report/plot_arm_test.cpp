// The stick figure of an arm from a file in its path pictures (src/report/plot_arm.cpp): the
// base, the joint origins and the tool point at a few instants, by the chain's kinematics from the
// recorded joints, in the 3-D view and both projections; the tool frame's axes for a pose run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "impnav/core/rotation.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/report/plot.hpp"
#include "impnav/report/trajectory.hpp"
#include "impnav/sim/chain_simulate.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ArmRun {
  fs::path dir;
  ChainScenario scenario;
  ChainSimResult result;
};

ArmRun writeRun(const std::string& name, bool orientation) {
  ArmRun run;
  ChainScenario& s = run.scenario;
  s.name = name;
  s.robot = "panda";
  s.robot_file = bundledArmFile("panda").string();
  s.chain = std::make_shared<const Chain>(loadBundledArm("panda"));
  s.start_q = ChainVec(7);
  s.start_q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  ChainData d = makeChainData(*s.chain);
  chainKinematics(*s.chain, d, s.start_q);
  s.start_x = d.tool_p;
  s.target.position = d.tool_p + Vec3(0.1, 0.1, -0.1);
  if (orientation)
    s.target_orientation = Eigen::Quaterniond(rotationFromRpy(Vec3(0.4, 0, 0)) * d.tool_R);
  s.dt = 0.004;
  s.duration = 1.0;
  run.result = simulate(s);
  run.dir = fs::path(IMPNAV_TEST_TMP) / "report_plot_arm" / name;
  fs::remove_all(run.dir);
  fs::create_directories(run.dir);
  std::ofstream(run.dir / "trajectory.csv") << trajectoryCsv(run.result);
  std::ofstream(run.dir / "summary.json") << summaryJson(s, run.result).dump(2);
  return run;
}

// The rows of datablock `$name` of a script, split into its indices (two blank lines apart).
std::vector<std::vector<std::vector<double>>> datablock(const std::string& gp,
                                                        const std::string& name) {
  const std::size_t at = gp.find("$" + name + " << EOD\n");
  EXPECT_NE(at, std::string::npos) << name;
  std::vector<std::vector<std::vector<double>>> out(1);
  if (at == std::string::npos) return {};
  std::istringstream in(gp.substr(at));
  std::string line;
  std::getline(in, line);
  int blanks = 0;
  while (std::getline(in, line) && line != "EOD") {
    if (line.empty()) {
      if (++blanks == 2) out.emplace_back();
      continue;
    }
    blanks = 0;
    std::vector<double> row;
    std::istringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) row.push_back(std::stod(f));
    out.back().push_back(row);
  }
  return out;
}

TEST(PlotArm, TheArmIsDrawnFromTheRecordedJointsInEveryPathPicture) {
  const ArmRun run = writeRun("arm_position", false);
  PlotOptions o;
  o.png = false;  // svg only: quicker, and the script is what is checked
  const PlotResult pr = plotRun(run.dir, o);
  EXPECT_EQ(pr.pictures.size(), 4u);
  const std::string gp = slurp(run.dir / "plot.gp");
  const auto arm = datablock(gp, "arm");
  ASSERT_EQ(arm.size(), 5u);  // five instants
  const Chain& chain = *run.scenario.chain;
  ChainData d = makeChainData(chain);
  const auto& records = run.result.records;
  for (std::size_t k = 0; k < arm.size(); ++k) {
    ASSERT_EQ(arm[k].size(), 9u);  // base, 7 joint origins, tool point
    // Instants evenly spread from the first row to the last: the row nearest each.
    const double t = records.back().t * static_cast<double>(k) / 4.0;
    const ChainStepRecord* nearest = &records.front();
    for (const ChainStepRecord& rec : records)
      if (std::abs(rec.t - t) < std::abs(nearest->t - t)) nearest = &rec;
    chainKinematics(chain, d, nearest->q);
    EXPECT_EQ(arm[k][0], (std::vector<double>{0, 0, 0}));
    for (int i = 0; i < 7; ++i)
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(arm[k][static_cast<std::size_t>(i + 1)][c], d.p[i][c], 1e-12) << k << " " << i;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(arm[k][8][c], nearest->x[c], 1e-12);  // the recorded tool point
      EXPECT_NEAR(arm[k][8][c], d.tool_p[c], 1e-12);
    }
  }
  // In the 3-D view and both projections; no frames without an orientation.
  EXPECT_NE(gp.find("$arm index 0 using 1:2:3 with linespoints"), std::string::npos);
  EXPECT_NE(gp.find("$arm index 4 using 1:2 with linespoints"), std::string::npos);
  EXPECT_NE(gp.find("$arm index 4 using 1:3 with linespoints"), std::string::npos);
  EXPECT_EQ(gp.find("$frames"), std::string::npos);
  // The picture holds the whole arm: the x-y range reaches the base.
  const std::size_t xr = gp.find("set xrange [", gp.find("path_xy"));
  ASSERT_NE(xr, std::string::npos);
  EXPECT_LT(std::stod(gp.substr(xr + 12)), 0.0);
}

TEST(PlotArm, APoseRunShowsTheToolFrameAtTheSameInstants) {
  const ArmRun run = writeRun("arm_pose", true);
  PlotOptions o;
  o.png = false;
  plotRun(run.dir, o);
  const std::string gp = slurp(run.dir / "plot.gp");
  const auto arm = datablock(gp, "arm");
  const auto frames = datablock(gp, "frames");
  ASSERT_EQ(arm.size(), 5u);
  ASSERT_EQ(frames.size(), 3u);  // the x, y and z axes
  const auto& records = run.result.records;
  for (std::size_t k = 0; k < arm.size(); ++k) {
    const double t = records.back().t * static_cast<double>(k) / 4.0;
    const ChainStepRecord* nearest = &records.front();
    for (const ChainStepRecord& rec : records)
      if (std::abs(rec.t - t) < std::abs(nearest->t - t)) nearest = &rec;
    const Mat3 R = rotationFromQuaternion(nearest->quat);  // the recorded tool frame
    for (int a = 0; a < 3; ++a) {
      const std::vector<double>& row = frames[static_cast<std::size_t>(a)][k];
      ASSERT_EQ(row.size(), 6u);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(row[static_cast<std::size_t>(c)], arm[k][8][c], 1e-12);  // at the tool point
        EXPECT_NEAR(row[static_cast<std::size_t>(3 + c)], 0.08 * R(c, a), 1e-9) << k << " " << a;
      }
    }
  }
  for (const char* using_ : {"using 1:2:3:4:5:6 with vectors", "using 1:2:4:5 with vectors",
                             "using 1:3:4:6 with vectors"})
    EXPECT_NE(gp.find(std::string("$frames index 2 ") + using_), std::string::npos) << using_;
}

TEST(PlotArm, WithoutTheArmsFileThePathIsDrawnAlone) {
  const ArmRun run = writeRun("arm_gone", false);
  nlohmann::json j = nlohmann::json::parse(slurp(run.dir / "summary.json"));
  j["robot_file"] = (run.dir / "no-such-arm.urdf").string();
  std::ofstream(run.dir / "summary.json") << j.dump(2);
  PlotOptions o;
  o.png = false;
  const PlotResult pr = plotRun(run.dir, o);
  EXPECT_EQ(pr.pictures.size(), 4u);
  EXPECT_EQ(slurp(run.dir / "plot.gp").find("$arm"), std::string::npos);
}

}  // namespace
}  // namespace impnav
