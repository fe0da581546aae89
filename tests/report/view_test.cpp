// The 3-D view's writer (src/report/view.cpp): the decimation, the chain points from the forward
// kinematics, the closest-point pairs, the shape list, the JSON inlined safely into the page, and
// bad run folders.
#include "impnav/report/view.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/io/run.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/parameters.hpp"
#include "report/synth.hpp"
#include "support/cli_run.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

fs::path tmpDir(const std::string& name) { return testing::freshDir("view", name); }

std::vector<std::string> csvLines(const fs::path& f) {
  std::vector<std::string> lines;
  std::istringstream in(testing::slurp(f));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The expected errors' text, for EXPECT_THAT-free checks.
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(ViewDecimation, KeepsFirstAndLastAndSpacesTheRest) {
  std::vector<double> t;
  for (int k = 0; k <= 5000; ++k) t.push_back(k * 0.004);  // 20 s at dt = 0.004
  const std::vector<std::size_t> kept = decimateRows(t, 0.02, 5000);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_EQ(kept.front(), 0u);
  EXPECT_EQ(kept.back(), 5000u);
  for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
    EXPECT_GT(kept[i], kept[i - 1]);
    EXPECT_GE(t[kept[i]] - t[kept[i - 1]], 0.02 - 1e-9) << i;
    EXPECT_LE(t[kept[i]] - t[kept[i - 1]], 0.02 + 0.004 + 1e-9) << i;  // never skips a slot
  }
  EXPECT_NEAR(static_cast<double>(kept.size()), 20.0 / 0.02 + 1.0, 1.0);
}

TEST(ViewDecimation, LongRunsAreCappedAtMaxFrames) {
  std::vector<double> t;
  for (int k = 0; k <= 100000; ++k) t.push_back(k * 0.001);  // 100 s
  const std::vector<std::size_t> kept = decimateRows(t, 0.0, 300);
  EXPECT_LE(kept.size(), 300u);
  EXPECT_GE(kept.size(), 290u);
  EXPECT_EQ(kept.back(), 100000u);
}

TEST(ViewDecimation, ShortInputs) {
  EXPECT_TRUE(decimateRows({}, 0.02, 10).empty());
  EXPECT_EQ(decimateRows({1.0}, 0.02, 10), (std::vector<std::size_t>{0}));
  EXPECT_EQ(decimateRows({0.0, 0.001}, 0.02, 10), (std::vector<std::size_t>{0, 1}));
}

// The arm's chain: the last point of every frame is the recorded tool point, the first the base,
// the links have the arm's lengths.
TEST(ViewData, PlanarChainComesFromTheForwardKinematics) {
  const fs::path dir = tmpDir("planar");
  const testing::SynthRun s = testing::planarAroundCircle("planar");
  testing::writeSynthRun(dir, s);
  const ViewData v = loadViewData(dir);
  const json& j = v.json;
  EXPECT_EQ(j["format"], 1);
  EXPECT_EQ(j["dim"], 2);
  EXPECT_EQ(j["robot"], "planar2");
  EXPECT_EQ(v.points, 3);  // base, elbow, tool point
  EXPECT_EQ(j["frames"], v.frames);
  ASSERT_EQ(j["t"].size(), v.frames);
  ASSERT_EQ(j["arm"].size(), v.frames * 3 * 2);
  ASSERT_EQ(j["target"].size(), v.frames * 2);
  EXPECT_LT(v.frames, v.rows / 3);  // decimated (dt 0.004 s, frames every 0.02 s)

  const std::vector<std::string> lines = csvLines(dir / "trajectory.csv");
  const ArmParameters<2> p = planar2Parameters();
  for (std::size_t f = 0; f < v.frames; f += 37) {
    // the CSV row of this frame: the one with its time
    const double t = j["t"][f];
    const auto row = static_cast<std::size_t>(std::lround(t / s.dt)) + 1;
    const std::vector<std::string> r = fields(lines.at(row));
    ASSERT_NEAR(std::stod(r[0]), t, 1e-6);
    const auto at = [&](std::size_t k, int d) { return j["arm"][(f * 3 + k) * 2 + d].get<double>(); };
    EXPECT_EQ(at(0, 0), 0.0);
    EXPECT_EQ(at(0, 1), 0.0);
    EXPECT_NEAR(at(2, 0), std::stod(r[1]), 1e-5) << "frame " << f;
    EXPECT_NEAR(at(2, 1), std::stod(r[2]), 1e-5) << "frame " << f;
    EXPECT_NEAR(std::hypot(at(1, 0), at(1, 1)), p.links[0].length, 2e-5);
    EXPECT_NEAR(std::hypot(at(2, 0) - at(1, 0), at(2, 1) - at(1, 1)), p.links[1].length, 2e-5);
    EXPECT_NEAR(j["target"][f * 2].get<double>(), std::stod(r[3]), 1e-5);
  }
}

