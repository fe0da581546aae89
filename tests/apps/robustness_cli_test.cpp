// Hostile input through the real command line (docs/robustness.md: one test per row).
//
// Every scenario that cannot start must exit 2 with ONE line on stderr naming the file, the key
// and the reason, and must write nothing under --out (the spec: "nothing is written for a run
// that cannot start"). Runs that can start but meet a hard case (overlapping obstacles, the
// target straight behind an obstacle, a start at the elbow singularity, unstable gains) must end
// with the documented status and outputs that hold only finite numbers.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/hardening_support.hpp"
#include "impnav/control/navigation.hpp"

namespace impnav {
namespace {

using test::CliResult;
using test::fs::path;

constexpr const char* kElbow = "robot: {model: elbow3}\n"
                               "start: [0.25, 0.25, 0.30]\n"
                               "target: [0.50, -0.10, 0.25]\n";
constexpr const char* kPlanar = "robot: {model: planar2}\n"
                                "start: [0.45, 0.10]\n"
                                "target: [0.20, 0.35]\n";

struct BadInput {
  const char* name;      // the test's name (and the file's stem)
  std::string yaml;      // the file's text
  const char* key;       // the key path the message must name ("" for the whole file)
  const char* reason;    // a fragment of the reason the message must give
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.name; }

std::string elbowWith(const std::string& robot_extra, const std::string& rest = "") {
  return "robot: {model: elbow3" + robot_extra + "}\nstart: [0.25, 0.25, 0.30]\n"
         "target: [0.50, -0.10, 0.25]\n" + rest;
}

const std::vector<BadInput>& badInputs() {
  static const std::vector<BadInput> cases = {
      // Malformed YAML
      {"malformed_unclosed_flow", "robot: {model: elbow3\nstart: [0.25, 0.25, 0.30]\n", "",
       "malformed YAML"},
      {"malformed_tab_indent", "robot:\n\tmodel: elbow3\n", "", "malformed YAML"},
      {"malformed_bad_escape", "name: \"a\\q\"\n", "", "malformed YAML"},
      {"malformed_deep_nesting", "a: " + std::string(2000, '[') + std::string(2000, ']') + "\n",
       "", "malformed YAML"},
      {"malformed_binary", std::string("\x00\xff\xfe\x01 binary", 12), "", ""},
      {"malformed_control_byte_escape", "name: \"\\\x0b\"\n", "",
       "malformed YAML: unknown escape character: ?"},
      {"empty_file", "", "", "the scenario is empty"},
      {"two_documents", std::string(kPlanar) + "---\nrobot: {model: planar2}\n", "",
       "2 YAML documents"},
      {"duplicate_key", std::string(kPlanar) + "start: [0.45, 0.10]\n", "start", "duplicate key"},
      // Wrong types
      {"type_text_for_number", std::string(kPlanar) + "controller: {stiffness: four}\n",
       "controller.stiffness", "must be a number > 0, got \"four\""},
      {"type_quoted_number", std::string(kPlanar) + "controller: {stiffness: \"4\"}\n",
       "controller.stiffness", "a quoted string, not a number"},
      {"type_number_for_list", "robot: {model: planar2}\nstart: 0.45\ntarget: [0.20, 0.35]\n",
       "start", "expected the tool point"},
      {"type_list_for_number", std::string(kPlanar) + "simulation: {dt: [0.004]}\n",
       "simulation.dt", "must be a number > 0"},
      {"type_number_for_model", "robot: {model: 3}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n",
       "robot.model", "must be one of elbow3 | planar2"},
      {"type_yes_for_bool", std::string(kPlanar) + "controller: {compensation: {gravity: yes}}\n",
       "controller.compensation.gravity", "must be true or false"},
      {"type_mapping_for_controller", std::string(kPlanar) + "controller: impedance\n",
       "controller", "expected a mapping"},
      {"type_wrong_dimension", "robot: {model: planar2}\nstart: [0.45, 0.10, 0.3]\n"
                               "target: [0.20, 0.35]\n", "start", "expected 2"},
      {"type_fraction_record_every", std::string(kPlanar) + "simulation: {record_every: 1.5}\n",
       "simulation.record_every", "must be an integer"},
      // Text that is not UTF-8 (found by fuzz_scenario: it used to pass, run, then fail writing
      // summary.json), control bytes in a key
      {"description_not_utf8", std::string("description: caf\xe9\n") + kPlanar, "description",
       "must be UTF-8 text"},
      {"name_not_utf8", std::string("name: caf\xe9\n") + kPlanar, "name", "must be UTF-8 text"},
      {"control_bytes_in_key", std::string("\x1b[31m: 1\n") + kPlanar, "?[31m", "unknown key"},
      // Unknown keys
      {"unknown_key_typo", std::string(kPlanar) + "controller: {stifness: 4}\n",
       "controller.stifness", "unknown key (did you mean 'stiffness'?)"},
      {"unknown_top_level_key", std::string(kPlanar) + "simulaton: {dt: 0.01}\n", "simulaton",
       "unknown key"},
      {"unknown_robot", "robot: {model: puma560}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n",
       "robot.model", "must be one of"},
      {"missing_target", "robot: {model: planar2}\nstart: [0.45, 0.10]\n", "target", "missing"},
      // NaN and infinity anywhere
      {"nan_start", "robot: {model: planar2}\nstart: [.nan, 0.10]\ntarget: [0.20, 0.35]\n",
       "start[0]", "NaN and infinity are not allowed"},
      {"nan_target", "robot: {model: planar2}\nstart: [0.45, 0.10]\ntarget: [0.20, .NaN]\n",
       "target[1]", "NaN and infinity are not allowed"},
      {"inf_stiffness", std::string(kPlanar) + "controller: {stiffness: .inf}\n",
       "controller.stiffness", "NaN and infinity are not allowed"},
      {"minus_inf_gravity", elbowWith(", gravity: [0, 0, -.inf]"), "robot.gravity[2]",
       "NaN and infinity are not allowed"},
      {"inf_torque_limit", elbowWith(", torque_limits: [14, .inf, 14]"), "robot.torque_limits[1]",
       "NaN and infinity are not allowed"},
      {"nan_joint_limit", elbowWith(", joint_limits: [[-1.9, 1.9], [-0.4, nan], [-2.1, 0]]"),
       "robot.joint_limits[1][1]", "NaN and infinity are not allowed"},
      {"overflow_dt", std::string(kPlanar) + "simulation: {dt: 1e999}\n", "simulation.dt",
       "NaN and infinity are not allowed"},
      {"inf_obstacle_center", std::string(kElbow) + "obstacles: [{center: [.inf, 0, 0.25], "
                                                    "radius: 0.05}]\n",
       "obstacles[0].center[0]", "NaN and infinity are not allowed"},
      {"nan_obstacle_radius", std::string(kElbow) + "obstacles: [{center: [0.4, 0, 0.25], "
                                                    "radius: .nan}]\n",
       "obstacles[0].radius", "NaN and infinity are not allowed"},
      {"inf_repulsion_gain", std::string(kElbow) + "controller: {repulsion: {gain: .inf, "
                                                   "range: 0.05}}\n",
       "controller.repulsion.gain", "NaN and infinity are not allowed"},
      {"nan_omega", "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\ntarget: {position: "
                    "[0.50, -0.10, 0.25], motion: {type: circle, radius: 0.04, omega: .nan}}\n",
       "target.motion.omega", "NaN and infinity are not allowed"},
      {"inf_line_velocity", "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\ntarget: "
                            "{position: [0.50, -0.10, 0.25], motion: {type: line, velocity: "
                            "[0, -.inf, 0]}}\n",
       "target.motion.velocity[1]", "NaN and infinity are not allowed"},
      {"nan_payload", elbowWith(", payload: .nan"), "robot.payload",
       "NaN and infinity are not allowed"},
      {"inf_tolerance", std::string(kElbow) + "success: {tolerance: .inf}\n", "success.tolerance",
       "NaN and infinity are not allowed"},
      // Masses, lengths, radii, dt: zero or negative
      {"zero_mass", elbowWith(", links: [{}, {mass: 0}, {}]"), "robot.links[1].mass",
       "must be a number > 0, got 0"},
      {"negative_mass", elbowWith(", links: [{}, {}, {mass: -1}]"), "robot.links[2].mass",
       "must be a number > 0, got -1"},
      {"negative_payload", elbowWith(", payload: -1"), "robot.payload",
       "must be a number >= 0, got -1"},
      {"negative_inertia", elbowWith(", links: [{}, {inertia: [-1, 0, 0]}, {}]"),
       "robot.links[1].inertia[0]", "must be a number >= 0"},
      {"zero_length", elbowWith(", links: [{}, {length: 0}, {}]"), "robot.links[1].length",
       "must be a number > 0, got 0"},
      {"negative_length", "robot: {model: planar2, links: [{length: -0.3}, {}]}\n"
                          "start: [0.45, 0.10]\ntarget: [0.20, 0.35]\n",
       "robot.links[0].length", "must be a number > 0, got -0.3"},
      {"negative_base_height", elbowWith(", base_height: -1"), "robot.base_height",
       "must be a number >= 0"},
      {"zero_obstacle_radius", std::string(kElbow) + "obstacles: [{center: [0.4, 0, 0.25], "
                                                     "radius: 0}]\n",
       "obstacles[0].radius", "must be a number > 0, got 0"},
      {"negative_obstacle_radius", std::string(kElbow) + "obstacles: [{center: [0.4, 0, 0.25], "
                                                         "radius: -0.05}]\n",
       "obstacles[0].radius", "must be a number > 0, got -0.05"},
      {"obstacle_centre_1e163", std::string(kElbow) + "obstacles: [{center: [0.4, 8.9e163, "
                                                      "0.25], radius: 0.05}]\n",
       "obstacles[0].center", "coordinates beyond ±1000 m are not supported"},
      {"obstacle_radius_1e4", std::string(kElbow) + "obstacles: [{center: [0.4, 0, 50], "
                                                    "radius: 1.0e4}]\n",
       "obstacles[0].radius", "must be at most 1000 m"},
      {"zero_circle_radius", "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\ntarget: "
                             "{position: [0.50, -0.10, 0.25], motion: {type: circle, radius: 0, "
                             "omega: 0.3}}\n",
       "target.motion.radius", "must be a number > 0, got 0"},
      {"zero_repulsion_range", std::string(kElbow) + "controller: {repulsion: {gain: 5000, "
                                                     "range: 0}}\n",
       "controller.repulsion.range", "must be a number > 0, got 0"},
      {"zero_torque_limit", elbowWith(", torque_limits: [0, 14, 14]"), "robot.torque_limits[0]",
       "must be a number > 0, got 0"},
      {"zero_dt", std::string(kElbow) + "simulation: {dt: 0}\n", "simulation.dt",
       "must be a number > 0, got 0"},
      {"negative_dt", std::string(kElbow) + "simulation: {dt: -0.004}\n", "simulation.dt",
       "must be a number > 0, got -0.004"},
      {"zero_duration", std::string(kElbow) + "simulation: {duration: 0}\n",
       "simulation.duration", "must be a number > 0, got 0"},
      {"zero_tolerance", std::string(kElbow) + "success: {tolerance: 0}\n", "success.tolerance",
       "must be a number > 0, got 0"},
      {"negative_stiffness", std::string(kElbow) + "controller: {stiffness: -4}\n",
       "controller.stiffness", "must be a number > 0, got -4"},
      // dt and the duration
      {"dt_larger_than_duration", std::string(kElbow) + "simulation: {dt: 2, duration: 1}\n",
       "simulation.dt", "is larger than the duration"},
      {"too_many_steps", std::string(kElbow) + "simulation: {dt: 1e-9, duration: 1000}\n",
       "simulation.dt", "steps is more than"},
      // Start and target: reach, joint limits, obstacles
      {"start_out_of_reach", "robot: {model: elbow3}\nstart: [2.0, 0.0, 0.30]\n"
                             "target: [0.50, -0.10, 0.25]\n",
       "start", "out of reach of elbow3"},
      {"target_out_of_reach", "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
                              "target: [0.0, 0.0, 3.0]\n",
       "target", "out of reach of elbow3"},
      {"target_out_of_reach_planar2", "robot: {model: planar2}\nstart: [0.45, 0.10]\n"
                                      "target: [2.0, 0.35]\n",
       "target", "out of reach of planar2"},
      {"moving_target_leaves_reach", "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
                                     "target: {position: [0.50, -0.10, 0.25], motion: {type: "
                                     "line, velocity: [0.1, 0, 0]}}\n",
       "target.motion", "leaves the work volume"},
      {"start_joints_outside_limits", "robot: {model: elbow3}\nstart: {joints: [3.0, 0.5, -1]}\n"
                                      "target: [0.50, -0.10, 0.25]\n",
       "start.joints", "outside its joint limits"},
      {"start_point_outside_limits", "robot: {model: elbow3}\nstart: [-0.4, 0.0, 0.30]\n"
                                     "target: [0.50, -0.10, 0.25]\n",
       "start", "outside the work volume"},
      {"target_outside_limits", "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
                                "target: [-0.4, 0.0, 0.30]\n",
       "target", "outside the work volume"},
      {"joint_limits_swapped", elbowWith(", joint_limits: [[1, -1], [-0.47, 1.484], "
                                         "[-2.13, 0.0]]"),
       "robot.joint_limits[0]", "min must be < max"},
      {"start_inside_obstacle", std::string(kElbow) + "obstacles: [{center: [0.26, 0.25, 0.30], "
                                                      "radius: 0.05}]\n",
       "start", "inside (or on) obstacles[0]"},
      {"target_inside_obstacle", std::string(kElbow) + "obstacles: [{center: [0.50, -0.10, "
                                                       "0.26], radius: 0.05}]\n",
       "target", "inside (or on) obstacles[0]"},
      {"moving_target_through_obstacle",
       "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\ntarget: {position: [0.50, -0.10, "
       "0.25], motion: {type: circle, radius: 0.04, omega: 0.3}}\nobstacles: [{center: [0.50, "
       "-0.14, 0.25], radius: 0.01}]\n",
       "target.motion", "inside (or on) obstacles[0]"},
      // Names and combinations
      {"unsafe_name", std::string("name: ../evil\n") + kPlanar, "name", "not a safe folder name"},
      // Issue 18, item 9: the length is counted in bytes, and the message says so (it said
      // "characters" and refused 101 x e-acute, 202 bytes).
      {"name_length_counted_in_bytes", "name: " + [] {
         std::string s;
         for (int i = 0; i < 101; ++i) s += "\xc3\xa9";
         return s;
       }() + "\n" + kPlanar,
       "name", "1 to 200 bytes of UTF-8 (this one is 202;"},
      {"navigation_without_repulsion", std::string(kPlanar) + "controller: {navigation: "
                                                              "{gain: 1}}\n",
       "controller.navigation", "needs controller.repulsion"},
  };
  return cases;
}

class BadScenario : public ::testing::TestWithParam<BadInput> {};

// stderr: exactly one line "impnav: error: FILE: KEY: reason", naming the file, the key and the
// reason; exit status 2; nothing at all under --out.
TEST_P(BadScenario, ExitsTwoWithOneLineAndWritesNothing) {
  const BadInput& c = GetParam();
  const path dir = test::scratchDir();
  const path file = dir / (std::string(c.name) + ".yaml");
  test::writeText(file, c.yaml);
  const path out = dir / "out";
  const CliResult r = test::runCli({"run", file.string(), "--out", out.string(), "--no-plots"},
                                   dir);
  EXPECT_EQ(r.status, 2) << r.err;
  const std::vector<std::string> err_lines = test::lines(r.err);
  ASSERT_EQ(err_lines.size(), 1u) << r.err;
  const std::string& line = err_lines[0];
  std::cout << line << "\n";  // the message, for docs/robustness.md
  EXPECT_EQ(line.rfind("impnav: error: " + file.string() + ": ", 0), 0u) << line;
  if (*c.key) {
    EXPECT_NE(line.find(file.string() + ": " + c.key + ": "), std::string::npos) << line;
  }
  EXPECT_NE(line.find(c.reason), std::string::npos) << line;
  for (char ch : line) EXPECT_GE(static_cast<unsigned char>(ch), 32) << "control byte: " << line;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(test::fs::exists(out)) << "something was written under --out";
}

INSTANTIATE_TEST_SUITE_P(Robustness, BadScenario, ::testing::ValuesIn(badInputs()),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(Robustness, MissingFileDirectoryAndHugeFileExitTwo) {
  const path dir = test::scratchDir();
  const path out = dir / "out";
  const path huge = dir / "huge.yaml";
  test::writeText(huge, std::string(kPlanar) + "description: " + std::string(5u << 20, 'x') +
                            "\n");
  const std::vector<std::pair<path, std::string>> cases = {
      {dir / "missing.yaml", "cannot read the scenario file"},
      {dir, "is a directory"},
      {huge, "at most"},
  };
  for (const auto& [file, reason] : cases) {
    const CliResult r = test::runCli({"run", file.string(), "--out", out.string()}, dir);
    EXPECT_EQ(r.status, 2) << r.err;
    ASSERT_EQ(test::lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_FALSE(test::fs::exists(out));
  }
}

// A wrong or missing command word is named, with the commands there are; --version answers.
TEST(Robustness, UnknownOrMissingCommandExitsTwoNamingIt) {
  const path dir = test::scratchDir();
  const CliResult unknown = test::runCli({"frobnicate", "x.yaml"}, dir);
  EXPECT_EQ(unknown.status, 2);
  ASSERT_EQ(test::lines(unknown.err).size(), 1u) << unknown.err;
  EXPECT_NE(unknown.err.find("'frobnicate' is not a command"), std::string::npos) << unknown.err;
  EXPECT_NE(unknown.err.find("run, plot, figures, sweep"), std::string::npos) << unknown.err;
  const CliResult none = test::runCli({}, dir);
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.err.find("a command is required"), std::string::npos) << none.err;
  const CliResult version = test::runCli({"--version"}, dir);
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("impnav ", 0), 0u) << version.out;
}

// Every file is loaded before any runs: one bad file among good ones writes nothing at all.
TEST(Robustness, OneBadFileAmongGoodOnesWritesNothing) {
  const path dir = test::scratchDir();
  const path good = dir / "good.yaml", bad = dir / "bad.yaml", out = dir / "out";
  test::writeText(good, std::string(kPlanar) + "simulation: {duration: 0.1}\n");
  test::writeText(bad, std::string(kPlanar) + "simulation: {dt: -1}\n");
  const CliResult r = test::runCli({"run", good.string(), bad.string(), "--out", out.string(),
                                    "--no-plots"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ": simulation.dt: "), std::string::npos) << r.err;
  EXPECT_FALSE(test::fs::exists(out));
}

TEST(Robustness, TwoScenariosWithOneNameExitTwo) {
  const path dir = test::scratchDir();
  const path a = dir / "a.yaml", b = dir / "b.yaml", out = dir / "out";
  test::writeText(a, std::string("name: same\n") + kPlanar);
  test::writeText(b, std::string("name: same\n") + kPlanar);
  const CliResult r = test::runCli({"run", a.string(), b.string(), "--out", out.string()}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(test::lines(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find(b.string() + ": name: "), std::string::npos) << r.err;
  EXPECT_FALSE(test::fs::exists(out));
}

// `impnav inspect --batch`: a bad line stops with status 2, naming the line and the token.
TEST(Robustness, InspectBatchBadLinesExitTwo) {
  const path dir = test::scratchDir();
  const std::string good = "0.3 0.5 -1 0.1 -0.2 0.3 1 2 3\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {good + "0.3 0.5 nan 0 0 0 0 0 0\n", "stdin line 2: value 3 'nan' is not a finite number"},
      {good + "0.3 0.5 -1 inf 0 0 0 0 0\n", "stdin line 2: value 4 'inf' is not a finite number"},
      {"1e999 0 0 0 0 0 0 0 0\n", "stdin line 1: value 1 '1e999' is not a finite number"},
      {"0.3,0.5,-1 0 0 0 0 0 0\n", "stdin line 1: value 1 '0.3,0.5,-1' is not a finite number"},
      {"0x10 0 0 0 0 0 0 0 0\n", "stdin line 1: value 1 '0x10' is not a finite number"},
      {good + "\n0.3 0.5 -1\n", "stdin line 3: expected 9 numbers"},
      {"0 0 0 0 0 0 0 0 0 0\n", "stdin line 1: expected 9 numbers"},
      {std::string("0 0 0 \x01\x1b[31m 0 0 0 0 0\n"), "stdin line 1: value 4"},
  };
  for (const auto& [input, reason] : cases) {
    const path in = dir / "stdin.txt";
    test::writeText(in, input);
    const CliResult r = test::runCli({"inspect", "--robot", "elbow3", "--batch"}, dir, in);
    EXPECT_EQ(r.status, 2) << input;
    const std::vector<std::string> err_lines = test::lines(r.err);
    ASSERT_EQ(err_lines.size(), 1u) << r.err;
    EXPECT_NE(err_lines[0].find(reason), std::string::npos) << err_lines[0];
    for (char ch : err_lines[0]) EXPECT_TRUE(static_cast<unsigned char>(ch) >= 32) << r.err;
  }
  // Options: the same parser.
  const CliResult r = test::runCli({"inspect", "--robot", "elbow3", "--q", "0.3,nan,1"}, dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--q: value 2 'nan' is not a finite number"), std::string::npos) << r.err;
}

// ---------------------------------------------------------------------------------------------
// Runs that can start but meet a hard case

struct RunFiles {
  CliResult cli;
  nlohmann::json summary;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

RunFiles runScenario(const std::string& name, const std::string& yaml) {
  const path dir = test::scratchDir();
  const path file = dir / (name + ".yaml"), out = dir / "out";
  test::writeText(file, yaml);
  RunFiles f;
  f.cli = test::runCli({"run", file.string(), "--out", out.string(), "--no-plots", "--quiet"},
                       dir);
  const path run = out / name;
  if (test::fs::exists(run / "summary.json"))
    f.summary = nlohmann::json::parse(test::readText(run / "summary.json"));
  const std::vector<std::string> csv = test::lines(test::readText(run / "trajectory.csv"));
  if (!csv.empty()) f.header = test::csvFields(csv[0]);
  for (std::size_t i = 1; i < csv.size(); ++i) f.rows.push_back(test::csvFields(csv[i]));
  return f;
}

int column(const RunFiles& f, const std::string& name) {
  for (std::size_t i = 0; i < f.header.size(); ++i)
    if (f.header[i] == name) return static_cast<int>(i);
  ADD_FAILURE() << "no column " << name;
  return 0;
}

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

// Every numeric field of trajectory.csv is a complete finite number; `clearance` and `sensed_*`
// may be empty only in a run without obstacles.
void expectFiniteCsv(const RunFiles& f, bool obstacles) {
  ASSERT_FALSE(f.header.empty());
  for (const auto& row : f.rows) {
    ASSERT_EQ(row.size(), f.header.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string& h = f.header[i];
      if (h == "mode" || h == "flags") continue;
      if (!obstacles && (h == "clearance" || h.rfind("sensed_", 0) == 0)) {
        EXPECT_TRUE(row[i].empty()) << h;
        continue;
      }
      ASSERT_FALSE(row[i].empty()) << "empty " << h;
      char* end = nullptr;
      const double v = std::strtod(row[i].c_str(), &end);
      EXPECT_EQ(*end, '\0') << h << " = " << row[i];
      EXPECT_TRUE(std::isfinite(v)) << h << " = " << row[i];
    }
  }
}

bool anyRowFlag(const RunFiles& f, const std::string& flag) {
  const int c = column(f, "flags");
  for (const auto& row : f.rows)
    if ((";" + row[c] + ";").find(";" + flag + ";") != std::string::npos) return true;
  return false;
}

// Overlapping obstacles are allowed: the repulsion of the closest surface acts, the tool goes
// round their union and never enters it.
TEST(Robustness, OverlappingObstaclesRunAndKeepClear) {
  const RunFiles f = runScenario("overlap",
                                 "robot: {model: elbow3}\nstart: [0.42, 0.20, 0.30]\n"
                                 "target: [0.40, -0.20, 0.27]\nobstacles:\n"
                                 "  - {center: [0.4, 0.0, 0.25], radius: 0.05}\n"
                                 "  - {center: [0.4, 0.04, 0.25], radius: 0.05}\n"
                                 "controller:\n  repulsion: {gain: 5000, range: 0.05, "
                                 "damping: 10.0}\n  joint_limit_damping: 10.0\n");
  EXPECT_EQ(f.cli.status, 0) << f.cli.err;
  EXPECT_TRUE(f.summary["reached"].get<bool>());
  EXPECT_GT(f.summary["min_clearance"].get<double>(), 0.0);
  EXPECT_EQ(f.summary["flags_count"]["inside_obstacle"].get<long>(), 0);
  expectFiniteCsv(f, true);
  for (const auto& row : f.rows) EXPECT_GT(num(row[column(f, "clearance")]), 0.0);
}

// The target straight behind a sphere on the start's line (elbow3): attraction and repulsion are
// collinear, the tool stalls, the trap is detected and Surface Navigation takes it round a side.
TEST(Robustness, TargetExactlyBehindObstacleElbow3) {
  const RunFiles f = runScenario("behind3",
                                 "robot: {model: elbow3}\nstart: [0.30, 0.0, 0.25]\n"
                                 "target: [0.50, 0.0, 0.25]\n"
                                 "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.04}]\n"
                                 "controller:\n  repulsion: {gain: 5000, range: 0.05, "
                                 "damping: 10.0}\n  navigation: {gain: 1.0}\n"
                                 "simulation: {duration: 20}\n");
  EXPECT_EQ(f.cli.status, 0) << f.cli.err;
  EXPECT_TRUE(f.summary["trap_detected"].get<bool>());
  EXPECT_GT(f.summary["navigation_time"].get<double>(), 0.0);
  EXPECT_TRUE(f.summary["reached"].get<bool>());
  EXPECT_GT(f.summary["min_clearance"].get<double>(), 0.0);
  EXPECT_TRUE(anyRowFlag(f, "trap"));
  expectFiniteCsv(f, true);
  // The side: over the top (the documented choice when V2 x V1 vanishes), never sideways.
  double z_max = 0.0, y_abs = 0.0;
  for (const auto& row : f.rows) {
    z_max = std::max(z_max, num(row[column(f, "z")]));
    y_abs = std::max(y_abs, std::abs(num(row[column(f, "y")])));
  }
  EXPECT_GT(z_max, 0.25 + 0.04);
  EXPECT_LT(y_abs, 1e-9);
}

// The same in the plane (planar2, Coastal Navigation).
TEST(Robustness, TargetExactlyBehindObstaclePlanar2) {
  const RunFiles f = runScenario("behind2",
                                 "robot: {model: planar2}\nstart: [0.25, 0.04]\n"
                                 "target: [0.58, 0.04]\n"
                                 "obstacles: [{center: [0.40, 0.04], radius: 0.05}]\n"
                                 "controller:\n  repulsion: {gain: 500, range: 0.1, damping: 20}\n"
                                 "  navigation: {gain: 4.0}\nsimulation: {duration: 25}\n");
  EXPECT_EQ(f.cli.status, 0) << f.cli.err;
  EXPECT_TRUE(f.summary["trap_detected"].get<bool>());
  EXPECT_TRUE(f.summary["reached"].get<bool>());
  EXPECT_GT(f.summary["min_clearance"].get<double>(), 0.0);
  expectFiniteCsv(f, true);
  // Counter-clockwise round the centre (0.40, 0.04) from its -x side: below it.
  double y_min = 1.0;
  for (const auto& row : f.rows) y_min = std::min(y_min, num(row[column(f, "y")]));
  EXPECT_LT(y_min, 0.04 - 0.05);
}

// Where V2 x V1 vanishes exactly (target, tool and centre collinear) the axis is chosen, never
// NaN: elbow3 goes over the top (+z), planar2 turns counter-clockwise (navigation.hpp).
TEST(Robustness, NavigationAxisWhenTheTangentVanishes) {
  // V1 is the sensor's unit outward normal (SensedObstacle::normal).
  const Vec3 outward3(-1.0, 0.0, 0.0), to_target3(0.2, 0.0, 0.0);
  NavigationState<3> s3;
  s3.axis = navigationAxis<3>(outward3, to_target3);
  ASSERT_TRUE(s3.axis.allFinite());
  const Vec3 d3 = navigationDirection<3>(outward3, s3);
  EXPECT_NEAR(d3.norm(), 1.0, 1e-12);
  EXPECT_NEAR(d3.z(), 1.0, 1e-12);  // over the top
  // Straight below the obstacle with the target above: no "up" tangent, +y is taken.
  const Vec3 below(0.0, 0.0, -1.0), above(0.0, 0.0, 0.2);
  NavigationState<3> s3b;
  s3b.axis = navigationAxis<3>(below, above);
  ASSERT_TRUE(s3b.axis.allFinite());
  EXPECT_NEAR(navigationDirection<3>(below, s3b).y(), 1.0, 1e-12);

  const Vec<2> outward2(-1.0, 0.0), to_target2(0.2, 0.0);
  NavigationState<2> s2;
  s2.axis = navigationAxis<2>(outward2, to_target2);
  const Vec<2> d2 = navigationDirection<2>(outward2, s2);
  ASSERT_TRUE(d2.allFinite());
  // Counter-clockwise about the centre: from the -x side, the tangent points to -y.
  EXPECT_NEAR(d2.y(), -1.0, 1e-12);
}

// A start exactly at the elbow singularity (elbow3 q3 = 0, the arm stretched): the damped inverse
// keeps the torques finite (`singular` in flags), the escape term leaves the singularity, and
// the tool reaches the target.
TEST(Robustness, StartAtElbowSingularity) {
  const RunFiles f = runScenario("singular", "robot: {model: elbow3}\n"
                                             "start: {joints: [0.0, 0.5, 0.0]}\n"
                                             "target: [0.50, -0.10, 0.25]\n");
  EXPECT_EQ(f.cli.status, 0) << f.cli.err;
  EXPECT_TRUE(f.summary["reached"].get<bool>());
  EXPECT_GT(f.summary["flags_count"]["singular"].get<long>(), 0);
  ASSERT_FALSE(f.rows.empty());
  EXPECT_NE(f.rows[0][column(f, "flags")].find("singular"), std::string::npos);
  EXPECT_EQ(f.rows.back()[column(f, "flags")].find("singular"), std::string::npos);
  expectFiniteCsv(f, false);
}

// The same at planar2's singularity (q2 = 0).
TEST(Robustness, StartAtPlanar2Singularity) {
  const RunFiles f = runScenario("singular2", "robot: {model: planar2}\n"
                                              "start: {joints: [0.3, 0.0]}\n"
                                              "target: [0.20, 0.35]\n");
  EXPECT_EQ(f.cli.status, 0) << f.cli.err;
  EXPECT_TRUE(f.summary["reached"].get<bool>());
  EXPECT_TRUE(anyRowFlag(f, "singular"));
  expectFiniteCsv(f, false);
}

}  // namespace
}  // namespace impnav
