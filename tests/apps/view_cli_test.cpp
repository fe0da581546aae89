// `impnav view` (apps/impnav/view.cpp) as a user runs it, and the view that `impnav run` writes
// for every run: a page per folder, exit 2 with the folder and the reason for a bad one, and a
// run that never fails for want of the viewer bundle.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "report/synth.hpp"
#include "support/cli_run.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

testing::CliRun cli(const std::string& env, const std::string& args) {
  return testing::runCli(args, env);
}

fs::path tmpDir(const std::string& name) { return testing::freshDir("view_cli", name); }

TEST(ViewCli, WritesEachFolderAndFailsOnTheBadOne) {
  const fs::path root = tmpDir("folders");
  const fs::path script = root / "viewer.js";
  std::ofstream(script) << "/* the test's viewer */";
  testing::writeSynthRun(root / "a", testing::planarAroundCircle("a"));
  fs::create_directories(root / "no_csv");
  const std::string env = "IMPNAV_VIEWER='" + script.string() + "'";
  testing::CliRun r = cli(env, fmt::format("view '{}' '{}'", (root / "a").string(),
                                  (root / "no_csv").string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no_csv/trajectory.csv: missing"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(root / "a" / "view.html")) << r.output;
  EXPECT_NE(testing::slurp(root / "a" / "view.html").find("/* the test's viewer */"), std::string::npos);

  r = cli(env, fmt::format("view '{}'", (root / "missing").string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("missing: no such run folder"), std::string::npos) << r.output;

  r = cli("IMPNAV_VIEWER='" + (root / "nothing.js").string() + "'",
          fmt::format("view '{}'", (root / "a").string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("nothing.js: the viewer bundle is missing"), std::string::npos)
      << r.output;
}

// `impnav run` writes view.html next to the pictures; without a viewer bundle it warns once and
// the runs are whole.
TEST(ViewCli, RunWritesTheViewOrWarnsOnce) {
  const fs::path root = tmpDir("run");
  const fs::path script = root / "viewer.js";
  std::ofstream(script) << "/* viewer */";
  const std::string a = (fs::path(IMPNAV_SOURCE_DIR) / "scenarios/examples/01_static_target.yaml").string();
  const std::string b = (fs::path(IMPNAV_SOURCE_DIR) / "scenarios/thesis/fig4_2_2.yaml").string();
  testing::CliRun r = cli("IMPNAV_VIEWER='" + script.string() + "'",
                 fmt::format("run --quiet '{}' --out '{}'", b, (root / "with").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(root / "with/fig4_2_2/view.html")) << r.output;

  r = cli("IMPNAV_VIEWER='" + (root / "none.js").string() + "'",
          fmt::format("run --quiet '{}' '{}' --out '{}'", a, b, (root / "without").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  std::size_t warnings = 0;
  for (std::size_t at = 0; (at = r.output.find("no 3-D views", at)) != std::string::npos; ++at)
    ++warnings;
  EXPECT_EQ(warnings, 1u) << r.output;
  EXPECT_TRUE(fs::exists(root / "without/fig4_2_2/summary.json"));
  EXPECT_FALSE(fs::exists(root / "without/fig4_2_2/view.html"));
}

// An arm from a file: `impnav run` writes its view (no warning), `impnav view` refreshes it, and
// the page carries the arm's collision shapes.
TEST(ViewCli, ChainRunsGetTheirViewToo) {
  const fs::path root = tmpDir("chain");
  const fs::path script = root / "viewer.js";
  std::ofstream(script) << "/* viewer */";
  const fs::path scenario = root / "panda_short.yaml";
  std::ofstream(scenario) << "robot: {model: panda}\n"
                             "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                             "target: [0.45, 0.15, 0.40]\n"
                             "simulation: {dt: 0.002, duration: 0.1}\n";
  const std::string env = "IMPNAV_VIEWER='" + script.string() + "'";
  testing::CliRun r = cli(env, fmt::format("run --quiet '{}' --out '{}'", scenario.string(),
                                           (root / "out").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("no 3-D view"), std::string::npos) << r.output;
  const fs::path page = root / "out/panda_short/view.html";
  ASSERT_TRUE(fs::exists(page)) << r.output;
  EXPECT_NE(testing::slurp(page).find("\"link_bodies\":"), std::string::npos);

  fs::remove(page);
  r = cli(env, fmt::format("view '{}'", (root / "out/panda_short").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  // 0.1 s at dt 0.002: 51 rows, a frame every 0.02 s
  EXPECT_NE(r.output.find("view.html: 6 of 51 rows"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(page));
}

}  // namespace
}  // namespace impnav
