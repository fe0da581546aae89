// The runs' scenarios as the plan builds them (src/sweep/plan.cpp, key_path.cpp, yaml_text.cpp).
#include <filesystem>

#include "impnav/io/scenario.hpp"
#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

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
      if constexpr (std::is_same_v<S, ChainScenario>) {  // an arm from a file
        EXPECT_EQ(x.robot, y.robot) << e.path();
        EXPECT_EQ(x.robot_file, y.robot_file) << e.path();
        EXPECT_EQ(x.dof(), y.dof()) << e.path();
        EXPECT_EQ(x.start_q, y.start_q) << e.path();
        EXPECT_EQ(x.target.position, y.target.position) << e.path();
        EXPECT_EQ(x.target_orientation.has_value(), y.target_orientation.has_value());
        if (x.target_orientation) {
          EXPECT_EQ(x.target_orientation->coeffs(), y.target_orientation->coeffs()) << e.path();
        }
        EXPECT_EQ(x.controller.stiffness, y.controller.stiffness) << e.path();
        EXPECT_EQ(x.controller.orientation.stiffness, y.controller.orientation.stiffness);
        EXPECT_EQ(x.controller.posture, y.controller.posture) << e.path();
        EXPECT_EQ(x.controller.nullspace_stiffness, y.controller.nullspace_stiffness);
        EXPECT_EQ(x.dt, y.dt) << e.path();
        EXPECT_EQ(x.duration, y.duration) << e.path();
        EXPECT_EQ(x.tolerance, y.tolerance) << e.path();
      } else {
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
      }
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

}  // namespace
}  // namespace impnav
