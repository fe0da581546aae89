// The time picture of a run with a pose target (src/report/plot_time.cpp, docs/poses.md): a
// fourth panel with the position error and the rotation error (column rot_error, right axis,
// scaled to its data); a run without an orientation keeps the thesis' three panels.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "impnav/core/rotation.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/report/plot.hpp"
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

fs::path writeRun(const std::string& name, bool orientation) {
  ChainScenario s;
  s.name = name;
  s.robot = "panda";
  s.chain = std::make_shared<const Chain>(loadBundledArm("panda"));
  s.start_q = ChainVec(7);
  s.start_q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  ChainData d = makeChainData(*s.chain);
  chainKinematics(*s.chain, d, s.start_q);
  s.start_x = d.tool_p;
  s.target.position = d.tool_p + Vec3(0.05, 0.05, -0.05);
  if (orientation) s.target_orientation = Eigen::Quaterniond(rotationFromRpy(Vec3(0.4, 0, 0)) * d.tool_R);
  s.dt = 0.004;
  s.duration = 1.0;
  const ChainSimResult r = simulate(s);
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "report_plot_pose" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "trajectory.csv") << trajectoryCsv(r);
  std::ofstream(dir / "summary.json") << summaryJson(s, r).dump(2);
  return dir;
}

TEST(PlotPose, APoseRunGetsTheRotationErrorPanel) {
  const fs::path dir = writeRun("pose", true);
  PlotOptions o;
  o.png = false;  // svg only: quicker, and the script is what is checked
  plotRun(dir, o);
  const std::string gp = slurp(dir / "plot.gp");
  EXPECT_NE(gp.find("set multiplot layout 4,1"), std::string::npos);
  EXPECT_NE(gp.find("(d) position error and rotation error"), std::string::npos);
  EXPECT_NE(gp.find("c_rot_error axes x1y2"), std::string::npos);
  // the right axis covers the data: the start error 0.4 rad, padded by 6 %
  const std::size_t at = gp.find("set y2range [0:");
  ASSERT_NE(at, std::string::npos);
  const double hi = std::stod(gp.substr(at + 15));
  EXPECT_GT(hi, 0.4);
  EXPECT_LT(hi, 0.5);
  EXPECT_TRUE(fs::exists(dir / "time.svg"));
}

TEST(PlotPose, APositionRunKeepsThreePanels) {
  const fs::path dir = writeRun("position", false);
  PlotOptions o;
  o.png = false;  // svg only: quicker, and the script is what is checked
  plotRun(dir, o);
  const std::string gp = slurp(dir / "plot.gp");
  EXPECT_NE(gp.find("set multiplot layout 3,1"), std::string::npos);
  EXPECT_EQ(gp.find("rotation error"), std::string::npos);
}

}  // namespace
}  // namespace impnav
