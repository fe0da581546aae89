// The 3-D view of a run of an arm from a file (src/report/view_chain.cpp): the collision shapes
// in their body frames, each body's embedded pose against the chain's kinematics at that row,
// the closest-point pairs against geometry::signedDistance, and run folders that do not belong
// to the arm they name.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/io/run.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "impnav/report/manifest.hpp"
#include "impnav/report/report.hpp"
#include "impnav/report/view.hpp"
#include "support/cli_run.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// A short Panda run (0.3 s, 151 rows) from the ready posture, recorded every row.
const char* kPanda = R"yaml(
name: panda_view
robot: {model: panda}
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
target: [0.45, 0.15, 0.40]
controller:
  stiffness: 9.0
  damping: 6.0
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
simulation: {dt: 0.002, duration: 0.3}
)yaml";

// The same with a pose target (quat_* columns).
const char* kPandaPose = R"yaml(
name: panda_view_pose
robot: {model: panda}
start: {joints: [0.0, -0.3, 0.0, -1.9, 0.0, 1.0, 0.785]}
target:
  position: [0.45, 0.15, 0.35]
  orientation: {rpy: [3.14159265358979, 0.0, 0.4]}
controller:
  orientation: {stiffness: 9.0, damping: 6.0}
simulation: {dt: 0.002, duration: 0.3}
)yaml";

fs::path runOf(const char* yaml, const std::string& name) {
  const fs::path root = testing::freshDir("view_chain", name);
  RunOptions ro;
  ro.plots = false;
  const RunOutcome r = runScenario(parseScenario(yaml, name + ".yaml"), root, ro);
  EXPECT_EQ(r.status, 0) << r.error;
  return r.dir;
}

// The data rows of trajectory.csv, split.
std::vector<std::vector<std::string>> rowsOf(const fs::path& csv) {
  std::istringstream in(testing::slurp(csv));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, ',');) f.push_back(x);
    rows.push_back(f);
  }
  return rows;
}

// The joints of the CSV row recorded at time t (the header is row 0).
ChainVec jointsAt(const std::vector<std::vector<std::string>>& rows, double t, int n) {
  int q1 = -1;
  for (std::size_t c = 0; c < rows[0].size(); ++c)
    if (rows[0][c] == "q1") q1 = static_cast<int>(c);
  for (std::size_t r = 1; r < rows.size(); ++r)
    if (std::abs(std::stod(rows[r][0]) - t) < 5e-7) {
      ChainVec q(n);
      for (int i = 0; i < n; ++i) q[i] = std::stod(rows[r][static_cast<std::size_t>(q1 + i)]);
      return q;
    }
  ADD_FAILURE() << "no row at t = " << t;
  return ChainVec::Zero(n);
}

