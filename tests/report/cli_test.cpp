// `impnav plot` and `impnav figures` (apps/impnav/plot.cpp, figures.cpp) as a user runs them:
// the pictures appear, bad input exits 2 with one line naming the file, and `figures
// --report-only` rewrites the report from existing runs.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "report/synth.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

// Runs the CLI with a shell-quoted argument string (the test's own fixed arguments).
Result cli(const std::string& args) {
  const std::string command = std::string("'") + IMPNAV_CLI_PATH + "' " + args + " 2>&1";
  Result r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t got = 0;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, got);
  const int w = pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

fs::path tmpDir(const std::string& name) {
  const fs::path d = fs::path(IMPNAV_TEST_TMP) / "report_cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(PlotCli, DrawsEachRunAndAnOverlay) {
  const fs::path root = tmpDir("plot");
  testing::SynthRun a;
  a.name = "a";
  const testing::SynthRun b = testing::planarAroundCircle("b");
  testing::writeSynthRun(root / "a", a);
  testing::writeSynthRun(root / "b", b);
  const Result r = cli(fmt::format("plot '{}' '{}' --overlay '{}' --label first --label second "
                                   "--title 'A and B'", (root / "a").string(),
                                   (root / "b").string(), (root / "ab").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  for (const char* f : {"a/path.png", "a/time.svg", "b/plot.gp", "ab_path.png", "ab_torques.svg",
                        "ab.gp"})
    EXPECT_TRUE(fs::exists(root / f)) << f;
}

TEST(PlotCli, BadInputExitsTwoAndNamesTheFile) {
  const fs::path root = tmpDir("bad");
  testing::SynthRun a;
  testing::writeSynthRun(root / "good", a);
  fs::create_directories(root / "empty");
  const Result r = cli(fmt::format("plot '{}' '{}'", (root / "empty").string(),
                                   (root / "good").string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((root / "empty" / "trajectory.csv").string() + ": no such file"),
            std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(root / "good" / "path.png")) << "the good folder is still drawn";
  EXPECT_EQ(cli(fmt::format("plot '{}' --label x", (root / "good").string())).status, 2);
  EXPECT_EQ(cli(fmt::format("plot '{}' --no-png --no-svg", (root / "good").string())).status, 2);
}

TEST(FiguresCli, ReportOnlyRewritesTheReportFromExistingRuns) {
  const fs::path root = tmpDir("figures");
  testing::SynthRun a;
  a.name = "line";
  testing::writeSynthRun(root / "out" / "runs" / "line", a);
  std::ofstream(root / "figures.yaml") << R"yaml(
figures:
  - {id: one, figures: "3.1.1", title: t, claim: c, runs: [line],
     checks: [{metric: reached, op: "==", value: true}]}
  - {id: two, figures: "3.1.3", title: t, claim: c, runs: [ghost],
     checks: [{metric: reached, op: "==", value: true}]}
)yaml";
  const Result r = cli(fmt::format("figures --report-only --manifest '{}' --out '{}'",
                                   (root / "figures.yaml").string(), (root / "out").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 2 figures reproduced; open the report: file://"),
            std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(root / "out" / "index.html"));
  EXPECT_TRUE(fs::exists(root / "out" / "runs" / "line" / "path.png"));

  // Running it needs every scenario file: a missing one is bad input, and nothing runs.
  const Result missing = cli(fmt::format("figures --manifest '{}' --out '{}'",
                                         (root / "figures.yaml").string(),
                                         (root / "out2").string()));
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("line.yaml"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(root / "out2"));
  EXPECT_EQ(cli(fmt::format("figures --report-only --manifest '{}' --out '{}' --only nope",
                            (root / "figures.yaml").string(), (root / "out").string())).status, 2);

  // A check on a field summary.json does not have is a manifest error: exit 2, on the page too.
  std::ofstream(root / "typo.yaml") << R"yaml(
figures:
  - {id: one, figures: "3.1.1", title: t, claim: c, runs: [line],
     checks: [{metric: reachd, op: "==", value: true}]}
)yaml";
  const Result typo = cli(fmt::format("figures --report-only --manifest '{}' --out '{}'",
                                      (root / "typo.yaml").string(), (root / "out").string()));
  EXPECT_EQ(typo.status, 2) << typo.output;
  EXPECT_NE(typo.output.find("'reachd' is not a field"), std::string::npos) << typo.output;
}

}  // namespace
}  // namespace impnav
