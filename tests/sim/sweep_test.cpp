// Sweeps (src/sim/sweep.cpp): determinism whatever the thread count, grid expansion, random
// samples, the scene generator's guarantees, the aggregate rates, invalid runs and bad SPECs.
// Small sweeps with short durations: the whole file runs in a few seconds.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/sweep.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

// elbow3 among random spheres, two controllers, a random gain: every feature that draws numbers.
constexpr const char* kSmall = R"(
name: small
seed: 11
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  controller:
    stiffness: 4.0
    damping: 4.0
    joint_limit_damping: 10.0
    repulsion: {gain: 5000, range: 0.05, damping: 10.0}
  simulation: {duration: 1.0}
random:
  samples: 2
  controller.repulsion.gain: {uniform: [3000, 6000]}
scenes:
  count: 5
  obstacles: [1, 4]
  radius: [0.03, 0.05]
  endpoints:
    region: {min: [0.25, -0.3, 0.1], max: [0.5, 0.3, 0.4]}
    distance: [0.25, 0.45]
variants:
  - name: repulsion
    controller.repulsion.damping: 0
  - name: navigation
    controller: {navigation: {gain: 1.0}}
)";

std::string csvOf(const std::string& spec, int threads, std::optional<std::uint64_t> seed = {}) {
  SweepOptions o;
  o.threads = threads;
  o.seed = seed;
  const Sweep s = Sweep::parse(spec, "small.yaml", o);
  return s.runsCsv(s.run());
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      row.push_back(cell);
      cell.clear();
      rows.push_back(row);
      row.clear();
    } else {
      cell += c;
    }
  }
  return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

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

TEST(Sweep, GridIsTheCartesianProductFirstKeySlowest) {
  const std::string spec = R"(
base:
  robot: {model: planar2}
  start: [0.25, 0.04]
  target: [0.45, 0.10]
  simulation: {duration: 0.2}
grid:
  controller.stiffness: [2, 4, 8]
  simulation.dt: [0.002, 0.004]
  start: [[0.25, 0.04], [0.30, 0.0]]
variants:
  - {name: a}
  - {name: b, controller.damping: 6}
)";
  const Sweep s = Sweep::parse(spec, "grid.yaml");
  EXPECT_EQ(s.gridPoints(), 12u);
  EXPECT_EQ(s.runCount(), 24u);
  EXPECT_EQ(s.parameterColumns(),
            (std::vector<std::string>{"controller.stiffness", "simulation.dt", "start[0]",
                                      "start[1]"}));
  EXPECT_EQ(s.parameterValues(0), (std::vector<std::string>{"2", "0.002", "0.25", "0.04"}));
  EXPECT_EQ(s.parameterValues(1), (std::vector<std::string>{"2", "0.002", "0.30", "0.0"}));
  EXPECT_EQ(s.parameterValues(2), (std::vector<std::string>{"2", "0.004", "0.25", "0.04"}));
  EXPECT_EQ(s.parameterValues(4), (std::vector<std::string>{"4", "0.002", "0.25", "0.04"}));
  EXPECT_EQ(s.parameterValues(11), (std::vector<std::string>{"8", "0.004", "0.30", "0.0"}));
  EXPECT_EQ(s.parameterValues(12), s.parameterValues(0));
  EXPECT_EQ(s.variantOf(11), 0u);
  EXPECT_EQ(s.variantOf(12), 1u);

  // The run's scenario is the base with the values applied, validated like a file.
  std::set<std::pair<double, double>> seen;
  for (std::size_t run = 0; run < s.runCount(); ++run) {
    const auto sc = std::get<Scenario<2>>(parseScenario(s.scenarioYaml(run), "run"));
    seen.insert({sc.controller.stiffness, sc.dt});
    EXPECT_DOUBLE_EQ(sc.controller.damping, run < 12 ? 4.0 : 6.0);
    EXPECT_DOUBLE_EQ(sc.start_x[0], run % 2 == 0 ? 0.25 : 0.30);
  }
  EXPECT_EQ(seen.size(), 6u);

  const SweepResult res = s.run();
  const auto rows = parseCsv(s.runsCsv(res));
  ASSERT_EQ(rows.size(), 25u);
  EXPECT_EQ(rows[0][0], "run");
  EXPECT_EQ(rows[5][column(rows[0], "controller.stiffness")], "4");
  EXPECT_EQ(rows[5][column(rows[0], "grid")], "4");
  EXPECT_EQ(rows[13][column(rows[0], "variant")], "b");
  for (std::size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(rows[r][column(rows[0], "status")], "0");
}

