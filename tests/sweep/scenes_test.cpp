// Random obstacle scenes (src/sweep/scenes.cpp).
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

template <int N>
void expectScenesClear(const std::string& spec, double expected_margin) {
  const Sweep s = Sweep::parse(spec, "scenes.yaml");
  ASSERT_EQ(s.scenes().size(), 300u);
  EXPECT_DOUBLE_EQ(s.sceneMargin(), expected_margin);
  std::set<std::size_t> counts;
  for (std::size_t i = 0; i < s.scenes().size(); ++i) {
    const SweepScene& sc = s.scenes()[i];
    ASSERT_EQ(sc.start.size(), static_cast<std::size_t>(N));
    ASSERT_EQ(sc.target.size(), static_cast<std::size_t>(N));
    counts.insert(sc.obstacles.size());
    ASSERT_GE(sc.obstacles.size(), 1u);
    ASSERT_LE(sc.obstacles.size(), 5u);
    double seg = 0.0;
    for (int k = 0; k < N; ++k) seg += std::pow(sc.target[k] - sc.start[k], 2);
    seg = std::sqrt(seg);
    EXPECT_GE(seg, 0.25 - 1e-12);
    EXPECT_LE(seg, 0.5 + 1e-12);
    for (const SweepScene::Ball& b : sc.obstacles) {
      double ds = 0.0, dt = 0.0;
      for (int k = 0; k < N; ++k) {
        ds += std::pow(b.center[k] - sc.start[k], 2);
        dt += std::pow(b.center[k] - sc.target[k], 2);
      }
      EXPECT_GE(std::sqrt(ds), b.radius + s.sceneMargin()) << "scene " << i;
      EXPECT_GE(std::sqrt(dt), b.radius + s.sceneMargin()) << "scene " << i;
      EXPECT_GE(b.radius, 0.03);
      EXPECT_LE(b.radius, 0.06);
    }
    // Every run of the scene is a valid scenario with exactly these obstacles.
    const auto run = std::get<Scenario<N>>(parseScenario(s.scenarioYaml(i), "run"));
    ASSERT_EQ(run.obstacles.size(), sc.obstacles.size());
    for (std::size_t k = 0; k < sc.obstacles.size(); ++k)
      EXPECT_EQ(run.obstacles[k].radius, sc.obstacles[k].radius);
    for (int k = 0; k < N; ++k) EXPECT_EQ(run.start_x[k], sc.start[k]);
  }
  EXPECT_EQ(counts.size(), 5u);  // 1 to 5 obstacles all occur
}


TEST(Sweep, ScenesAreSharedByEveryVariantAndSample) {
  const Sweep s = Sweep::parse(kSmall, "small.yaml");
  const auto rows = parseCsv(s.runsCsv(s.run()));
  const auto& h = rows[0];
  const std::size_t scene = column(h, "scene"), sx = column(h, "start_x"),
                    tz = column(h, "target_z"), n = column(h, "obstacles"),
                    gain = column(h, "controller.repulsion.gain");
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::size_t s0 = std::stoul(rows[r][scene]);
    const auto& first = rows[1 + s0];  // variant 0, sample 0, same scene
    EXPECT_EQ(rows[r][sx], first[sx]);
    EXPECT_EQ(rows[r][tz], first[tz]);
    EXPECT_EQ(rows[r][n], first[n]);
  }
  // The two samples have different gains, the same for both variants.
  EXPECT_NE(rows[1][gain], rows[1 + 5][gain]);
  EXPECT_EQ(rows[1][gain], rows[1 + 10][gain]);
  const double g = std::stod(rows[1][gain]);
  EXPECT_GE(g, 3000.0);
  EXPECT_LE(g, 6000.0);
}

TEST(Sweep, GeneratedScenesNeverCoverTheStartOrTheTarget) {
  expectScenesClear<3>(R"(
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  controller: {repulsion: {gain: 5000, range: 0.05}}
scenes:
  count: 300
  obstacles: [1, 5]
  radius: [0.03, 0.06]
  lateral: 0.04
  endpoints:
    region: {min: [0.2, -0.35, 0.05], max: [0.55, 0.35, 0.45]}
    distance: [0.25, 0.5]
)", 0.05 + 0.002);
  // planar2, with the margin given and a variant with a longer range (the given margin wins).
  expectScenesClear<2>(R"(
base:
  robot: {model: planar2}
  start: [0.25, 0.04]
  target: [0.58, 0.04]
scenes:
  count: 300
  obstacles: [1, 5]
  radius: [0.03, 0.06]
  margin: 0.08
  endpoints:
    region: {min: [0.05, -0.45], max: [0.55, 0.45]}
    distance: [0.25, 0.5]
variants:
  - {name: rep, controller: {repulsion: {gain: 500, range: 0.1}}}
)", 0.08);
}

