// Pictures of runs (src/report/plot.cpp, trajectory.cpp, gnuplot.cpp) on synthesized run
// directories: every picture is written as a real PNG and SVG, the script can be re-run by hand,
// runs that stopped still get pictures, garbled inputs are refused with the file and the line,
// and 100k rows plot quickly.
#include "impnav/report/plot.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/report/trajectory.hpp"
#include "report/synth.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

fs::path tmpDir(const std::string& name) {
  const fs::path d = fs::path(IMPNAV_TEST_TMP) / "report_plot" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Width and height from a PNG's IHDR chunk (0, 0 if it is not a PNG).
std::pair<int, int> pngSize(const fs::path& p) {
  const std::string b = slurp(p);
  if (b.size() < 24 || b.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t o) {
    return (static_cast<unsigned char>(b[o]) << 24) | (static_cast<unsigned char>(b[o + 1]) << 16) |
           (static_cast<unsigned char>(b[o + 2]) << 8) | static_cast<unsigned char>(b[o + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

void expectPictures(const fs::path& dir, const std::vector<std::string>& stems) {
  for (const std::string& stem : stems) {
    const auto [w, h] = pngSize(dir / (stem + ".png"));
    EXPECT_GT(w, 300) << stem;
    EXPECT_GT(h, 300) << stem;
    const std::string svg = slurp(dir / (stem + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << stem;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << stem;
  }
}

TEST(Plot, PlanarRunGetsPathAndTimePanels) {
  const testing::SynthRun s = testing::planarAroundCircle("planar_obstacle");
  const fs::path dir = testing::writeSynthRun(tmpDir("planar") / "planar_obstacle", s);
  const PlotResult r = plotRun(dir);
  EXPECT_EQ(r.pictures.size(), 4u);
  expectPictures(dir, runPictureStems(2));
  EXPECT_EQ(runPictureStems(2), (std::vector<std::string>{"path", "time"}));
  const std::string script = slurp(dir / "plot.gp");
  // The script reads the CSV by its relative name, and knows the repulsion range and obstacle.
  EXPECT_NE(script.find("data = \"trajectory.csv\""), std::string::npos);
  EXPECT_EQ(script.find(dir.string()), std::string::npos) << "no absolute paths in the script";
  EXPECT_NE(script.find("R = 0.1 "), std::string::npos);
  EXPECT_NE(script.find("circle at 0.35,-0.02 size first 0.05"), std::string::npos);
  EXPECT_NE(script.find("\"(b) joint angles\""), std::string::npos);
  EXPECT_NE(script.find("\"(c) actuator torques\""), std::string::npos);
  // Re-running the script by hand gives the same pictures.
  fs::remove(dir / "path.png");
  runGnuplot("plot.gp", dir);
  EXPECT_GT(pngSize(dir / "path.png").first, 0);
}

TEST(Plot, SpatialRunGetsA3DViewAndTwoProjections) {
  testing::SynthRun s = testing::spatialAroundSphere("sphere");
  s.torque_limits = {14, 14, 3};
  const fs::path dir = testing::writeSynthRun(tmpDir("spatial") / "sphere", s);
  const PlotResult r = plotRun(dir);
  EXPECT_EQ(r.pictures.size(), 8u);
  expectPictures(dir, runPictureStems(3));
  const std::string script = slurp(dir / "plot.gp");
  EXPECT_NE(script.find("splot"), std::string::npos);
  EXPECT_NE(script.find("0.4 + 0.05*cos(u)*cos(v)"), std::string::npos) << "wire sphere";
  EXPECT_NE(script.find("τ3 limits"), std::string::npos) << "a limit near the data is drawn";
  EXPECT_NE(script.find("limits off the scale: τ1 ±14, τ2 ±14, τ3 min -3"), std::string::npos);
}

TEST(Plot, ARunThatStoppedStillGetsItsPictures) {
  testing::SynthRun s;
  s.name = "blew_up";
  s.stop_at = 1.3;
  const fs::path dir = testing::writeSynthRun(tmpDir("stopped") / "blew_up", s);
  plotRun(dir);
  expectPictures(dir, runPictureStems(2));
  const std::string script = slurp(dir / "plot.gp");
  EXPECT_NE(script.find("STOPPED at t = 1.3 s: state not finite (q2 = nan)"), std::string::npos);
}

TEST(Plot, AMovingTargetAndNavigationModeAreDrawn) {
  testing::SynthRun s;
  s.name = "circle";
  s.circle_radius = 0.04;
  s.navigation_from = 2.0;
  s.navigation_to = 3.0;
  const fs::path dir = testing::writeSynthRun(tmpDir("moving") / "circle", s);
  plotRun(dir);
  const std::string script = slurp(dir / "plot.gp");
  EXPECT_NE(script.find("title \"target path\""), std::string::npos);
  EXPECT_NE(script.find("navigation mode"), std::string::npos);
}

TEST(Plot, WithoutSummaryTheCsvAloneIsDrawn) {
  testing::SynthRun s;
  const fs::path dir = testing::writeSynthRun(tmpDir("csv_only") / "run", s);
  fs::remove(dir / "summary.json");
  plotRun(dir);
  expectPictures(dir, runPictureStems(2));
}

TEST(Plot, OddFolderNamesNeedNoQuoting) {
  testing::SynthRun s;
  const fs::path dir = testing::writeSynthRun(tmpDir("odd") / "a run 'with' \"quotes\" $HOME;", s);
  plotRun(dir);
  expectPictures(dir, runPictureStems(2));
  const PlotResult o = plotOverlay(std::vector<fs::path>{dir, dir}, tmpDir("odd_overlay") / "o$x 'y'",
                                   "quotes \" and \\ backslash");
  EXPECT_EQ(o.pictures.size(), 6u);
}

TEST(Plot, OverlayDrawsRunsTogetherWithRelativePaths) {
  const fs::path root = tmpDir("overlay");
  testing::SynthRun a, b;
  a.name = "a";
  b.name = "b";
  b.bulge = 0.05;
  b.obstacle_center = {0.35, -0.02};
  b.obstacle_radius = 0.03;
  testing::writeSynthRun(root / "runs" / "a", a);
  testing::writeSynthRun(root / "runs" / "b", b);
  const PlotResult r = plotOverlay({{root / "runs" / "a", "(a) first"}, {root / "runs" / "b", ""}},
                                   root / "report" / "overlays" / "ab", "Fig. X");
  EXPECT_EQ(r.script, root / "report" / "overlays" / "ab.gp");
  for (const std::string& suffix : overlayPictureSuffixes(2))
    EXPECT_GT(pngSize(root / "report" / "overlays" / ("ab" + suffix + ".png")).first, 0) << suffix;
  const std::string script = slurp(r.script);
  EXPECT_NE(script.find("\"../../runs/a/trajectory.csv\""), std::string::npos);
  EXPECT_NE(script.find("title \"(a) first\""), std::string::npos);
  EXPECT_NE(script.find("title \"b\""), std::string::npos) << "default label: the scenario name";

  testing::SynthRun c;
  c.dims = 3;
  c.start = {0.25, 0.25, 0.30};
  c.target = {0.50, -0.10, 0.25};
  testing::writeSynthRun(root / "runs" / "c", c);
  try {
    plotOverlay(std::vector<fs::path>{root / "runs" / "a", root / "runs" / "c"},
                root / "report" / "ac", "mixed");
    FAIL() << "a planar and a spatial run overlaid";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot overlay"), std::string::npos) << e.what();
  }
}

void expectCsvError(const std::string& csv, const std::string& fragment) {
  const fs::path dir = tmpDir("garbled");
  std::ofstream(dir / "trajectory.csv", std::ios::binary) << csv;
  try {
    plotRun(dir);
    FAIL() << "accepted: " << csv.substr(0, 80);
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((dir / "trajectory.csv").string()), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

const char* kHeader = "t,x,y,target_x,target_y,q1,q2,qd1,qd2,tau1,tau2,clearance,mode,"
                      "sensed_x,sensed_y,flags\n";

TEST(Plot, GarbledCsvIsRefusedWithFileAndLine) {
  expectCsvError("", "empty file");
  expectCsvError(kHeader, "a header but no data rows");
  expectCsvError("t,x,y\n0,1,2\n", ":1: missing column 'target_x'");
  expectCsvError(std::string(kHeader) + "0,0.1,0.2,0.3,0.4,0,1,0,0,0,0,,impedance,,,\n0,0.1\n",
                 ":3: expected 16 fields as in the header, got 2");
  expectCsvError(std::string(kHeader) + "0,0.1,abc,0.3,0.4,0,1,0,0,0,0,,impedance,,,\n",
                 ":2: column 'y': 'abc' is not a finite number");
  expectCsvError(std::string(kHeader) + "0,0.1,nan,0.3,0.4,0,1,0,0,0,0,,impedance,,,\n",
                 ":2: column 'y': 'nan' is not a finite number");
  expectCsvError(std::string(kHeader) + "0,0.1,0.2,0.3,0.4,0,1,0,0,,0,,impedance,,,\n",
                 ":2: column 'tau1': '' is not a finite number");
  expectCsvError(std::string(kHeader) + "0,0.1,0.2,0.3,0.4,0,1,0,0,0,0,,impedance,,,\n\n"
                                        "1,0.1,0.2,0.3,0.4,0,1,0,0,0,0,,impedance,,,\n",
                 ":3: empty line inside the data");
  expectCsvError("t,x,y,target_x,target_y,q1,q2,qd1,qd2,tau1,tau2,q1\n", "column 'q1' appears twice");

  const fs::path missing = tmpDir("missing");
  try {
    plotRun(missing);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory.csv: no such file"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(plotRun(missing / "nope"), Error);
}

TEST(Plot, GarbledSummaryIsRefused) {
  testing::SynthRun s;
  const fs::path dir = testing::writeSynthRun(tmpDir("bad_summary") / "run", s);
  std::ofstream(dir / "summary.json", std::ios::binary) << "{\"obstacles\": 3}";
  try {
    plotRun(dir);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json: field 'obstacles': expected an array"),
              std::string::npos) << e.what();
  }
  std::ofstream(dir / "summary.json", std::ios::binary) << "{\"reached\": tr";
  EXPECT_THROW(plotRun(dir), Error);
}

TEST(Plot, MissingGnuplotIsAClearError) {
  testing::SynthRun s;
  const fs::path dir = testing::writeSynthRun(tmpDir("no_gnuplot") / "run", s);
  PlotOptions o;
  o.gnuplot = "impnav-no-such-gnuplot";
  try {
    plotRun(dir, o);
    FAIL();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'impnav-no-such-gnuplot' not found"), std::string::npos) << what;
    EXPECT_NE(what.find("gnuplot-nox"), std::string::npos) << what;
  }
  // A gnuplot that fails is reported with its exit status.
  o.gnuplot = "false";
  EXPECT_THROW(plotRun(dir, o), Error);
}

TEST(Plot, PngOnlyOrSvgOnly) {
  testing::SynthRun s;
  const fs::path dir = testing::writeSynthRun(tmpDir("formats") / "run", s);
  PlotOptions o;
  o.svg = false;
  EXPECT_EQ(plotRun(dir, o).pictures.size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "path.svg"));
  o.svg = true;
  o.png = false;
  fs::remove(dir / "path.png");
  EXPECT_EQ(plotRun(dir, o).pictures.size(), 2u);
  EXPECT_FALSE(fs::exists(dir / "path.png"));
  o.svg = false;
  EXPECT_THROW(plotRun(dir, o), Error);
}

TEST(Plot, AHundredThousandRowsPlotQuickly) {
  testing::SynthRun s = testing::planarAroundCircle("long");
  s.duration = 100.0;
  s.dt = 0.001;  // 100 001 rows
  const fs::path dir = testing::writeSynthRun(tmpDir("long") / "long", s);
  EXPECT_EQ(scanTrajectory(dir / "trajectory.csv").rows, 100001u);
  const auto t0 = std::chrono::steady_clock::now();
  plotRun(dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  expectPictures(dir, runPictureStems(2));
  // Typically about 1 s; the bound leaves room for a loaded machine.
  EXPECT_LT(seconds, 30.0);
  // Long runs are drawn every k-th row, so the SVGs stay small.
  EXPECT_LT(fs::file_size(dir / "time.svg"), 8u << 20);
}

}  // namespace
}  // namespace impnav

namespace impnav {
namespace {

// Issue 18 item 5: 1000 obstacles (the most a scenario may have) used to take 75 s and write a
// 41 MB path.svg (a wire sphere each). Now many obstacles are one dataset of circles: measured
// 5 s for all the pictures of this run on the shared 2-core machine (load ~12), so 30 s is a
// bound with a wide margin that the old drawing (58 s here) fails.
TEST(Plot, AThousandObstaclesPlotInSeconds) {
  const fs::path root = tmpDir("many_obstacles");
  const fs::path file = root / "many.yaml";
  {
    std::ofstream f(file);
    f << "name: many\nrobot: {model: elbow3}\nstart: [0.3, 0.2, 0.3]\n"
         "target: [0.45, -0.15, 0.25]\ncontroller: {repulsion: {gain: 0.01, range: 0.1}}\n"
         "simulation: {duration: 4}\nobstacles:\n";
    // A 10 x 10 x 10 lattice around the arm, with a gap along the straight start-target line.
    int n = 0;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        for (int k = 0; k < 11 && n < 1000; ++k) {
          const double x = -1.2 + 0.27 * i, y = -1.2 + 0.27 * j, z = -0.4 + 0.19 * k;
          if (std::abs(x - 0.38) < 0.3 && std::abs(y - 0.02) < 0.3 && std::abs(z - 0.28) < 0.2)
            continue;
          f << fmt::format("  - {{center: [{}, {}, {}], radius: 0.03}}\n", x, y, z);
          ++n;
        }
    ASSERT_EQ(n, 1000);
  }
  const std::string cmd = fmt::format("'{}' run '{}' --out '{}' --no-plots >/dev/null 2>&1",
                                      IMPNAV_CLI_PATH, file.string(), root.string());
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const auto t0 = std::chrono::steady_clock::now();
  const PlotResult r = plotRun(root / "many");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 30.0);
  EXPECT_EQ(r.pictures.size(), 8u);  // path, path_xy, path_xz, time; png and svg
  EXPECT_LT(fs::file_size(root / "many" / "path.svg"), 10u << 20);
  EXPECT_NE(slurp(root / "many" / "plot.gp").find("$obstacles_xyz using 1:2:3:4 with circles"),
            std::string::npos);
}

}  // namespace
}  // namespace impnav