TEST(Sweep, RandomSamplesStayInTheirRangesAndChoices) {
  const std::string spec = R"(
seed: 5
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  simulation: {duration: 0.1}
random:
  samples: 50
  controller.stiffness: {log_uniform: [1, 16]}
  target: {uniform: [[0.38, -0.22, 0.25], [0.42, -0.18, 0.29]]}
  simulation.integrator: {choice: [euler, rk4]}
)";
  const Sweep s = Sweep::parse(spec, "random.yaml");
  ASSERT_EQ(s.runCount(), 50u);
  EXPECT_EQ(s.parameterColumns(),
            (std::vector<std::string>{"controller.stiffness", "target[0]", "target[1]",
                                      "target[2]", "simulation.integrator"}));
  std::set<std::string> integrators;
  for (std::size_t i = 0; i < s.runCount(); ++i) {
    const auto v = s.parameterValues(i);
    EXPECT_GE(std::stod(v[0]), 1.0);
    EXPECT_LE(std::stod(v[0]), 16.0);
    EXPECT_GE(std::stod(v[1]), 0.38);
    EXPECT_LE(std::stod(v[1]), 0.42);
    EXPECT_GE(std::stod(v[3]), 0.25);
    EXPECT_LE(std::stod(v[3]), 0.29);
    integrators.insert(v[4]);
    const auto sc = std::get<Scenario<3>>(parseScenario(s.scenarioYaml(i), "run"));
    EXPECT_DOUBLE_EQ(sc.controller.stiffness, std::stod(v[0]));
    EXPECT_DOUBLE_EQ(sc.target.position[1], std::stod(v[2]));
  }
  EXPECT_EQ(integrators, (std::set<std::string>{"euler", "rk4"}));
}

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

SweepOutcome outcome(int status, bool reached, std::optional<double> clearance, bool stuck,
                     bool trap_detected, std::optional<double> time = {}) {
  SweepOutcome o;
  o.status = status;
  o.metrics.status = status == 3 ? 3 : 0;
  o.metrics.reached = reached;
  o.metrics.time_to_reach = time;
  o.metrics.min_clearance = clearance;
  o.metrics.trap_detected = trap_detected;
  o.metrics.steps = status == 2 ? 0 : 100;
  o.stuck = stuck;
  return o;
}

