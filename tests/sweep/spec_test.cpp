// Reading a sweep SPEC (src/sweep/spec.cpp, spec_reader.cpp).
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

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
      {"gain-study-elbow3.yaml", 4000}, {"panda-poses.yaml", 600}};
  for (const auto& [file, runs] : expected) {
    const Sweep s = Sweep::load(dir / file);
    EXPECT_EQ(s.runCount(), runs) << file;
  }
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.path().extension() == ".yaml";
  EXPECT_EQ(n, expected.size()) << "a bundled SPEC without a test";
}

// Issue 18.7: robot.model could be swept although docs/sweeps.md says it cannot (one run listed
// invalid, exit 0). Now a SPEC error naming the key, whichever way the arm would change.
TEST(SweepIssue18, RobotModelCannotBeSwept) {
  const std::string b = kBase;  // elbow3
  expectSpecError(b + "grid: {robot.model: [elbow3, planar2]}\n",
                  {"grid.robot.model", "robot.model cannot be swept", "(line 7)"});
  expectSpecError(b + "grid: {robot.model: [elbow3]}\n", {"grid.robot.model"});
  expectSpecError(b + "random: {samples: 4, robot.model: {choice: [elbow3, planar2]}}\n",
                  {"random.robot.model", "robot.model cannot be swept"});
  expectSpecError(b + "grid: {robot: [{model: elbow3}, {model: planar2}]}\n",
                  {"grid.robot", "keep its model (elbow3)", "planar2"});
  expectSpecError(b + "random: {samples: 2, robot: {choice: [{model: planar2}]}}\n",
                  {"random.robot.choice", "keep its model"});
  expectSpecError(b + "variants: [{name: p, robot.model: planar2}]\n", {"variants[0]"});
  // The arm's other values can be swept.
  const Sweep s = Sweep::parse(b + "grid: {robot.payload: [0, 0.2]}\n", "payload.yaml");
  EXPECT_EQ(s.runCount(), 2u);
  const Sweep whole = Sweep::parse(
      b + "grid: {robot: [{model: elbow3}, {model: elbow3, payload: 0.2}]}\n", "robot.yaml");
  EXPECT_EQ(whole.runCount(), 2u);
}

// Issue 18.3 at the library: a missing or special `base:` file is a SPEC error naming the key.
TEST(SweepIssue18, BaseFileIsReadWithTheScenarioLoadersChecks) {
  expectSpecError("base: /dev/zero\n", {"base: /dev/zero: is not a regular file", "(line 1)"});
  expectSpecError("base: /\n", {"base: /: is a directory, not a scenario file"});
  expectSpecError("base: no-such-file.yaml\n", {"base: ", "no-such-file.yaml", "cannot read"});
}

// An arm from a file: its file relative to the base file that names it (not to the SPEC), one
// arm per sweep, and a typo in a key path a SPEC error as for the thesis arms.
TEST(SweepChain, ArmFileRelativeToTheBaseFileAndOneArmPerSweep) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_chain_spec-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "arms");
  fs::create_directories(dir / "scen");
  fs::copy_file(fs::path(IMPNAV_SOURCE_DIR) / "robots" / "panda.urdf", dir / "arms" / "arm.urdf");
  std::ofstream(dir / "scen" / "base.yaml") << R"(
robot: {file: ../arms/arm.urdf, tool: panda_hand_tcp}
start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
target: [0.45, 0.15, 0.40]
simulation: {duration: 0.05}
)";
  std::ofstream(dir / "spec.yaml") << "base: scen/base.yaml\ngrid:\n  start.joints[0]: [0.0, 0.2]\n";
  const Sweep s = Sweep::load(dir / "spec.yaml");
  ASSERT_EQ(s.runCount(), 2u);
  const ChainScenario run = std::get<ChainScenario>(parseScenario(s.scenarioYaml(1), "run"));
  EXPECT_EQ(fs::path(run.robot_file), (dir / "arms" / "arm.urdf").lexically_normal());
  EXPECT_EQ(run.robot, "arm");
  EXPECT_EQ(run.start_q[0], 0.2);
  const SweepResult r = s.run();
  EXPECT_EQ(r.outcomes[1].status, 0) << r.outcomes[1].error;

  const std::string panda = R"(
base:
  robot: {model: panda}
  start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
  target: [0.45, 0.15, 0.40]
)";
  expectSpecError(panda + "grid: {robot.file: [x.urdf]}\n", {"grid.robot.file", "cannot be swept"});
  expectSpecError(panda + "variants: [{name: u, robot.model: ur5e}]\n", {"variants[0]"});
  expectSpecError(panda + "grid: {controller.stifness: [1, 2]}\n",
                  {"grid.controller.stifness", "unknown key"});
  fs::remove_all(dir);
}

}  // namespace
}  // namespace impnav
