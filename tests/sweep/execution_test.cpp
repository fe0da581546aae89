// Running a sweep (src/sweep/execution.cpp).
#include <unistd.h>

#include <atomic>
#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "impnav/sim/chain_simulate.hpp"
#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

TEST(Sweep, RunsCsvIsIdenticalForOneAndTwoThreadsAndForTheSameSeed) {
  const std::string one = csvOf(kSmall, 1);
  {
    SweepOptions o;
    o.threads = 2;
    const Sweep s = Sweep::parse(kSmall, "small.yaml", o);
    std::size_t last = 0, calls = 0;
    const SweepResult r = s.run([&](std::size_t done, std::size_t total) {
      EXPECT_EQ(total, 20u);
      EXPECT_GE(done, last);
      last = done;
      ++calls;
    });
    EXPECT_EQ(last, 20u);
    EXPECT_GE(calls, 2u);
    EXPECT_EQ(s.runsCsv(r), one);
  }
  const std::string two = csvOf(kSmall, 2);
  const std::string again = csvOf(kSmall, 2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(two, again);
  EXPECT_EQ(parseCsv(one).size(), 1u + 2u * 2u * 5u);
  // A different seed gives other scenes and gains.
  EXPECT_NE(one, csvOf(kSmall, 2, 12));
  // --seed equal to the SPEC's seed is the same sweep.
  EXPECT_EQ(one, csvOf(kSmall, 2, 11));
}

// planar2 in front of two touching circles (thesis Fig. 4.3.2): repulsion alone stalls there
// (stuck); with the Coastal Navigation Scheme the trap detector fires.
TEST(Sweep, RepulsionAloneIsStuckInTheTrapAndNavigationEscapes) {
  const Sweep s = Sweep::parse(R"(
base:
  robot: {model: planar2}
  start: [0.25, 0.04]
  target: [0.58, 0.04]
  obstacles:
    - {center: [0.38, 0.04], radius: 0.05}
    - {center: [0.48, 0.04], radius: 0.05}
  controller:
    repulsion: {gain: 500, range: 0.1, damping: 20}
  simulation: {duration: 20.0}
variants:
  - {name: repulsion+damping}
  - {name: navigation, controller.navigation: {gain: 4.0}}
)", "trap.yaml");
  const SweepResult r = s.run();
  ASSERT_EQ(r.outcomes.size(), 2u);
  const SweepOutcome& rep = r.outcomes[0];
  EXPECT_FALSE(rep.metrics.reached);
  EXPECT_TRUE(rep.stuck);  // whether or not the controller's detector reports it
  EXPECT_TRUE(sweepTrapped(rep));
  const SweepOutcome& nav = r.outcomes[1];
  EXPECT_TRUE(nav.metrics.trap_detected);
  EXPECT_TRUE(sweepTrapped(nav));
  EXPECT_EQ(sweepSucceeded(nav), nav.metrics.reached);

  const nlohmann::json a = nlohmann::json::parse(s.aggregateJson(r));
  for (const char* key : {"runs", "success_rate", "collision_rate", "trap_rate",
                          "mean_time_to_reach", "episodes_per_second", "wall_time_s"})
    EXPECT_TRUE(a.contains(key)) << key;
  EXPECT_EQ(a["runs"], 2);
  EXPECT_DOUBLE_EQ(a["trap_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a["variants"]["repulsion+damping"]["stuck_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a["variants"]["navigation"]["trap_detected_rate"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(a["variants"]["navigation"]["success_rate"].get<double>(),
                   nav.metrics.reached ? 1.0 : 0.0);
  EXPECT_TRUE(a["variants"]["repulsion+damping"]["mean_time_to_reach"].is_null());
}

TEST(Sweep, InvalidRunsHaveStatus2AndAReason) {
  const Sweep s = Sweep::parse(R"(
base:
  robot: {model: planar2}
  start: [0.25, 0.04]
  target: [0.45, 0.10]
  obstacles: [{center: [0.35, 0.3], radius: 0.05}]
  simulation: {duration: 0.1}
grid:
  controller.stiffness: [4, -1]
  obstacles[0].radius: [0.05, 0.3]
)", "invalid.yaml");
  ASSERT_EQ(s.runCount(), 4u);
  const SweepResult r = s.run();
  EXPECT_EQ(r.outcomes[0].status, 0);
  EXPECT_EQ(r.outcomes[1].status, 2);  // radius 0.3 covers the start
  EXPECT_NE(r.outcomes[1].error.find("start"), std::string::npos) << r.outcomes[1].error;
  EXPECT_EQ(r.outcomes[2].status, 2);
  EXPECT_NE(r.outcomes[2].error.find("controller.stiffness"), std::string::npos)
      << r.outcomes[2].error;
  EXPECT_EQ(r.outcomes[2].error.find("(line"), std::string::npos);  // no line of generated text
  const auto rows = parseCsv(s.runsCsv(r));
  EXPECT_EQ(rows[3][column(rows[0], "status")], "2");
  EXPECT_EQ(rows[3][column(rows[0], "reached")], "");
  const nlohmann::json a = nlohmann::json::parse(s.aggregateJson(r));
  EXPECT_EQ(a["invalid_runs"], 3);
  EXPECT_EQ(a["valid_runs"], 1);
}

// runInto streams runs.csv as the runs finish: the same bytes as runsCsv(run()) for any thread
// count; stopped early, it keeps the first runs (a prefix of the full file) and says "partial".
TEST(Sweep, StreamedRunsCsvIsTheSameForAnyThreadCountAndAStopKeepsAPrefix) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_stream-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SweepOptions one;
  one.threads = 1;
  const std::string expected = Sweep::parse(kSmall, "small.yaml", one).runsCsv(
      Sweep::parse(kSmall, "small.yaml", one).run());
  for (int threads : {1, 3}) {
    SweepOptions o;
    o.threads = threads;
    const Sweep s = Sweep::parse(kSmall, "small.yaml", o);
    const SweepResult r = s.runInto(dir / std::to_string(threads));
    EXPECT_TRUE(r.outcomes.empty());
    EXPECT_EQ(r.finished, 20u);
    EXPECT_FALSE(r.interrupted);
    EXPECT_EQ(slurp(dir / std::to_string(threads) / "runs.csv"), expected) << threads;
    const nlohmann::json a = nlohmann::json::parse(slurp(dir / std::to_string(threads) /
                                                         "aggregate.json"));
    EXPECT_FALSE(a.contains("partial"));
    EXPECT_EQ(a["runs"], 20);
  }
  SweepOptions o;
  o.threads = 2;
  const Sweep s = Sweep::parse(kSmall, "small.yaml", o);
  std::atomic<std::size_t> seen{0};
  SweepControl control;
  control.progress = [&](std::size_t done, std::size_t) { seen = done; };
  control.stop = [&] { return seen.load() >= 3; };
  const SweepResult r = s.runInto(dir / "stopped", control);
  EXPECT_TRUE(r.interrupted);
  EXPECT_GE(r.finished, 3u);
  EXPECT_LT(r.finished, 20u);
  const std::string part = slurp(dir / "stopped" / "runs.csv");
  EXPECT_EQ(expected.rfind(part, 0), 0u) << "not a prefix:\n" << part;
  EXPECT_EQ(parseCsv(part).size(), r.finished + 1);
  const nlohmann::json a = nlohmann::json::parse(slurp(dir / "stopped" / "aggregate.json"));
  EXPECT_EQ(a["partial"], true);
  EXPECT_EQ(a["planned_runs"], 20);
  EXPECT_EQ(a["runs"].get<std::size_t>(), r.finished);
}

// An arm from a file (the bundled Panda) sweeps like a thesis arm: the same key paths (start
// joints or point, target position and orientation, gains), one row per run, the same bytes for
// one and two threads, every row the run's own simulation, and a start out of reach counted as an
// invalid run with the loader's reason.
TEST(SweepChain, PandaRunsAreTheirScenariosSimulationsForAnyThreadCount) {
  SweepOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Sweep s = Sweep::parse(kPanda, "panda.yaml", one);
  ASSERT_EQ(s.runCount(), 16u);  // 2 variants x (2 starts x 2 gains) x 2 samples
  const SweepResult r = s.run();
  const std::string csv = s.runsCsv(r);
  EXPECT_EQ(csv, csvOf(kPanda, 2));
  const auto rows = parseCsv(csv);
  ASSERT_EQ(rows.size(), 17u);
  const auto& h = rows[0];
  // arms from files only: the last columns
  ASSERT_GE(h.size(), 3u);
  EXPECT_EQ(h[h.size() - 3], "final_rotation_error");
  EXPECT_EQ(h[h.size() - 2], "max_joint_speed_ratio");
  EXPECT_EQ(h.back(), "joint_speed_limit_steps");
  for (const char* col : {"final_rotation_error", "max_joint_speed_ratio", "joint_speed_limit_steps"})
    EXPECT_EQ(csvOf(kSmall, 1).find(col), std::string::npos) << col;
  int valid = 0, pose = 0;
  for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
    const SweepOutcome& o = r.outcomes[i];
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), h.size()) << i;
    const bool far_start = row[column(h, "start")].rfind("[", 0) == 0;  // the point, not joints
    if (far_start) {  // the IK cannot reach (2, 0, 0.5): not run, the loader's reason kept
      EXPECT_EQ(o.status, 2) << i;
      EXPECT_EQ(o.error.rfind("start: ", 0), 0u) << o.error;
      EXPECT_EQ(row[column(h, "reached")], "");
      EXPECT_EQ(row[column(h, "final_rotation_error")], "");
      EXPECT_EQ(row[column(h, "max_joint_speed_ratio")], "");
      continue;
    }
    ++valid;
    ASSERT_EQ(o.status, 0) << i << ": " << o.error;
    const ChainScenario sc = std::get<ChainScenario>(parseScenario(s.scenarioYaml(i), "run"));
    EXPECT_EQ(sc.robot, "panda");
    const ChainSimResult direct = simulate(sc);
    EXPECT_EQ(o.metrics.final_error, direct.metrics.final_error) << i;
    EXPECT_EQ(o.metrics.path_length, direct.metrics.path_length) << i;
    EXPECT_EQ(o.metrics.steps, direct.metrics.steps) << i;
    EXPECT_EQ(o.metrics.final_rotation_error, direct.metrics.final_rotation_error) << i;
    ASSERT_TRUE(direct.metrics.max_joint_speed_ratio) << i;  // the Panda's file has the limits
    EXPECT_EQ(row[column(h, "max_joint_speed_ratio")],
              fmt::format("{}", *direct.metrics.max_joint_speed_ratio)) << i;
    EXPECT_EQ(row[column(h, "joint_speed_limit_steps")],
              fmt::format("{}", direct.metrics.joint_speed_limit_steps)) << i;
    EXPECT_EQ(row[column(h, "target_x")], fmt::format("{}", sc.target.position.x()));
    EXPECT_EQ(row[column(h, "start_z")], fmt::format("{}", sc.start_x.z()));
    const bool is_pose = s.variants()[s.variantOf(i)] == "pose";
    EXPECT_EQ(sc.target_orientation.has_value(), is_pose) << i;
    EXPECT_EQ(o.metrics.final_rotation_error.has_value(), is_pose) << i;
    EXPECT_EQ(row[column(h, "final_rotation_error")].empty(), !is_pose) << i;
    pose += is_pose;
    // The swept values reached the scenario.
    EXPECT_EQ(fmt::format("{}", sc.controller.stiffness), row[column(h, "controller.stiffness")]);
  }
  EXPECT_EQ(valid, 8);
  EXPECT_EQ(pose, 4);
  const nlohmann::json a = nlohmann::json::parse(s.aggregateJson(r));
  EXPECT_EQ(a["invalid_runs"], 8);
  EXPECT_EQ(a["valid_runs"], 8);
  EXPECT_EQ(a["variants"]["pose"]["valid_runs"], 4);
}

