// Shared pieces of the sweep tests (tests/sweep/*_test.cpp): small SPECs, a CSV reader, the
// check of a SPEC error, the CLI.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sweep/sweep.hpp"

namespace impnav::test {

// elbow3 among random spheres, two controllers, a random gain: every feature that draws numbers.
inline constexpr const char* kSmall = R"(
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

// The bundled Panda (an arm from a file): a grid of gains, random target points, a pose variant
// (target.orientation added by key path) and a start out of reach (invalid runs). Short runs.
inline constexpr const char* kPanda = R"(
name: panda
seed: 3
base:
  robot: {model: panda}
  start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}
  target: {position: [0.45, 0.15, 0.40]}
  controller: {stiffness: 9.0, damping: 6.0}
  simulation: {dt: 0.004, duration: 0.3}
grid:
  start: [{joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}, [2.0, 0.0, 0.5]]
  controller.stiffness: [9, 25]
random:
  samples: 2
  target.position: {uniform: [[0.40, 0.05, 0.35], [0.50, 0.20, 0.45]]}
variants:
  - name: point
  - name: pose
    target.orientation: {rpy: [3.14159265358979, 0, 0.4]}
    controller.orientation: {stiffness: 9.0, damping: 6.0}
)";

inline std::string csvOf(const std::string& spec, int threads,
                         std::optional<std::uint64_t> seed = {}) {
  SweepOptions o;
  o.threads = threads;
  o.seed = seed;
  const Sweep s = Sweep::parse(spec, "small.yaml", o);
  return s.runsCsv(s.run());
}

inline std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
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

inline std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// A bad SPEC is an impnav::Error naming the file and the key.
inline void expectSpecError(const std::string& spec, const std::vector<std::string>& parts) {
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

inline constexpr const char* kBase = R"(
base:
  robot: {model: elbow3}
  start: [0.42, 0.20, 0.30]
  target: [0.40, -0.20, 0.27]
  simulation: {duration: 0.5}
)";

inline int runCli(const std::string& args) {
  const int rc = std::system((std::string(IMPNAV_CLI_PATH) + " " + args).c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace impnav::test