TEST(Sweep, AggregateRatesOnHandMadeOutcomes) {
  const std::vector<SweepOutcome> v = {
      outcome(0, true, 0.01, false, false, 3.0),    // success
      outcome(0, true, -0.001, false, false, 2.0),  // reached through an obstacle: collided
      outcome(0, false, 0.02, true, false),         // stuck in a local minimum: trap
      outcome(0, false, 0.03, false, true),         // trap detected, still moving at the end
      outcome(0, true, 0.04, false, true, 7.0),     // trap detected, escaped: success and trap
      outcome(3, false, std::nullopt, false, false),  // blew up
      outcome(2, false, std::nullopt, false, false),  // invalid: not counted in rates
  };
  const SweepStats s = computeSweepStats(v);
  EXPECT_EQ(s.runs, 7);
  EXPECT_EQ(s.valid, 6);
  EXPECT_EQ(s.invalid, 1);
  EXPECT_EQ(s.failed, 1);
  EXPECT_DOUBLE_EQ(*s.success_rate, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.collision_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.trap_rate, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.trap_detected_rate, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.stuck_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.reached_rate, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.timeout_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.failure_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.mean_time_to_reach, (3.0 + 2.0 + 7.0) / 3.0);
  EXPECT_DOUBLE_EQ(*s.mean_time_to_success, (3.0 + 7.0) / 2.0);
  EXPECT_DOUBLE_EQ(*s.mean_min_clearance, (0.01 - 0.001 + 0.02 + 0.03 + 0.04) / 5.0);
  EXPECT_EQ(s.steps, 600);
  EXPECT_TRUE(sweepSucceeded(v[0]));
  EXPECT_FALSE(sweepSucceeded(v[1]));
  EXPECT_TRUE(sweepCollided(v[1]));
  EXPECT_TRUE(sweepTrapped(v[2]));
  EXPECT_TRUE(sweepTimedOut(v[3]));
  EXPECT_FALSE(sweepTimedOut(v[2]));
  EXPECT_FALSE(sweepTrapped(v[6]));

  const SweepStats none = computeSweepStats(std::vector<SweepOutcome>{v[6]});
  EXPECT_FALSE(none.success_rate.has_value());
  EXPECT_FALSE(none.mean_time_to_reach.has_value());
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

// A bad SPEC is an impnav::Error naming the file and the key.
void expectSpecError(const std::string& spec, const std::vector<std::string>& parts) {
  try {
    Sweep::parse(spec, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << spec;
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("bad.yaml: ", 0), 0u) << m;
    for (const std::string& p : parts)
      EXPECT_NE(m.find(p), std::string::npos) << m << "\n  lacks: " << p;
  }
}

constexpr const char* kBase = R"(
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  simulation: {duration: 0.5}
)";

TEST(Sweep, BadSpecsNameTheFileAndTheKey) {
  const std::string b = kBase;
  expectSpecError(b + "grids: {controller.stiffness: [1]}\n", {"grids: unknown key", "(line 7)"});
  expectSpecError(b + "grid: {controller.stifness: [1, 2]}\n",
                  {"grid.controller.stifness", "unknown key", "stiffness"});
  expectSpecError(b + "grid: {controller.stiffness: []}\n", {"grid.controller.stiffness",
                                                            "non-empty list"});
  expectSpecError(b + "grid: {controller..stiffness: [1]}\n", {"not a key path"});
  expectSpecError(b + "grid:\n  obstacles[2].radius: [0.1]\n", {"grid.obstacles[2].radius",
                                                                 "not a list", "(line 8)"});
  expectSpecError(b + "random: {samples: 3, controller.stiffness: {uniform: [5, 1]}}\n",
                  {"random.controller.stiffness.uniform", "lo must be <= hi"});
  expectSpecError(b + "random: {samples: 3, controller.stiffness: {gauss: [5, 1]}}\n",
                  {"random.controller.stiffness.gauss", "unknown key"});
  expectSpecError(b + "random: {controller.stiffness: {uniform: [1, 5]}}\n", {"random.samples",
                                                                            "missing"});
  expectSpecError(b + "scenes: {obstacles: [1, 2]}\n", {"scenes.count", "missing"});
  expectSpecError(b + "scenes: {count: 2, radius: [0.05, 0.01]}\n", {"scenes.radius"});
  expectSpecError(b + "scenes: {count: 2, endpoints: {region: {min: [0, 0], max: [1, 1]}}}\n",
                  {"scenes.endpoints.region", "3 coordinates"});
  expectSpecError(b + "variants: [{controller: {damping: 2}}]\n", {"variants[0].name", "missing"});
  expectSpecError(b + "variants: [{name: a}, {name: a}]\n", {"variants[1].name", "also named"});
  expectSpecError(b + "variants: [{name: a, controller: {stifness: 2}}]\n",
                  {"variants[0] (a)", "controller.stifness", "unknown key"});
  expectSpecError(b + "variants: [{name: a, robot: {model: planar2}}]\n", {"variants[0]"});
  expectSpecError(b + "seed: -1\n", {"seed", "integer"});
  expectSpecError("grid: {controller.stiffness: [1]}\n", {"base", "missing"});
  // The base is validated like a scenario file; the line is the SPEC's.
  expectSpecError(R"(
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  controller: {stiffness: -4}
)", {"base: controller.stiffness: must be a number > 0", "(line 6)"});
  // Scenes that cannot be placed: the region is out of reach.
  expectSpecError(b + "scenes: {count: 2, endpoints: {region: {min: [2, 2, 2], max: [3, 3, 3]}}}\n",
                  {"scenes", "scene 0"});
}