// --keep-runs writes a chain run's own files (the pose columns with an orientation), and an
// arm's file given relative to the SPEC is found whatever the runs' names.
TEST(SweepChain, KeptRunsOfAnArmFromARelativeFile) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_chain_keep-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SweepOptions o;
  o.threads = 2;
  o.keep_runs_dir = dir / "runs";
  const std::string spec = R"(
base:
  robot: {file: ../../robots/panda.urdf, tool: panda_hand_tcp}
  start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
  target: {position: [0.45, 0.15, 0.40], orientation: {rpy: [3.14159265358979, 0, 0]}}
  simulation: {duration: 0.1}
grid:
  target.orientation.rpy[2]: [0.0, 0.3]
)";
  const Sweep s = Sweep::parse(spec, (fs::path(IMPNAV_SOURCE_DIR) / "tests" / "sweep" / "x.yaml").string(), o);
  const SweepResult r = s.run();
  ASSERT_EQ(r.outcomes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(r.outcomes[i].status, 0) << r.outcomes[i].error;
    const fs::path run = dir / "runs" / fmt::format("run{:06}-base", i);
    const nlohmann::json summary = nlohmann::json::parse(slurp(run / "summary.json"));
    EXPECT_EQ(summary["robot"], "panda");  // the file's stem
    EXPECT_TRUE(fs::exists(summary["robot_file"].get<std::string>()));
    EXPECT_EQ(summary["final_rotation_error"].get<double>(),
              *r.outcomes[i].metrics.final_rotation_error);
    const std::string csv = slurp(run / "trajectory.csv");
    EXPECT_NE(csv.find(",q7,"), std::string::npos);
    EXPECT_NE(csv.find(",rot_error"), std::string::npos);
  }
  // The two orientations differ: so do the runs.
  EXPECT_NE(r.outcomes[0].metrics.final_rotation_error, r.outcomes[1].metrics.final_rotation_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace impnav
