// Determinism (docs/robustness.md): the same scenario run twice, by two processes, gives
// byte-identical trajectory.csv and summary.json, except summary.json's `wall_time_s` (compared
// with that one field removed). Sweeps over thread counts are tested with the sweep engine.
#include <cctype>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/hardening_support.hpp"

namespace impnav {
namespace {

using test::fs::path;

// summary.json's text without its "wall_time_s" line (the one field that measures the machine).
std::string withoutWallTime(const std::string& summary) {
  std::string out;
  int removed = 0;
  for (const std::string& line : test::lines(summary)) {
    if (line.find("\"wall_time_s\":") != std::string::npos) {
      ++removed;
      continue;
    }
    out += line + "\n";
  }
  EXPECT_EQ(removed, 1) << "expected exactly one wall_time_s line";
  return out;
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, TwoRunsGiveIdenticalOutputs) {
  const path scenario = path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples" / GetParam();
  ASSERT_TRUE(test::fs::exists(scenario)) << scenario;
  const path dir = test::scratchDir();
  const std::string name = scenario.stem().string();
  std::vector<std::string> csv, summary;
  for (const char* run : {"a", "b"}) {
    const path out = dir / run;
    const test::CliResult r = test::runCli(
        {"run", scenario.string(), "--out", out.string(), "--no-plots", "--quiet"}, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    // The folder is named by the scenario's `name`, else the file's stem: take the one there is.
    std::vector<path> runs;
    for (const auto& e : test::fs::directory_iterator(out))
      if (e.is_directory()) runs.push_back(e.path());
    ASSERT_EQ(runs.size(), 1u);
    csv.push_back(test::readText(runs[0] / "trajectory.csv"));
    summary.push_back(test::readText(runs[0] / "summary.json"));
  }
  ASSERT_FALSE(csv[0].empty());
  EXPECT_TRUE(csv[0] == csv[1]) << "trajectory.csv differs between two runs of " << name;
  const std::string s0 = withoutWallTime(summary[0]), s1 = withoutWallTime(summary[1]);
  EXPECT_TRUE(s0 == s1) << "summary.json differs between two runs of " << name;
  // The field removed is the only one: the rest is the whole contract and more.
  const nlohmann::json j = nlohmann::json::parse(summary[0]);
  EXPECT_TRUE(j.contains("wall_time_s"));
  EXPECT_TRUE(j.contains("steps"));
}

// Every integrator, both arms, obstacles with repulsion and navigation (traps), moving targets,
// torque limits with rescaling, compensation errors and robot overrides.
INSTANTIATE_TEST_SUITE_P(Examples, Determinism,
                         ::testing::Values("02_line_target.yaml", "03_circle_target.yaml",
                                           "05_navigation.yaml", "06_rescaling_torque_limits.yaml",
                                           "09_compensation_uncompensated_friction.yaml",
                                           "13_simulation_settings.yaml", "14_every_key.yaml"),
                         [](const auto& p) {
                           std::string n = p.param.substr(0, p.param.find('.'));
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// Within one process too: running the same scenario twice through the library gives the same
// bytes (no state leaks from one run into the next, e.g. through a static cache).
TEST(Determinism, BackToBackInOneCliCallWithTwoNames) {
  const path dir = test::scratchDir();
  const std::string body = "robot: {model: elbow3}\nstart: [0.42, 0.20, 0.30]\n"
                           "target: [0.40, -0.20, 0.27]\n"
                           "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]\n"
                           "controller:\n  repulsion: {gain: 5000, range: 0.05, damping: 10}\n"
                           "  navigation: {gain: 1.0}\n"
                           "simulation: {integrator: rk4, duration: 5}\n";
  test::writeText(dir / "first.yaml", "name: first\n" + body);
  test::writeText(dir / "second.yaml", "name: second\n" + body);
  const path out = dir / "out";
  const test::CliResult r =
      test::runCli({"run", (dir / "first.yaml").string(), (dir / "second.yaml").string(), "--out",
                    out.string(), "--no-plots", "--quiet"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(test::readText(out / "first" / "trajectory.csv") ==
              test::readText(out / "second" / "trajectory.csv"));
  std::string a = withoutWallTime(test::readText(out / "first" / "summary.json"));
  std::string b = withoutWallTime(test::readText(out / "second" / "summary.json"));
  // Only the scenario name differs.
  const auto strip = [](std::string s, const std::string& name) {
    const std::string key = "\"scenario\": \"" + name + "\"";
    const auto p = s.find(key);
    if (p != std::string::npos) s.erase(p, key.size());
    return s;
  };
  EXPECT_TRUE(strip(a, "first") == strip(b, "second"));
}

}  // namespace
}  // namespace impnav
