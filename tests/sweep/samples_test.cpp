// The random samples of a sweep (src/sweep/samples.cpp).
#include <set>

#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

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

}  // namespace
}  // namespace impnav
