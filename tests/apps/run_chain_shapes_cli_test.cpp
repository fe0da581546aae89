// Obstacle shapes of arms from files through the real command line: a degenerate shape or a
// start that already penetrates an obstacle exits 2 with one line naming the file, the key and
// the reason, and writes nothing under --out (the rule of docs/robustness.md).
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "apps/hardening_support.hpp"

namespace impnav {
namespace {

using test::CliResult;
using test::fs::path;

constexpr const char* kPanda = "robot: {model: panda}\n"
                               "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                               "target: [0.45, 0.15, 0.40]\n";

struct BadShape {
  const char* name;
  std::string obstacles;  // the `obstacles:` list
  const char* key;
  const char* reason;
};

std::ostream& operator<<(std::ostream& os, const BadShape& b) { return os << b.name; }

const std::vector<BadShape>& badShapes() {
  static const std::vector<BadShape> cases = {
      {"box_zero_size",
       "[{center: [0.9, 0.9, 0.9], radius: 0.01}, {center: [0.9, -0.9, 0.9], radius: 0.01},\n"
       " {shape: box, center: [0.8, 0, 0.2], size: [0.1, 0, 0.1]}]",
       "obstacles[2].size", "every edge length must be > 0"},
      {"plane_zero_normal", "[{shape: plane, point: [0, 0, -0.1], normal: [0, 0, 0]}]",
       "obstacles[0].normal", "the normal must not be zero"},
      {"cylinder_zero_axis",
       "[{shape: cylinder, center: [0.8, 0, 0.2], axis: [0, 0, 0], height: 0.1, radius: 0.02}]",
       "obstacles[0].axis", "the axis must not be zero"},
      {"capsule_zero_length",
       "[{shape: capsule, from: [0.8, 0, 0.2], to: [0.8, 0, 0.2], radius: 0.02}]",
       "obstacles[0].to", "zero-length capsule"},
      {"sphere_negative_radius", "[{shape: sphere, center: [0.8, 0, 0.2], radius: -0.1}]",
       "obstacles[0].radius", "must be a number > 0"},
      {"box_not_finite", "[{shape: box, center: [0.8, .nan, 0.2], size: [0.1, 0.1, 0.1]}]",
       "obstacles[0].center[1]", "NaN and infinity are not allowed"},
      {"start_penetrates_a_box",
       "[{shape: box, center: [0.3, 0, 0.6], size: [0.4, 0.4, 0.02]}]", "start",
       "touches or penetrates obstacles[0] (a box)"},
  };
  return cases;
}

class BadChainShape : public ::testing::TestWithParam<BadShape> {};

TEST_P(BadChainShape, ExitsTwoWithOneLineAndWritesNothing) {
  const BadShape& c = GetParam();
  const path dir = test::scratchDir();
  const path file = dir / (std::string(c.name) + ".yaml");
  test::writeText(file, std::string(kPanda) + "obstacles: " + c.obstacles + "\n");
  const path out = dir / "out";
  const CliResult r =
      test::runCli({"run", file.string(), "--out", out.string(), "--no-plots"}, dir);
  EXPECT_EQ(r.status, 2) << r.err;
  const std::vector<std::string> lines = test::lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  const std::string& line = lines[0];
  EXPECT_EQ(line.rfind("impnav: error: " + file.string() + ": " + c.key + ": ", 0), 0u) << line;
  EXPECT_NE(line.find(c.reason), std::string::npos) << line;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(test::fs::exists(out)) << "something was written under --out";
}

INSTANTIATE_TEST_SUITE_P(RunChainShapes, BadChainShape, ::testing::ValuesIn(badShapes()),
                         [](const auto& p) { return std::string(p.param.name); });

// The whole-arm options' keys (docs/scenario-format.md): a bad value of each exits 2 the same way.
TEST(RunChainShapes, ABadWholeArmOptionExitsTwoWithOneLineAndWritesNothing) {
  struct Bad {
    const char* controller;
    const char* key;
    const char* reason;
  };
  const Bad cases[] = {
      {"{joint_stops: maybe}", "controller.joint_stops", "must be true or false"},
      {"{repulsion: {gain: 3000, range: 0.05, coupling: joint}}", "controller.repulsion.coupling",
       "must be one of summed | stacked"},
      {"{repulsion: {gain: 3000, range: 0.05}, navigation: {gain: 1, stall: 2}}",
       "controller.navigation.stall", "must be one of speed | progress"},
      {"{repulsion: {gain: 3000, range: 0.05}, navigation: {gain: 1, held_links: both}}",
       "controller.navigation.held_links", "must be one of closest | every"},
      {"{repulsion: {gain: 3000, range: 0.05}, navigation: {gain: 1, link_attraction: null}}",
       "controller.navigation.link_attraction", "must be true or false"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.key);
    const path dir = test::scratchDir();
    const path file = dir / "options.yaml";
    test::writeText(file, std::string(kPanda) + "controller: " + c.controller + "\n");
    const path out = dir / "out";
    const CliResult r =
        test::runCli({"run", file.string(), "--out", out.string(), "--no-plots"}, dir);
    EXPECT_EQ(r.status, 2) << r.err;
    const std::vector<std::string> lines = test::lines(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("impnav: error: " + file.string() + ": " + c.key + ": ", 0), 0u)
        << lines[0];
    EXPECT_NE(lines[0].find(c.reason), std::string::npos) << lines[0];
    EXPECT_FALSE(test::fs::exists(out)) << "something was written under --out";
  }
}

}  // namespace
}  // namespace impnav