Vec3 vec(const json& a, std::size_t at = 0) {
  return {a[at].get<double>(), a[at + 1].get<double>(), a[at + 2].get<double>()};
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

void editSummary(const fs::path& dir, const std::function<void(json&)>& edit) {
  json s = json::parse(testing::slurp(dir / "summary.json"));
  edit(s);
  std::ofstream(dir / "summary.json", std::ios::trunc) << s.dump(1);
}

TEST(ViewChain, EveryEmbeddedBodyPoseIsTheChainKinematicsAtItsRow) {
  const fs::path dir = runOf(kPanda, "poses");
  ViewOptions every_row;
  every_row.frame_interval = 0.0;  // one frame per row
  const ViewData v = loadViewData(dir, every_row);
  const json& j = v.json;
  const Chain chain = loadBundledArm("panda");
  ASSERT_GT(chain.shapes.size(), 5u);
  EXPECT_EQ(j["robot"], "panda");
  EXPECT_EQ(j["dim"], 3);
  EXPECT_EQ(v.links, static_cast<int>(chain.shapes.size()));
  ASSERT_EQ(j["links"].size(), chain.shapes.size());
  const json& bodies = j["link_bodies"];
  ASSERT_GE(bodies.size(), 6u);  // every moving link of the Panda has a shape
  ASSERT_EQ(j["body_pose"].size(), v.frames * bodies.size() * 7);
  EXPECT_EQ(v.frames, v.rows);

  const auto rows = rowsOf(dir / "trajectory.csv");
  ChainData data = makeChainData(chain);
  std::vector<geometry::LinkShape> local;
  for (const ChainShape& s : chain.shapes) local.push_back(linkShapeOf(s));
  std::vector<geometry::Shape> posed(chain.shapes.size());
  for (std::size_t f = 0; f < v.frames; f += 29) {
    chainKinematics(chain, data, jointsAt(rows, j["t"][f].get<double>(), chain.dof));
    poseChainShapes(chain, data, local, posed);
    for (std::size_t k = 0; k < bodies.size(); ++k) {
      const int b = bodies[k];
      const std::size_t at = (f * bodies.size() + k) * 7;
      const json& pose = j["body_pose"];
      EXPECT_LT((vec(pose, at) - data.p[static_cast<std::size_t>(b)]).norm(), 1e-5)
          << "frame " << f << " body " << b;
      const Eigen::Quaterniond q(pose[at + 3].get<double>(), pose[at + 4].get<double>(),
                                 pose[at + 5].get<double>(), pose[at + 6].get<double>());
      const Mat3 R = q.normalized().toRotationMatrix();
      EXPECT_LT((R - data.R[static_cast<std::size_t>(b)]).norm(), 1e-4)
          << "frame " << f << " body " << b;
    }
    // Each link shape put where the page puts it (its body's embedded pose applied to the shape
    // in the body frame) is where the chain's kinematics put it.
    for (std::size_t i = 0; i < chain.shapes.size(); ++i) {
      const json& s = j["links"][i];
      const int b = s["body"];
      ASSERT_EQ(b, chain.shapes[i].body);
      Vec3 p = Vec3::Zero();
      Mat3 R = Mat3::Identity();
      for (std::size_t k = 0; k < bodies.size(); ++k)
        if (bodies[k] == b) {
          const json& pose = j["body_pose"];
          const std::size_t at = (f * bodies.size() + k) * 7;
          p = vec(pose, at);
          R = Eigen::Quaterniond(pose[at + 3].get<double>(), pose[at + 4].get<double>(),
                                 pose[at + 5].get<double>(), pose[at + 6].get<double>())
                  .normalized()
                  .toRotationMatrix();
        }
      const std::string type = s["type"];
      if (type == "capsule") {
        const auto* c = std::get_if<geometry::Capsule>(&posed[i]);
        ASSERT_NE(c, nullptr) << i;
        EXPECT_LT((R * vec(s["from"]) + p - c->a).norm(), 5e-5) << "frame " << f << " shape " << i;
        EXPECT_LT((R * vec(s["to"]) + p - c->b).norm(), 5e-5) << "frame " << f << " shape " << i;
        EXPECT_NEAR(s["radius"].get<double>(), c->radius, 1e-5);
      } else if (type == "sphere") {
        const auto* c = std::get_if<geometry::Sphere>(&posed[i]);
        ASSERT_NE(c, nullptr) << i;
        EXPECT_LT((R * vec(s["center"]) + p - c->center).norm(), 5e-5) << i;
      } else {
        const auto* c = std::get_if<geometry::Cylinder>(&posed[i]);
        const auto* bx = std::get_if<geometry::Box>(&posed[i]);
        ASSERT_TRUE(c || bx) << type;
        EXPECT_LT((R * vec(s["center"]) + p - (c ? c->center : bx->center)).norm(), 5e-5) << i;
      }
    }
    // The chain's last point is the recorded tool point.
    const std::size_t last = (f * static_cast<std::size_t>(v.points) + v.points - 1) * 3;
    EXPECT_LT((vec(j["arm"], last) - data.tool_p).norm(), 1e-5) << f;
  }
  // The arm moved: the last body is elsewhere at the end.
  const std::size_t n_b = bodies.size();
  const std::size_t end = ((v.frames - 1) * n_b + n_b - 1) * 7;
  EXPECT_GT((vec(j["body_pose"], end) - vec(j["body_pose"], (n_b - 1) * 7)).norm(), 0.01);

  // Decimated as the thesis runs: every 0.02 s.
  const ViewData d = loadViewData(dir);
  EXPECT_EQ(d.frames, 16u);
  EXPECT_EQ(d.json["body_pose"].size(), d.frames * n_b * 7);
}

TEST(ViewChain, PairsAreEveryLinkShapesClosestPointsWithinTheRange) {
  const fs::path dir = runOf(kPanda, "pairs");
  // A sphere beside the elbow, moving, and a repulsion range (the view reads both from
  // summary.json): pairs for the shapes within the range, recomputed here independently.
  const Chain chain = loadBundledArm("panda");
  ChainData data = makeChainData(chain);
  const auto rows = rowsOf(dir / "trajectory.csv");
  chainKinematics(chain, data, jointsAt(rows, 0.0, chain.dof));
  const Vec3 c0 = data.p[3] + Vec3(0.0, 0.2, 0.0);
  const Vec3 vel(0.0, -0.1, 0.0);
  const double range = 0.15;
  editSummary(dir, [&](json& s) {
    s["obstacles"] = json::array({{{"center", {c0.x(), c0.y(), c0.z()}},
                                   {"radius", 0.05},
                                   {"velocity", {vel.x(), vel.y(), vel.z()}}}});
    s["controller"]["repulsion"] = {{"range", range}};
  });
  ViewOptions o;
  o.frame_interval = 0.01;
  const json j = loadViewData(dir, o).json;
  ASSERT_EQ(j["range"], range);

  std::vector<geometry::LinkShape> local;
  for (const ChainShape& s : chain.shapes) local.push_back(linkShapeOf(s));
  std::vector<geometry::Shape> posed(chain.shapes.size());
  std::size_t acting = 0;
  for (std::size_t f = 0; f < j["frames"].get<std::size_t>(); ++f) {
    const double t = j["t"][f];
    chainKinematics(chain, data, jointsAt(rows, t, chain.dof));
    poseChainShapes(chain, data, local, posed);
    const geometry::Sphere ball{c0 + vel * t, 0.05};
    std::vector<geometry::DistanceResult> near;
    for (const geometry::Shape& s : posed) {
      const geometry::DistanceResult d = geometry::signedDistance(s, ball);
      if (d.distance <= range) near.push_back(d);
    }
    const json& pair = j["pairs"][f];
    ASSERT_EQ(pair.size(), near.size() * 6) << "frame " << f;
    for (std::size_t k = 0; k < near.size(); ++k) {
      EXPECT_LT((vec(pair, 6 * k) - near[k].point_a).norm(), 2e-5) << f;
      EXPECT_LT((vec(pair, 6 * k + 3) - near[k].point_b).norm(), 2e-5) << f;
      // b is on the moving sphere's surface at that time
      EXPECT_NEAR((vec(pair, 6 * k + 3) - ball.center).norm(), 0.05, 2e-5);
    }
    if (!near.empty()) ++acting;
  }
  EXPECT_GT(acting, 0u);
  // ... and some shapes are out of range: not every shape has a pair.
  EXPECT_LT(j["pairs"][0].size(), chain.shapes.size() * 6);

  // Without a field nothing acts.
  editSummary(dir, [](json& s) { s["controller"]["repulsion"] = nullptr; });
  const json off = loadViewData(dir, o).json;
  for (const json& p : off["pairs"]) EXPECT_TRUE(p.empty());
  ASSERT_EQ(off["obstacles"].size(), 1u);
  EXPECT_EQ(off["obstacles"][0]["type"], "sphere");
}

TEST(ViewChain, PoseRunsCarryTheToolFrameOfTheRecordedQuaternions) {
  const fs::path dir = runOf(kPandaPose, "pose");
  const ViewData v = loadViewData(dir);
  const json& j = v.json;
  ASSERT_TRUE(j.contains("tool_quat"));
  ASSERT_TRUE(j.contains("target_quat"));
  const Chain chain = loadBundledArm("panda");
  ChainData data = makeChainData(chain);
  const auto rows = rowsOf(dir / "trajectory.csv");
  for (std::size_t f = 0; f < v.frames; f += 5) {
    chainKinematics(chain, data, jointsAt(rows, j["t"][f].get<double>(), chain.dof));
    const json& q = j["tool_quat"];
    const Mat3 R = Eigen::Quaterniond(q[4 * f].get<double>(), q[4 * f + 1].get<double>(),
                                      q[4 * f + 2].get<double>(), q[4 * f + 3].get<double>())
                       .normalized()
                       .toRotationMatrix();
    EXPECT_LT((R - data.tool_R).norm(), 1e-4) << f;
  }
}

// The closest_link column (arms from files with obstacles): one index per frame into the names,
// -1 for an empty field; a quoted name (RFC 4180, a comma and a quote inside) is one field.
TEST(ViewChain, ClosestLinkPerFrameWithQuotedNames) {
  const fs::path dir = runOf(kPanda, "closest");
  std::istringstream in(testing::slurp(dir / "trajectory.csv"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const std::vector<std::string> names = {"panda_link5", "\"odd, \"\"name\"\"\"", ""};
  lines[0] += ",closest_link";
  for (std::size_t k = 1; k < lines.size(); ++k) lines[k] += "," + names[(k - 1) / 50 % 3];
  std::ofstream out(dir / "trajectory.csv", std::ios::trunc);
  for (const std::string& l : lines) out << l << "\n";
  out.close();
  ViewOptions every_row;
  every_row.frame_interval = 0.0;
  const json j = loadViewData(dir, every_row).json;
  ASSERT_EQ(j["closest_links"], json::array({"panda_link5", "odd, \"name\""}));
  ASSERT_EQ(j["closest_link"].size(), lines.size() - 1);
  for (std::size_t f = 0; f + 1 < lines.size(); ++f) {
    const std::size_t k = f / 50 % 3;
    EXPECT_EQ(j["closest_link"][f], k == 2 ? -1 : static_cast<int>(k)) << f;
  }
  // The columns before it still read as numbers: the quoted comma did not shift them.
  EXPECT_EQ(j["frames"], lines.size() - 1);
}

// A real whole-arm run (controller.repulsion on an arm from a file, docs/whole-arm.md): the
// pairs the view computes from the recorded joints agree with the run's own whole-arm clearance
// column — a pair in every frame whose clearance is within the range, the nearest at that
// clearance — and the link the run names as closest is among them.
TEST(ViewChain, PairsAgreeWithTheRunsWholeArmClearance) {
  const fs::path dir = runOf(R"yaml(
name: panda_bar_view
robot: {model: panda}
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
target: [0.35, 0.45, 0.30]
obstacles:
  - {shape: capsule, from: [-0.15, 0.22, 0.70], to: [0.30, 0.22, 0.70], radius: 0.02}
controller:
  stiffness: 9.0
  damping: 6.0
  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2.0, damping: 3.0}
  repulsion: {gain: 3000, range: 0.05, damping: 10}
simulation: {dt: 0.002, duration: 2.5}
)yaml", "bar");
  const ViewData v = loadViewData(dir);
  const json& j = v.json;
  ASSERT_EQ(j["range"], 0.05);
  ASSERT_TRUE(j.contains("closest_link"));
  std::size_t acting = 0;
  for (std::size_t f = 0; f < v.frames; ++f) {
    const json& pair = j["pairs"][f];
    const double clearance = j["clearance"][f];
    if (clearance > 0.05 + 1e-5) {
      EXPECT_TRUE(pair.empty()) << "frame " << f << ", clearance " << clearance;
      continue;
    }
    if (clearance > 0.05 - 1e-5) continue;  // on the edge: either
    ASSERT_FALSE(pair.empty()) << "frame " << f << ", clearance " << clearance;
    double nearest = 1e9;
    for (std::size_t k = 0; k < pair.size() / 6; ++k)
      nearest = std::min(nearest, (vec(pair, 6 * k) - vec(pair, 6 * k + 3)).norm());
    EXPECT_NEAR(nearest, clearance, 3e-5) << "frame " << f;
    ++acting;
  }
  EXPECT_GT(acting, 10u);
  bool forearm = false;
  for (const json& name : j["closest_links"]) forearm = forearm || name == "panda_link5";
  EXPECT_TRUE(forearm) << j["closest_links"].dump();
}

// The thesis-figures report links a chain run's view as any run's.
TEST(ViewChain, TheReportLinksAChainRunsView) {
  const fs::path dir = runOf(kPanda, "report");
  const fs::path script = dir.parent_path() / "viewer.js";
  std::ofstream(script) << "/* viewer */";
  ViewOptions o;
  o.viewer_script = script;
  writeView(dir, o);
  const Manifest m = parseManifest(R"yaml(
figures:
  - id: panda
    figures: "-"
    title: "Panda reaches"
    claim: "it moves"
    runs: [panda_view]
    checks:
      - {metric: final_error, op: "<", value: 1.0}
)yaml", "chain-figures.yaml");
  ReportOptions ro;
  ro.draw_overlays = false;
  ro.draw_missing = false;  // no gnuplot: the link is what is tested
  const fs::path out = dir.parent_path() / "report";
  writeReport(m, dir.parent_path(), out, ro);
  const std::string html = testing::slurp(out / "index.html");
  EXPECT_NE(html.find("<a href=\"../panda_view/view.html\">3-D view of the run</a>"),
            std::string::npos);
}

TEST(ViewChain, RunsThatDoNotBelongToTheirArmAreRefused) {
  const fs::path dir = runOf(kPanda, "refused");
  // Another arm's file: its joints do not fit (UR5e: 6 joints, the Panda's run has 7).
  editSummary(dir, [](json& s) {
    s["robot_file"] = bundledArmFile("ur5e").string();
    s.erase("tool");
  });
  std::string e = errorOf([&] { loadViewData(dir); });
  EXPECT_NE(e.find("7 joint columns, but the arm of"), std::string::npos) << e;

  // The Panda's file with the tool point moved to the flange: the recorded tool points miss.
  editSummary(dir, [](json& s) {
    s["robot_file"] = bundledArmFile("panda").string();
    s["tool"] = "panda_link8";
  });
  e = errorOf([&] { loadViewData(dir); });
  // (the row named is the one it misses most by)
  EXPECT_NE(e.find("trajectory.csv:"), std::string::npos) << e;
  EXPECT_NE(e.find(": the recorded joint positions do not give the recorded tool point on the arm "
                   "of"), std::string::npos) << e;
  EXPECT_NE(e.find("does not belong to that arm"), std::string::npos) << e;

  // A file that is not there and no bundled arm of that name.
  editSummary(dir, [&](json& s) {
    s["robot"] = "my_arm";
    s["robot_file"] = (dir / "my_arm.urdf").string();
    s.erase("tool");
  });
  e = errorOf([&] { loadViewData(dir); });
  EXPECT_NE(e.find("summary.json: robot_file '"), std::string::npos) << e;
  EXPECT_NE(e.find("my_arm.urdf': no such file"), std::string::npos) << e;

  // A file that is there but is no arm: the loader's reason, placed at robot_file.
  std::ofstream(dir / "my_arm.urdf") << "<robot name='x'></robot>";
  e = errorOf([&] { loadViewData(dir); });
  EXPECT_NE(e.find("summary.json: robot_file: "), std::string::npos) << e;

  // The recorded path missing but the bundled arm's name: read from the bundled file.
  editSummary(dir, [&](json& s) {
    s["robot"] = "panda";
    s["robot_file"] = "/nonexistent/panda.urdf";
  });
  EXPECT_EQ(loadViewData(dir).json["robot"], "panda");
}

}  // namespace
}  // namespace impnav