TEST(ViewData, SpatialChainHasTheShoulderAboveTheBase) {
  const fs::path dir = tmpDir("spatial");
  testing::writeSynthRun(dir, testing::spatialAroundSphere("spatial"));
  const ViewData v = loadViewData(dir);
  const json& j = v.json;
  EXPECT_EQ(j["dim"], 3);
  EXPECT_EQ(v.points, 4);  // base, shoulder, elbow, tool point
  const ArmParameters<3> p = elbow3Parameters();
  for (std::size_t f = 0; f < v.frames; f += 50) {
    const auto at = [&](std::size_t k, int d) { return j["arm"][(f * 4 + k) * 3 + d].get<double>(); };
    EXPECT_NEAR(at(1, 0), 0.0, 1e-12);
    EXPECT_NEAR(at(1, 1), 0.0, 1e-12);
    EXPECT_NEAR(at(1, 2), p.base_height, 1e-5);
    double upper = 0.0, fore = 0.0;
    for (int d = 0; d < 3; ++d) {
      upper += std::pow(at(2, d) - at(1, d), 2);
      fore += std::pow(at(3, d) - at(2, d), 2);
    }
    EXPECT_NEAR(std::sqrt(upper), p.links[1].length, 2e-5);
    EXPECT_NEAR(std::sqrt(fore), p.links[2].length, 2e-5);
  }
  ASSERT_EQ(j["obstacles"].size(), 1u);
  EXPECT_EQ(j["obstacles"][0]["type"], "sphere");
  EXPECT_EQ(j["obstacles"][0]["radius"], 0.05);
  EXPECT_EQ(j["obstacles"][0]["center"], json::parse("[0.4, 0.0, 0.25]"));
  EXPECT_FALSE(j["obstacles"][0].contains("velocity"));
}

// A pair is shown exactly when the sensed point is within the repulsion range of the tool.
TEST(ViewData, ClosestPointPairsOnlyWhileTheFieldActs) {
  const fs::path dir = tmpDir("pairs");
  testing::SynthRun s = testing::planarAroundCircle("pairs");
  s.repulsion_range = 0.08;
  testing::writeSynthRun(dir, s);
  const json j = loadViewData(dir).json;
  ASSERT_EQ(j["range"], 0.08);
  std::size_t acting = 0, idle = 0;
  for (std::size_t f = 0; f < j["frames"].get<std::size_t>(); ++f) {
    const json& pair = j["pairs"][f];
    const double clearance = j["clearance"][f];
    if (pair.empty()) {
      ++idle;
      EXPECT_GT(clearance, 0.08 - 1e-5) << f;
      continue;
    }
    ++acting;
    ASSERT_EQ(pair.size(), 4u);
    const double d = std::hypot(pair[2].get<double>() - pair[0].get<double>(),
                                pair[3].get<double>() - pair[1].get<double>());
    EXPECT_LE(d, 0.08 + 1e-5);
    EXPECT_NEAR(d, clearance, 2e-5);  // the sensed point is the nearest surface point
    EXPECT_NEAR(pair[0].get<double>(), j["arm"][(f * 3 + 2) * 2].get<double>(), 1e-12);
  }
  EXPECT_GT(acting, 0u);
  EXPECT_GT(idle, 0u);

  // Without a repulsive field nothing acts, whatever the sensor saw.
  json summary = json::parse(testing::slurp(dir / "summary.json"));
  summary["controller"]["repulsion"] = nullptr;
  std::ofstream(dir / "summary.json") << summary.dump();
  const json off = loadViewData(dir).json;
  EXPECT_TRUE(off["range"].is_null());
  for (const json& p : off["pairs"]) EXPECT_TRUE(p.empty());
}

