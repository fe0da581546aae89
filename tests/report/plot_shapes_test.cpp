// Obstacles other than spheres in the path pictures (src/report/plot_shapes.cpp): boxes by their
// projected edges, capsules and cylinders by their outlines, a plane by its trace within the
// picture, moving obstacles at the start and at the end of the run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "impnav/report/plot.hpp"
#include "report/synth.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using Line = std::vector<std::array<double, 3>>;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The polylines of datablock `$name` (one blank line apart).
std::vector<Line> polylines(const std::string& gp, const std::string& name) {
  std::vector<Line> out;
  const std::size_t at = gp.find("$" + name + " << EOD\n");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return out;
  std::istringstream in(gp.substr(at));
  std::string line;
  std::getline(in, line);
  out.emplace_back();
  while (std::getline(in, line) && line != "EOD") {
    if (line.empty()) {
      out.emplace_back();
      continue;
    }
    std::array<double, 3> p{};
    std::sscanf(line.c_str(), "%lf,%lf,%lf", &p[0], &p[1], &p[2]);
    out.back().push_back(p);
  }
  while (!out.empty() && out.back().empty()) out.pop_back();
  return out;
}

// A 3-D run whose summary lists one obstacle of each kind (the second one moving).
fs::path writeRun(const std::string& name, const nlohmann::json& obstacles) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "report_plot_shapes" / name;
  fs::remove_all(dir);
  testing::SynthRun run = testing::spatialAroundSphere("shapes");
  run.duration = 2.0;
  testing::writeSynthRun(dir, run);
  nlohmann::json j = nlohmann::json::parse(slurp(dir / "summary.json"));
  j["obstacles"] = obstacles;
  std::ofstream(dir / "summary.json") << j.dump(2);
  return dir;
}