TEST(Sweep, LoadReadsAFileAndABaseFileNextToIt) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_load-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "base.yaml") << "robot: {model: planar2}\nstart: [0.25, 0.04]\n"
                                        "target: [0.45, 0.10]\nsimulation: {duration: 0.2}\n";
    std::ofstream(dir / "spec.yaml") << "base: base.yaml\ngrid: {controller.stiffness: [2, 4]}\n";
  }
  const Sweep s = Sweep::load(dir / "spec.yaml");
  EXPECT_EQ(s.name(), "spec");
  EXPECT_EQ(s.runCount(), 2u);
  const SweepResult r = s.run();
  s.write(r, dir / "out");
  EXPECT_TRUE(fs::exists(dir / "out" / "runs.csv"));
  EXPECT_TRUE(fs::exists(dir / "out" / "aggregate.json"));
  EXPECT_FALSE(fs::exists(dir / "out" / "scenes.json"));
  for (const auto& e : fs::directory_iterator(dir / "out"))
    EXPECT_NE(e.path().filename().string().front(), '.') << "temporary file left: " << e.path();
  try {
    Sweep::load(dir / "missing.yaml");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos);
  }
}

// The bundled SPECs (scenarios/bench/) load and plan the runs they document (running them takes
// seconds each; docs/performance.md and docs/schemes.md hold their results).
TEST(Sweep, BundledSpecsLoad) {
  const fs::path dir = fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "bench";
  const std::vector<std::pair<std::string, std::size_t>> expected = {
      {"clutter-elbow3.yaml", 4000}, {"clutter-planar2.yaml", 4000},
      {"gain-study-elbow3.yaml", 4000}};
  for (const auto& [file, runs] : expected) {
    const Sweep s = Sweep::load(dir / file);
    EXPECT_EQ(s.runCount(), runs) << file;
  }
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".yaml";
  EXPECT_EQ(n, expected.size()) << "a bundled SPEC without a test";
}

