// Every input the fuzzers found a bug with (fuzz/regressions/<target>/), and every seed of their
// corpora (fuzz/corpus/<target>/), run through the fuzz targets' properties (fuzz/checks.hpp)
// in the ordinary test suite, so that a fixed bug stays fixed without clang or libFuzzer.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../../fuzz/checks.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& kind, const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(IMPNAV_SOURCE_DIR) / "fuzz" / kind / target;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(FuzzRegression, ScenarioInputs) {
  std::size_t n = 0;
  for (const char* kind : {"regressions", "corpus"}) {
    for (const fs::path& f : inputs(kind, "fuzz_scenario")) {
      EXPECT_EQ(fuzzcheck::checkScenarioInput(bytes(f)), "") << f;
      ++n;
    }
  }
  EXPECT_GT(n, 0u);
}

TEST(FuzzRegression, InspectLineInputs) {
  std::size_t n = 0;
  for (const char* kind : {"regressions", "corpus"}) {
    for (const fs::path& f : inputs(kind, "fuzz_inspect_line")) {
      EXPECT_EQ(fuzzcheck::checkInspectLine(bytes(f)), "") << f;
      ++n;
    }
  }
  EXPECT_GT(n, 0u);
}

// The bugs themselves, spelled out.
TEST(FuzzRegression, TextThatIsNotUtf8IsRefusedAtLoad) {
  // Found by fuzz_scenario: a Latin-1 byte in the description passed the loader, the whole run
  // was simulated, then writing summary.json threw nlohmann's type_error 316 (exit 2 after the
  // run, a message without the file, and the hidden folder left behind).
  const std::string base = "robot: {model: planar2}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n";
  for (const std::string& line : {std::string("description: caf\xe9\n"),
                                  std::string("name: \"caf\xe9\"\n"),
                                  std::string("description: \"\xed\xa0\x80\"\n"),  // surrogate
                                  std::string("description: \"\xc0\xaf\"\n")}) {    // overlong
    try {
      parseScenario(line + base, "latin1.yaml");
      ADD_FAILURE() << "accepted: " << line;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("must be UTF-8 text"), std::string::npos) << e.what();
    }
  }
  // Valid UTF-8 passes and reaches summary.json as it is.
  const AnyScenario sc = parseScenario("description: caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\xa4\x96\n" +
                                       base, "utf8.yaml");
  EXPECT_EQ(std::get<Scenario<2>>(sc).description, "caf\xc3\xa9 \xe2\x9c\x93 \xf0\x9f\xa4\x96");
}

TEST(FuzzRegression, MessagesNeverEchoControlBytes) {
  // yaml-cpp quotes the offending byte of a bad escape as it is; keys are echoed as written.
  for (const std::string& text : {std::string("name: \"\\\x0b\"\n"),
                                  std::string("\x1b[31m: 1\nrobot: {model: planar2}\n")}) {
    try {
      parseScenario(text, "ctl.yaml");
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      for (char c : std::string(e.what())) EXPECT_GE(static_cast<unsigned char>(c), 32) << e.what();
    }
  }
}

TEST(FuzzRegression, ObstacleFarBeyondTheWorkspaceIsRefused) {
  // Found by fuzz_scenario: an obstacle centre of 8.9e163 m is finite, but its squared distance
  // from the tool overflows, so the sensor reported an infinite clearance and trajectory.csv got
  // "inf". Coordinates and radii are now bounded (1 km) at load.
  const std::string base = "robot: {model: planar2}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n";
  for (const std::string& obstacle : {std::string("{center: [0.3, 8.9e163], radius: 0.05}"),
                                      std::string("{center: [-1000.5, 0], radius: 0.05}"),
                                      std::string("{center: [5, 5], radius: 1.0e4}")}) {
    try {
      parseScenario(base + "obstacles:\n  - " + obstacle + "\n", "far.yaml");
      ADD_FAILURE() << "accepted: " << obstacle;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("obstacles[0]."), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("1000 m"), std::string::npos) << e.what();
    }
  }
  // A far but sane one (a wall 100 m away, 99 m in radius) still loads.
  EXPECT_NO_THROW(parseScenario(base + "obstacles:\n  - {center: [100, 0], radius: 99}\n", "ok.yaml"));
}

}  // namespace
}  // namespace impnav
