// The whole-arm options' scenario keys (src/io/scenario_chain.cpp parseChainOptions):
//   controller.joint_stops: true | false                (ChainScenario::stop_model)
//   controller.repulsion.coupling: summed | stacked      (ArmRepulsionParams::coupling)
//   controller.navigation.stall: speed | progress        (navigation_stall_by_progress)
//   controller.navigation.held_links: closest | every    (navigation_every_held_link)
//   controller.navigation.link_attraction: true | false  (navigation_link_attraction)
// Each is read into its field (absent: the default), echoed in summary.json only when not at its
// default, every bad value is one Error naming the key; and each key switches its option: a
// trap-family scene (bench/trap_families.hpp) written as a scenario file with the key
// (tests/support/trap_scene_yaml.hpp) runs to the same summary as the scene with the C++ option
// set directly, and to a different one than the default — on a scene where the option matters
// (the ones tests/sim/chain_navigation_test.cpp and the rates programs single out).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <variant>

#include "impnav/bench/trap_families.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/scenario_errors.hpp"
#include "support/trap_scene_yaml.hpp"

namespace impnav {
namespace {

constexpr const char* kPanda = "robot: {model: panda}\n"
                               "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                               "target: [0.45, 0.15, 0.40]\n";
constexpr const char* kLaws = "  repulsion: {gain: 3000, range: 0.05";  // + "}" or options


ChainScenario chainOf(const std::string& yaml) { return testsupport::chainScenarioOf(yaml, "options.yaml"); }
using testsupport::expectScenarioError;

TEST(ScenarioChainOptions, AbsentKeysKeepTheDefaults) {
  const ChainScenario s = chainOf(std::string(kPanda) + "controller:\n" + kLaws +
                                  "}\n  navigation: {gain: 1}\n");
  const ChainScenario d;
  EXPECT_EQ(s.stop_model, d.stop_model);
  EXPECT_FALSE(s.stop_model);
  EXPECT_EQ(s.repulsion.coupling, PairCoupling::summed);
  EXPECT_FALSE(s.navigation_stall_by_progress);
  EXPECT_FALSE(s.navigation_every_held_link);
  EXPECT_TRUE(s.navigation_link_attraction);
  // and summary.json has none of the options' fields
  const nlohmann::ordered_json j = summaryJson(s, RunMetrics{});
  const nlohmann::ordered_json& c = j["controller"];
  EXPECT_FALSE(c.contains("joint_stops"));
  EXPECT_FALSE(c["repulsion"].contains("coupling"));
  for (const char* key : {"stall", "held_links", "link_attraction"})
    EXPECT_FALSE(c["navigation"].contains(key)) << key;
}

TEST(ScenarioChainOptions, EveryKeyIsReadAndEchoed) {
  const ChainScenario s = chainOf(
      std::string(kPanda) + "controller:\n" + kLaws +
      ", coupling: stacked}\n  joint_stops: true\n"
      "  navigation: {gain: 1, stall: progress, held_links: every, link_attraction: false}\n");
  EXPECT_TRUE(s.stop_model);
  EXPECT_EQ(s.repulsion.coupling, PairCoupling::stacked);
  EXPECT_TRUE(s.navigation_stall_by_progress);
  EXPECT_TRUE(s.navigation_every_held_link);
  EXPECT_FALSE(s.navigation_link_attraction);
  const nlohmann::ordered_json j = summaryJson(s, RunMetrics{});
  const nlohmann::ordered_json& c = j["controller"];
  EXPECT_EQ(c["joint_stops"], true);
  EXPECT_EQ(c["repulsion"]["coupling"], "stacked");
  EXPECT_EQ(c["navigation"]["stall"], "progress");
  EXPECT_EQ(c["navigation"]["held_links"], "every");
  EXPECT_EQ(c["navigation"]["link_attraction"], false);

  // the defaults written out are the defaults
  const ChainScenario d = chainOf(
      std::string(kPanda) + "controller:\n" + kLaws +
      ", coupling: summed}\n  joint_stops: false\n"
      "  navigation: {gain: 1, stall: speed, held_links: closest, link_attraction: true}\n");
  EXPECT_FALSE(d.stop_model);
  EXPECT_EQ(d.repulsion.coupling, PairCoupling::summed);
  EXPECT_FALSE(d.navigation_stall_by_progress);
  EXPECT_FALSE(d.navigation_every_held_link);
  EXPECT_TRUE(d.navigation_link_attraction);
}

// controller.joint_limit_repulsion (tests/io/scenario_chain_shapes_test.cpp reads it): summary.json
// echoes the law as run when it is on, and has no field when it is off.
TEST(ScenarioChainOptions, TheJointLimitRepulsionIsEchoedWhenOn) {
  ChainScenario s = chainOf(std::string(kPanda) + "controller: {joint_limit_repulsion: {range: 0.3}}\n");
  nlohmann::ordered_json j = summaryJson(s, RunMetrics{});
  EXPECT_EQ(j["controller"]["joint_limit_repulsion"]["range"], 0.3);
  EXPECT_EQ(j["controller"]["joint_limit_repulsion"]["gain"], s.joint_limit_repulsion.gain);
  EXPECT_EQ(j["controller"]["joint_limit_repulsion"]["damping"], s.joint_limit_repulsion.damping);
  s = chainOf(kPanda);
  j = summaryJson(s, RunMetrics{});
  EXPECT_FALSE(j["controller"].contains("joint_limit_repulsion"));
}

TEST(ScenarioChainOptions, BadValues) {
  const std::string p = std::string(kPanda) + "controller:\n";
  expectScenarioError(p + "  joint_stops: yes\n", "controller.joint_stops", "must be true or false");
  expectScenarioError(p + "  joint_stops: 1\n", "controller.joint_stops", "must be true or false");
  expectScenarioError("robot: {model: panda, joint_stops: false}\n" +
                  std::string(kPanda).substr(std::string(kPanda).find('\n') + 1) +
                  "controller: {joint_stops: true}\n",
              "controller.joint_stops", "needs robot.joint_stops: true");
  expectScenarioError(p + kLaws + ", coupling: stack}\n", "controller.repulsion.coupling",
              "must be one of summed | stacked, got \"stack\" (did you mean 'stacked'?)");
  expectScenarioError(p + kLaws + ", coupling: [summed]}\n", "controller.repulsion.coupling",
              "must be one of summed | stacked");
  expectScenarioError(p + kLaws + ", couplng: stacked}\n", "controller.repulsion.couplng",
              "unknown key (did you mean 'coupling'?)");
  const std::string nav = p + kLaws + "}\n  navigation: {gain: 1, ";
  expectScenarioError(nav + "stall: time}\n", "controller.navigation.stall",
              "must be one of speed | progress, got \"time\"");
  expectScenarioError(nav + "stall: true}\n", "controller.navigation.stall",
              "must be one of speed | progress");
  expectScenarioError(nav + "held_links: all}\n", "controller.navigation.held_links",
              "must be one of closest | every, got \"all\"");
  expectScenarioError(nav + "link_attraction: off}\n", "controller.navigation.link_attraction",
              "must be true or false");
  expectScenarioError(nav + "held_link: every}\n", "controller.navigation.held_link",
              "unknown key (did you mean 'held_links'?)");
  // the navigation options come with the navigation, which needs the repulsion
  expectScenarioError(p + "  navigation: {gain: 1, stall: progress}\n", "controller.navigation",
              "needs controller.repulsion");
  // the thesis arms have none of these keys
  const std::string elbow = "robot: {model: elbow3}\nstart: [0.3, 0.2, 0.3]\n"
                            "target: [0.5, -0.1, 0.25]\ncontroller:\n";
  expectScenarioError(elbow + "  joint_stops: true\n", "controller.joint_stops", "unknown key");
  expectScenarioError(elbow + kLaws + ", coupling: stacked}\n", "controller.repulsion.coupling",
              "unknown key");
  expectScenarioError(elbow + kLaws + "}\n  navigation: {gain: 1, stall: progress}\n",
              "controller.navigation.stall", "unknown key");
}

// The summary of a run, without what is the machine's (wall_time_s) or the file's (robot_file:
// the bundled arm's path as found).
nlohmann::ordered_json summaryOf(const ChainScenario& s) {
  nlohmann::ordered_json j = summaryJson(s, simulate(s));
  j.erase("wall_time_s");
  j.erase("robot_file");
  return j;
}

struct Option {
  const char* what;
  bench::TrapFamily family;
  int seed;
  void (*set)(ChainScenario&);
};

// Each option on a Panda trap scene where it matters: bar 2 (two bodies held at once,
// tests/sim/chain_navigation_test.cpp), bar 3 (the link episode fooled by a vibration, ibid.),
// box 24 (a joint resting on its stop during the escape, ibid.).
const Option kOptions[] = {
    {"controller.joint_stops: true", bench::TrapFamily::box, 24,
     [](ChainScenario& s) { s.stop_model = true; }},
    {"controller.repulsion.coupling: stacked", bench::TrapFamily::bar, 2,
     [](ChainScenario& s) { s.repulsion.coupling = PairCoupling::stacked; }},
    {"controller.navigation.stall: progress", bench::TrapFamily::bar, 3,
     [](ChainScenario& s) { s.navigation_stall_by_progress = true; }},
    {"controller.navigation.held_links: every", bench::TrapFamily::bar, 2,
     [](ChainScenario& s) { s.navigation_every_held_link = true; }},
    {"controller.navigation.link_attraction: false", bench::TrapFamily::bar, 2,
     [](ChainScenario& s) { s.navigation_link_attraction = false; }},
};

TEST(ScenarioChainOptions, EachKeySwitchesItsOption) {
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  for (const Option& o : kOptions) {
    SCOPED_TRACE(o.what);
    const bench::TrapScene scene = bench::makeTrapScene(arm, o.family, o.seed);
    ASSERT_TRUE(scene.valid);
    // The scene as a file without the key, and with it. (Both are read from files: a box's
    // rotation written as a quaternion is not the generator's matrix to the last bit.)
    const ChainScenario generated = bench::withEscape(scene.scenario, true);
    ChainScenario with_option = generated;
    o.set(with_option);
    const std::string yaml = testsupport::yamlOfTrapScene(arm, with_option);
    const std::string key = std::string(o.what).substr(std::string(o.what).rfind('.') + 1);
    ASSERT_NE(yaml.find(key), std::string::npos) << yaml;
    ASSERT_EQ(testsupport::yamlOfTrapScene(arm, generated).find(key), std::string::npos);
    const ChainScenario plain = chainOf(testsupport::yamlOfTrapScene(arm, generated));
    ChainScenario direct = plain;  // the option set in C++
    o.set(direct);
    const ChainScenario keyed = chainOf(yaml);
    const nlohmann::ordered_json by_key = summaryOf(keyed);
    const nlohmann::ordered_json by_cpp = summaryOf(direct);
    EXPECT_EQ(by_key.dump(), by_cpp.dump());
    const nlohmann::ordered_json by_default = summaryOf(plain);
    // the run differs, not only the echo of the option
    const auto run = [](const nlohmann::ordered_json& j) {
      return nlohmann::ordered_json{{"final_error", j["final_error"]},
                                    {"min_clearance", j["min_clearance"]},
                                    {"path_length", j["path_length"]},
                                    {"navigation_time", j["navigation_time"]}};
    };
    EXPECT_NE(run(by_key).dump(), run(by_default).dump());
    std::printf("%s (Panda %s %d): final error %.4f m, min clearance %.4f m; default %.4f m, "
                "%.4f m\n",
                o.what, bench::toString(o.family), o.seed, by_key["final_error"].get<double>(),
                by_key["min_clearance"].get<double>(), by_default["final_error"].get<double>(),
                by_default["min_clearance"].get<double>());
  }
}

}  // namespace
}  // namespace impnav