TEST(Sweep, DefaultMarginIsTheLargestRangeOfAnyVariantPlusTheTolerance) {
  const Sweep s = Sweep::parse(R"(
base:
  robot: {model: planar2}
  start: [0.2, 0.3]
  target: [0.45, -0.2]
  success: {tolerance: 0.003}
scenes: {count: 3}
variants:
  - {name: short, controller: {repulsion: {gain: 500, range: 0.05}}}
  - {name: long, controller: {repulsion: {gain: 500, range: 0.1}}}
  - {name: pd, controller: {type: joint_pd}}
)", "margin.yaml");
  EXPECT_DOUBLE_EQ(s.sceneMargin(), 0.1 + 0.003);
  for (const SweepScene& sc : s.scenes()) {
    EXPECT_EQ(sc.start, (std::vector<double>{0.2, 0.3}));  // no endpoints: the base's
    EXPECT_EQ(sc.obstacles.size(), 1u);                     // default obstacles: [1, 1]
  }
}

// Scenes for an arm from a file (the Panda): endpoints the numerical IK reaches inside the
// joint margin and away from singular poses, spheres clear of them, the same scenes for one and
// two threads, and every scene a valid run.
TEST(SweepChain, PandaScenesHaveReachableEndpointsAndClearObstacles) {
  const std::string spec = R"(
seed: 4
base:
  robot: {model: panda}
  start: [0.40, -0.15, 0.40]
  target: [0.45, 0.15, 0.40]
  simulation: {duration: 0.1}
scenes:
  count: 4
  obstacles: [1, 2]
  radius: [0.02, 0.04]
  endpoints:
    region: {min: [0.3, -0.3, 0.2], max: [0.6, 0.3, 0.6]}
    distance: [0.15, 0.35]
    joint_margin: 0.2
)";
  SweepOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Sweep s = Sweep::parse(spec, "panda-scenes.yaml", one);
  EXPECT_EQ(s.scenesJson(), Sweep::parse(spec, "panda-scenes.yaml", two).scenesJson());
  EXPECT_DOUBLE_EQ(s.sceneMargin(), 0.002);  // no repulsion: the tolerance
  ASSERT_EQ(s.scenes().size(), 4u);
  const SweepResult r = s.run();
  for (std::size_t i = 0; i < 4; ++i) {
    const SweepScene& sc = s.scenes()[i];
    ASSERT_EQ(sc.start.size(), 3u);
    const Vec3 a(sc.start[0], sc.start[1], sc.start[2]), b(sc.target[0], sc.target[1], sc.target[2]);
    EXPECT_GE((b - a).norm(), 0.15);
    EXPECT_LE((b - a).norm(), 0.35);
    EXPECT_NE(sc.start, (std::vector<double>{0.40, -0.15, 0.40}));  // drawn, not the base's
    for (const SweepScene::Ball& o : sc.obstacles) {
      const Vec3 c(o.center[0], o.center[1], o.center[2]);
      EXPECT_GE((c - a).norm(), o.radius + s.sceneMargin());
      EXPECT_GE((c - b).norm(), o.radius + s.sceneMargin());
    }
    const ChainScenario run = std::get<ChainScenario>(parseScenario(s.scenarioYaml(i), "run"));
    EXPECT_EQ(run.obstacles.size(), sc.obstacles.size());
    EXPECT_LT((run.start_x - a).norm(), 1e-9);
    for (int j = 0; j < run.dof(); ++j) {  // the start's joints inside the margin
      const ChainJoint& jt = run.chain->joints[static_cast<std::size_t>(j)];
      EXPECT_GE(run.start_q[j], jt.q_min + 0.2 - 1e-12) << "scene " << i << " q" << j + 1;
      EXPECT_LE(run.start_q[j], jt.q_max - 0.2 + 1e-12) << "scene " << i << " q" << j + 1;
    }
    EXPECT_EQ(r.outcomes[i].status, 0) << r.outcomes[i].error;
  }
}

// The scenes keep the whole arm's repulsion range (+ the tolerance) around the endpoints of an arm
// from a file, as they keep the tool point's for the thesis arms.
TEST(SweepChain, SceneMarginIsTheBasesRepulsionRangeAndTolerance) {
  const std::string spec = R"(
seed: 4
base:
  robot: {model: panda}
  start: [0.40, -0.15, 0.40]
  target: [0.45, 0.15, 0.40]
  controller: {repulsion: {gain: 3000, range: 0.05, damping: 10}}
  simulation: {duration: 0.1}
scenes:
  count: 1
  obstacles: [1, 1]
  radius: [0.02, 0.03]
)";
  const Sweep s = Sweep::parse(spec, "panda-margin.yaml", SweepOptions{});
  EXPECT_DOUBLE_EQ(s.sceneMargin(), 0.05 + 0.002);
}

}  // namespace
}  // namespace impnav