TEST(ViewData, ShapeListCarriesEveryShapeAndItsVelocity) {
  const fs::path dir = tmpDir("shapes");
  testing::writeSynthRun(dir, testing::spatialAroundSphere("shapes"));
  json summary = json::parse(testing::slurp(dir / "summary.json"));
  summary["obstacles"] = json::parse(R"([
    {"center": [0.4, 0.0, 0.25], "radius": 0.05, "velocity": [0.0, 0.1, 0.0]},
    {"shape": "box", "center": [0.5, 0.0, 0.2], "size": [0.3, 0.6, 0.02],
     "orientation": {"rpy": [0, 0, 1.5707963267948966]}},
    {"shape": "capsule", "from": [0.3, -0.2, 0.3], "to": [0.3, 0.2, 0.3], "radius": 0.03},
    {"shape": "cylinder", "center": [0.5, 0.2, 0.3], "axis": [0, 0, 1], "height": 0.4,
     "radius": 0.04},
    {"shape": "plane", "point": [0, 0, 0], "normal": [0, 0, 1]},
    {"shape": "torus", "center": [0, 0, 0]}
  ])");
  std::ofstream(dir / "summary.json") << summary.dump();
  const json o = loadViewData(dir).json["obstacles"];
  ASSERT_EQ(o.size(), 6u);
  EXPECT_EQ(o[0]["type"], "sphere");
  EXPECT_EQ(o[0]["velocity"], json::parse("[0.0, 0.1, 0.0]"));
  EXPECT_EQ(o[1]["type"], "box");
  EXPECT_EQ(o[1]["size"], json::parse("[0.3, 0.6, 0.02]"));
  ASSERT_EQ(o[1]["quaternion"].size(), 4u);  // [w, x, y, z] of a quarter turn about z
  EXPECT_NEAR(o[1]["quaternion"][0].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(o[1]["quaternion"][3].get<double>(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(o[2]["type"], "capsule");
  EXPECT_EQ(o[2]["to"], json::parse("[0.3, 0.2, 0.3]"));
  EXPECT_EQ(o[3]["height"], 0.4);
  EXPECT_EQ(o[4]["type"], "plane");
  EXPECT_EQ(o[4]["normal"], json::parse("[0.0, 0.0, 1.0]"));
  EXPECT_EQ(o[5]["type"], "torus");  // unknown: named, drawn as "not drawn" by the page

  summary["obstacles"] = json::parse(R"([{"shape": "box", "center": [0.5, 0.0, 0.2]}])");
  std::ofstream(dir / "summary.json") << summary.dump();
  EXPECT_NE(errorOf([&] { loadViewData(dir); }).find("obstacles[0].size"), std::string::npos);
}

// A scenario may change the link lengths and summary.json does not say so: the chain is fitted
// to the recorded tool points, from a real run.
TEST(ViewData, OverriddenLinkLengthsAreRecoveredFromTheRun) {
  const fs::path root = tmpDir("lengths");
  const AnyScenario sc = parseScenario(R"yaml(
name: long_arm
robot:
  model: planar2
  links: [{length: 0.3}, {length: 0.35}]
start: [0.45, 0.2]
target: [0.2, 0.45]
simulation: {duration: 2.0}
)yaml", "long_arm.yaml");
  RunOptions ro;
  ro.plots = false;
  const RunOutcome r = runScenario(sc, root, ro);
  ASSERT_EQ(r.status, 0) << r.error;
  const ViewData v = loadViewData(r.dir);
  const json& j = v.json;
  for (std::size_t f = 0; f < v.frames; f += 20) {
    const auto at = [&](std::size_t k, int d) { return j["arm"][(f * 3 + k) * 2 + d].get<double>(); };
    EXPECT_NEAR(std::hypot(at(1, 0), at(1, 1)), 0.3, 2e-5);
    EXPECT_NEAR(std::hypot(at(2, 0) - at(1, 0), at(2, 1) - at(1, 1)), 0.35, 2e-5);
  }

  // Tool points that no arm of this kind makes: an error naming the file.
  std::vector<std::string> lines = csvLines(r.dir / "trajectory.csv");
  for (std::size_t k = 1; k < lines.size(); k += 2) {
    std::vector<std::string> fs_ = fields(lines[k]);
    fs_[1] = fmt::format("{}", std::stod(fs_[1]) + 0.01 * static_cast<double>(k % 7));
    std::string joined;
    for (std::size_t i = 0; i < fs_.size(); ++i) joined += (i ? "," : "") + fs_[i];
    lines[k] = joined;
  }
  std::ofstream out(r.dir / "trajectory.csv");
  for (const std::string& l : lines) out << l << "\n";
  out.close();
  const std::string e = errorOf([&] { loadViewData(r.dir); });
  EXPECT_NE(e.find("trajectory.csv"), std::string::npos) << e;
  EXPECT_NE(e.find("do not give the recorded tool points"), std::string::npos) << e;
}

// Poses: quat_* columns give the tool's orientation per frame; without target_quat_* none.
TEST(ViewData, ToolOrientationFromTheQuatColumns) {
  const fs::path dir = tmpDir("quat");
  const testing::SynthRun s = testing::spatialAroundSphere("quat");
  testing::writeSynthRun(dir, s);
  std::vector<std::string> lines = csvLines(dir / "trajectory.csv");
  lines[0] += ",quat_w,quat_x,quat_y,quat_z";
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const double a = 0.001 * static_cast<double>(k);  // a turn about z growing with the row
    lines[k] += fmt::format(",{},0,0,{}", std::cos(a / 2), std::sin(a / 2));
  }
  std::ofstream out(dir / "trajectory.csv");
  for (const std::string& l : lines) out << l << "\n";
  out.close();
  const ViewData v = loadViewData(dir);
  const json& j = v.json;
  ASSERT_TRUE(j.contains("tool_quat"));
  EXPECT_FALSE(j.contains("target_quat"));
  ASSERT_EQ(j["tool_quat"].size(), v.frames * 4);
  for (std::size_t f = 0; f < v.frames; f += 100) {
    const double t = j["t"][f];
    const double a = 0.001 * static_cast<double>(std::lround(t / s.dt) + 1);
    EXPECT_NEAR(j["tool_quat"][4 * f].get<double>(), std::cos(a / 2), 1e-6);
    EXPECT_EQ(j["tool_quat"][4 * f + 1].get<double>(), 0.0);
    EXPECT_NEAR(j["tool_quat"][4 * f + 3].get<double>(), std::sin(a / 2), 1e-6);
  }
}

TEST(ViewHtml, DataCannotCloseItsScriptElement) {
  const fs::path dir = tmpDir("html");
  testing::writeSynthRun(dir, testing::planarAroundCircle("html"));
  json summary = json::parse(testing::slurp(dir / "summary.json"));
  summary["description"] = "a </script><script>alert('x')</script> & <b>bold</b>";
  summary["scenario"] = "a<b>&\"c";
  std::ofstream(dir / "summary.json") << summary.dump();
  const ViewData v = loadViewData(dir);
  const std::string html = viewHtml(v, "window.VIEWER_RAN = 1;");
  std::size_t closers = 0;
  for (std::size_t at = 0; (at = html.find("</script", at)) != std::string::npos; ++at) ++closers;
  EXPECT_EQ(closers, 2u);  // the data element's and the viewer's own
  EXPECT_NE(html.find("<title>a&lt;b&gt;&amp;&quot;c"), std::string::npos);
  EXPECT_NE(html.find("window.VIEWER_RAN = 1;"), std::string::npos);
  EXPECT_NE(html.find("default-src 'none'"), std::string::npos);
  // The embedded JSON reads back to the data.
  const std::string open = "<script type=\"application/json\" id=\"impnav-run\">";
  const std::size_t a = html.find(open) + open.size();
  const std::size_t b = html.find("</script>", a);
  EXPECT_EQ(json::parse(html.substr(a, b - a)), v.json);
  EXPECT_EQ(json::parse(html.substr(a, b - a))["description"], summary["description"]);

  EXPECT_NE(errorOf([&] { viewHtml(v, "var s = '</script>';"); }).find("</script"),
            std::string::npos);
}

TEST(ViewHtml, TextThatIsNotUtf8IsReplacedNotFatal) {
  const fs::path dir = tmpDir("utf8");
  testing::writeSynthRun(dir, testing::planarAroundCircle("utf8"));
  std::string csv = testing::slurp(dir / "trajectory.csv");
  const std::size_t at = csv.find(",impedance,");  // the first row's mode
  ASSERT_NE(at, std::string::npos);
  csv.replace(at, 11, ",imp\xff\xfe,");
  std::ofstream(dir / "trajectory.csv", std::ios::binary | std::ios::trunc) << csv;
  const std::string html = viewHtml(loadViewData(dir), "1;");
  EXPECT_NE(html.find("imp\xEF\xBF\xBD"), std::string::npos);  // U+FFFD
}

TEST(ViewWrite, WritesThePageWithTheScriptInlined) {
  const fs::path dir = tmpDir("write");
  testing::writeSynthRun(dir, testing::spatialAroundSphere("write"));
  const fs::path script = dir.parent_path() / "fake_viewer.js";
  std::ofstream(script) << "/* fake viewer */ document.title += ' ok';";
  ViewOptions o;
  o.viewer_script = script;
  const ViewResult r = writeView(dir, o);
  EXPECT_EQ(r.file, dir / "view.html");
  const std::string html = testing::slurp(r.file);
  EXPECT_EQ(html.size(), r.bytes);
  EXPECT_NE(html.find("/* fake viewer */"), std::string::npos);
  EXPECT_GT(r.rows, r.frames);
}

TEST(ViewWrite, BadRunFoldersSayWhatIsWrongAndWriteNothing) {
  const fs::path root = tmpDir("bad");
  const fs::path script = root / "viewer.js";
  std::ofstream(script) << "1;";
  ViewOptions o;
  o.viewer_script = script;

  std::string e = errorOf([&] { writeView(root / "nope", o); });
  EXPECT_NE(e.find("nope: no such run folder"), std::string::npos) << e;

  fs::create_directories(root / "empty");
  e = errorOf([&] { writeView(root / "empty", o); });
  EXPECT_NE(e.find("trajectory.csv: missing"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(root / "empty" / "view.html"));

  const fs::path garbled = root / "garbled";
  testing::writeSynthRun(garbled, testing::planarAroundCircle("garbled"));
  std::vector<std::string> lines = csvLines(garbled / "trajectory.csv");
  lines[2] = "0.004,0.5";
  std::ofstream out(garbled / "trajectory.csv");
  for (const std::string& l : lines) out << l << "\n";
  out.close();
  e = errorOf([&] { writeView(garbled, o); });
  EXPECT_NE(e.find("trajectory.csv:3: expected 16 fields as in the header, got 2"),
            std::string::npos) << e;
  EXPECT_FALSE(fs::exists(garbled / "view.html"));

  const fs::path nonnum = root / "nonnum";
  testing::writeSynthRun(nonnum, testing::planarAroundCircle("nonnum"));
  lines = csvLines(nonnum / "trajectory.csv");
  std::vector<std::string> f = fields(lines[5]);
  f[5] = "nan";
  std::string joined;
  for (std::size_t i = 0; i < f.size(); ++i) joined += (i ? "," : "") + f[i];
  lines[5] = joined;
  std::ofstream out2(nonnum / "trajectory.csv");
  for (const std::string& l : lines) out2 << l << "\n";
  out2.close();
  ViewOptions every_row;
  every_row.frame_interval = 0.0;
  e = errorOf([&] { loadViewData(nonnum, every_row); });
  EXPECT_NE(e.find("trajectory.csv:6: column 'q1': expected a finite number, got 'nan'"),
            std::string::npos) << e;

  const fs::path badjson = root / "badjson";
  testing::writeSynthRun(badjson, testing::planarAroundCircle("badjson"));
  std::ofstream(badjson / "summary.json") << "{\"robot\": ";
  e = errorOf([&] { writeView(badjson, o); });
  EXPECT_NE(e.find("summary.json: not valid JSON"), std::string::npos) << e;

  const fs::path panda = root / "panda";
  testing::writeSynthRun(panda, testing::spatialAroundSphere("panda"));
  json s = json::parse(testing::slurp(panda / "summary.json"));
  s["robot"] = "panda";
  std::ofstream(panda / "summary.json") << s.dump();
  e = errorOf([&] { writeView(panda, o); });
  // ... a bundled arm's name on a 3-joint run: the Panda's chain has 7 joints.
  EXPECT_NE(e.find("3 joint columns, but the arm of"), std::string::npos) << e;
  EXPECT_NE(e.find("does not belong to that arm"), std::string::npos) << e;
  s["robot"] = "scara";
  std::ofstream(panda / "summary.json", std::ios::trunc) << s.dump();
  e = errorOf([&] { writeView(panda, o); });
  EXPECT_NE(e.find("no arm model for robot 'scara'"), std::string::npos) << e;

  // No viewer script: nothing written.
  ViewOptions none;
  none.viewer_script = root / "missing.js";
  const fs::path fine = root / "fine";
  testing::writeSynthRun(fine, testing::planarAroundCircle("fine"));
  e = errorOf([&] { writeView(fine, none); });
  EXPECT_NE(e.find("missing.js: the viewer script is missing"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(fine / "view.html"));
}

}  // namespace
}  // namespace impnav