// A run's scenario text, as the sweep writes it, is the base file's scenario: every example
// (every key of the format, block and flow style, quoted text, nulls) survives the round trip.
TEST(Sweep, ARunOfABaseFileIsThatFilesScenario) {
  const fs::path examples = fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples";
  int checked = 0;
  for (const auto& e : fs::directory_iterator(examples)) {
    if (e.path().extension() != ".yaml") continue;
    const Sweep s = Sweep::parse("base: " + e.path().string() + "\n", "roundtrip.yaml");
    const std::string text = s.scenarioYaml(0);
    const AnyScenario a = loadScenario(e.path());
    const AnyScenario b = parseScenario(text, "run");
    ASSERT_EQ(a.index(), b.index()) << e.path();
    std::visit([&](const auto& x) {
      using S = std::decay_t<decltype(x)>;
      const S& y = std::get<S>(b);
      EXPECT_EQ(x.description, y.description) << e.path() << "\n" << text;
      EXPECT_EQ(x.start_q, y.start_q) << e.path();
      EXPECT_EQ(x.target.position, y.target.position) << e.path();
      EXPECT_EQ(x.target.motion, y.target.motion) << e.path();
      EXPECT_EQ(x.target.radius, y.target.radius) << e.path();
      EXPECT_EQ(x.obstacles.size(), y.obstacles.size()) << e.path();
      EXPECT_EQ(x.arm.q_min, y.arm.q_min) << e.path();
      EXPECT_EQ(x.arm.tau_max, y.arm.tau_max) << e.path();
      EXPECT_EQ(x.arm.gravity, y.arm.gravity) << e.path();
      EXPECT_EQ(x.arm.payload, y.arm.payload) << e.path();
      EXPECT_EQ(x.arm.viscous, y.arm.viscous) << e.path();
      EXPECT_EQ(x.controller.type, y.controller.type) << e.path();
      EXPECT_EQ(x.controller.stiffness, y.controller.stiffness) << e.path();
      EXPECT_EQ(x.controller.repulsion.gain, y.controller.repulsion.gain) << e.path();
      EXPECT_EQ(x.controller.navigation.enabled, y.controller.navigation.enabled) << e.path();
      EXPECT_EQ(x.controller.compensation.inertia_scale, y.controller.compensation.inertia_scale);
      EXPECT_EQ(x.controller.saturation, y.controller.saturation) << e.path();
      EXPECT_EQ(x.dt, y.dt) << e.path();
      EXPECT_EQ(x.duration, y.duration) << e.path();
      EXPECT_EQ(x.integrator, y.integrator) << e.path();
      EXPECT_EQ(x.record_every, y.record_every) << e.path();
      EXPECT_EQ(x.tolerance, y.tolerance) << e.path();
    }, a);
    ++checked;
  }
  EXPECT_GE(checked, 10);
  // A quoted number stays a (rejected) string; text with quotes, colons and newlines survives.
  const Sweep q = Sweep::parse(R"(
base:
  description: "a: \"quoted\", #not a comment\nsecond line"
  robot: {model: planar2}
  start: [0.25, 0.04]
  target: [0.45, 0.10]
grid:
  controller.stiffness: ["4", 4]
)", "quoted.yaml");
  const auto sc = std::get<Scenario<2>>(parseScenario(q.scenarioYaml(1), "run"));
  EXPECT_EQ(sc.description, "a: \"quoted\", #not a comment\nsecond line");
  try {
    parseScenario(q.scenarioYaml(0), "run");
    ADD_FAILURE() << q.scenarioYaml(0);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("quoted string"), std::string::npos) << e.what();
  }
}

int runCli(const std::string& args) {
  const int rc = std::system((std::string(IMPNAV_CLI_PATH) + " " + args).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(Sweep, CommandWritesTheOutputsOrNothingOnABadSpec) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_cli-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml") << kSmall;
  std::ofstream(dir / "bad.yaml") << std::string(kBase) << "grid: {controller.stifness: [1]}\n";
  const std::string quiet = " --quiet 2>" + (dir / "stderr.txt").string();
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "a").string() +
                   " --threads 1" + quiet), 0);
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "b").string() +
                   " --threads 2" + quiet), 0);
  auto slurp = [](const fs::path& f) {
    std::ifstream in(f);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "b" / "runs.csv"));
  EXPECT_EQ(slurp(dir / "a" / "scenes.json"), slurp(dir / "b" / "scenes.json"));
  EXPECT_FALSE(fs::exists(dir / "a" / "runs"));
  const nlohmann::json a = nlohmann::json::parse(slurp(dir / "b" / "aggregate.json"));
  EXPECT_EQ(a["runs"], 20);
  EXPECT_EQ(a["threads"], 2);
  EXPECT_EQ(a["seed"], 11);
  // --seed overrides the SPEC's.
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "c").string() +
                   " --seed 12" + quiet), 0);
  EXPECT_NE(slurp(dir / "a" / "runs.csv"), slurp(dir / "c" / "runs.csv"));

  // --keep-runs: every run's folder too, and the same runs.csv.
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "k").string() +
                   " --keep-runs" + quiet), 0);
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "k" / "runs.csv"));
  const nlohmann::json kept =
      nlohmann::json::parse(slurp(dir / "k" / "runs" / "run000013-navigation" / "summary.json"));
  EXPECT_EQ(kept["scenario"], "run000013-navigation");
  EXPECT_TRUE(fs::exists(dir / "k" / "runs" / "run000000-repulsion" / "trajectory.csv"));

  EXPECT_EQ(runCli("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "d").string() +
                   quiet), 2);
  EXPECT_FALSE(fs::exists(dir / "d"));
  EXPECT_NE(slurp(dir / "stderr.txt").find("grid.controller.stifness"), std::string::npos);
}

}  // namespace
}  // namespace impnav