TEST(PlotShapes, EachShapeIsDrawnByItsOutlineInTheProjectionsAndTheView) {
  const nlohmann::json obstacles = nlohmann::json::parse(R"([
    {"shape": "box", "center": [0.3, 0.1, 0.2], "size": [0.1, 0.04, 0.06],
     "orientation": {"quaternion": [1, 0, 0, 0]}},
    {"shape": "capsule", "from": [0.35, -0.2, 0.3], "to": [0.45, -0.1, 0.3], "radius": 0.02,
     "velocity": [0.0, 0.05, 0.0]},
    {"shape": "cylinder", "center": [0.5, 0.15, 0.25], "axis": [0, 0, 1], "height": 0.1,
     "radius": 0.03},
    {"shape": "plane", "point": [0, 0, 0.1], "normal": [0, 0, 1]},
    {"center": [0.4, 0.0, 0.25], "radius": 0.05}
  ])");
  const fs::path dir = writeRun("each_shape", obstacles);
  PlotOptions o;
  o.png = false;
  const PlotResult pr = plotRun(dir, o);  // gnuplot draws it (a bad script would throw)
  EXPECT_EQ(pr.pictures.size(), 4u);
  const std::string gp = slurp(dir / "plot.gp");

  // x–y: the box's 12 projected edges, the capsule's and the cylinder's outlines, the plane
  // (parallel to the picture) as the picture's own rectangle.
  const std::vector<Line> xy = polylines(gp, "solids_xy");
  ASSERT_EQ(xy.size(), 12u + 3u);
  for (std::size_t k = 0; k < 12; ++k) {
    ASSERT_EQ(xy[k].size(), 2u);
    for (const auto& p : xy[k]) {
      EXPECT_NEAR(std::abs(p[0] - 0.3), 0.05, 1e-12);
      EXPECT_NEAR(std::abs(p[1] - 0.1), 0.02, 1e-12);
    }
  }
  const Line& capsule = xy[12];
  double along_max = 0.0;
  for (const auto& p : capsule) {  // every point at the radius from the core segment
    const double t = std::clamp(((p[0] - 0.35) * 0.1 + (p[1] + 0.2) * 0.1) / 0.02, 0.0, 1.0);
    EXPECT_NEAR(std::hypot(p[0] - (0.35 + 0.1 * t), p[1] - (-0.2 + 0.1 * t)), 0.02, 1e-12);
    along_max = std::max(along_max, ((p[0] - 0.4) + (p[1] + 0.15)) / std::sqrt(2.0));
  }
  EXPECT_NEAR(along_max, 0.5 * std::sqrt(0.02) + 0.02, 1e-3);  // the cap's tip (sampled circle)
  EXPECT_EQ(capsule.front(), capsule.back());                   // closed
  for (const auto& p : xy[13]) EXPECT_NEAR(std::hypot(p[0] - 0.5, p[1] - 0.15), 0.03, 1e-12);
  // x–z: the cylinder (axis z) is its rectangle, the plane z = 0.1 its trace, a line.
  const std::vector<Line> xz = polylines(gp, "solids_xz");
  ASSERT_EQ(xz.size(), 15u);
  double zlo = 1, zhi = -1, xlo = 1, xhi = -1;
  for (const auto& p : xz[13]) {
    zlo = std::min(zlo, p[2]), zhi = std::max(zhi, p[2]), xlo = std::min(xlo, p[0]), xhi = std::max(xhi, p[0]);
  }
  EXPECT_NEAR(zlo, 0.2, 1e-12);
  EXPECT_NEAR(zhi, 0.3, 1e-12);
  EXPECT_NEAR(xlo, 0.47, 1e-12);
  EXPECT_NEAR(xhi, 0.53, 1e-12);
  ASSERT_GE(xz[14].size(), 2u);
  for (const auto& p : xz[14]) EXPECT_NEAR(p[2], 0.1, 1e-12);
  // The view: the plane cut to the picture's box lies in z = 0.1 and spans it.
  const std::vector<Line> view = polylines(gp, "solids_xyz");
  ASSERT_FALSE(view.empty());
  const Line& plane = view.back();
  EXPECT_GE(plane.size(), 5u);  // a closed quadrilateral
  for (const auto& p : plane) EXPECT_NEAR(p[2], 0.1, 1e-12);
  // The moving capsule at the run's end (t = 2 s): moved by 0.1 m along y; nothing else moves.
  const std::vector<Line> end = polylines(gp, "solids_xy_end");
  ASSERT_EQ(end.size(), 1u);
  ASSERT_GE(end[0].size(), 40u);
  for (const auto& p : end[0]) {  // at the radius from the moved core segment
    const double t = std::clamp(((p[0] - 0.35) * 0.1 + (p[1] + 0.1) * 0.1) / 0.02, 0.0, 1.0);
    EXPECT_NEAR(std::hypot(p[0] - (0.35 + 0.1 * t), p[1] - (-0.1 + 0.1 * t)), 0.02, 1e-12);
  }
  EXPECT_NE(gp.find("moving obstacle at t = 2 s"), std::string::npos);
  // The sphere is drawn as before (a circle object), not among the outlines.
  EXPECT_NE(gp.find("set object 1 circle at 0.4,0"), std::string::npos);
}

TEST(PlotShapes, AMovingSphereIsDrawnAtItsEndToo) {
  const fs::path dir = writeRun("moving_sphere", nlohmann::json::parse(
      R"([{"center": [0.4, 0.0, 0.25], "radius": 0.05, "velocity": [0.0, 0.0, -0.05]}])"));
  PlotOptions o;
  o.png = false;
  plotRun(dir, o);
  const std::string gp = slurp(dir / "plot.gp");
  const std::vector<Line> end = polylines(gp, "solids_xz_end");
  ASSERT_EQ(end.size(), 1u);
  for (const auto& p : end[0]) EXPECT_NEAR(std::hypot(p[0] - 0.4, p[2] - 0.15), 0.05, 1e-12);
  // Its start is the sphere's usual drawing: no outline at t = 0.
  EXPECT_EQ(gp.find("$solids_xz << EOD"), std::string::npos);
  EXPECT_NE(gp.find("set object 1 circle at 0.4,0.25"), std::string::npos);
}

}  // namespace
}  // namespace impnav
