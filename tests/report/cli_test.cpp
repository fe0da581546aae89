// `impnav plot` and `impnav figures` (apps/impnav/plot.cpp, figures.cpp) as a user runs them:
// the pictures appear, bad input exits 2 with one line naming the file, and `figures
// --report-only` rewrites the report from existing runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "report/synth.hpp"
#include "support/cli_run.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

using testing::runCli;

fs::path tmpDir(const std::string& name) { return testing::freshDir("report_cli", name); }

TEST(PlotCli, DrawsEachRunAndAnOverlay) {
  const fs::path root = tmpDir("plot");
  testing::SynthRun a;
  a.name = "a";
  const testing::SynthRun b = testing::planarAroundCircle("b");
  testing::writeSynthRun(root / "a", a);
  testing::writeSynthRun(root / "b", b);
  const testing::CliRun r = runCli(fmt::format("plot '{}' '{}' --overlay '{}' --label first --label second "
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
  const testing::CliRun r = runCli(fmt::format("plot '{}' '{}'", (root / "empty").string(),
                                   (root / "good").string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((root / "empty" / "trajectory.csv").string() + ": no such file"),
            std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(root / "good" / "path.png")) << "the good folder is still drawn";
  EXPECT_EQ(runCli(fmt::format("plot '{}' --label x", (root / "good").string())).status, 2);
  EXPECT_EQ(runCli(fmt::format("plot '{}' --no-png --no-svg", (root / "good").string())).status, 2);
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
  const testing::CliRun r = runCli(fmt::format("figures --report-only --manifest '{}' --out '{}'",
                                   (root / "figures.yaml").string(), (root / "out").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 2 figures reproduced; open the report: file://"),
            std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(root / "out" / "index.html"));
  EXPECT_TRUE(fs::exists(root / "out" / "runs" / "line" / "path.png"));

  // Running it needs every scenario file: a missing one is bad input, and nothing runs.
  const testing::CliRun missing = runCli(fmt::format("figures --manifest '{}' --out '{}'",
                                         (root / "figures.yaml").string(),
                                         (root / "out2").string()));
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("line.yaml"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(root / "out2"));
  EXPECT_EQ(runCli(fmt::format("figures --report-only --manifest '{}' --out '{}' --only nope",
                            (root / "figures.yaml").string(), (root / "out").string())).status, 2);

  // A check on a field summary.json does not have is a manifest error: exit 2, on the page too.
  std::ofstream(root / "typo.yaml") << R"yaml(
figures:
  - {id: one, figures: "3.1.1", title: t, claim: c, runs: [line],
     checks: [{metric: reachd, op: "==", value: true}]}
)yaml";
  const testing::CliRun typo = runCli(fmt::format("figures --report-only --manifest '{}' --out '{}'",
                                      (root / "typo.yaml").string(), (root / "out").string()));
  EXPECT_EQ(typo.status, 2) << typo.output;
  EXPECT_NE(typo.output.find("'reachd' is not a field"), std::string::npos) << typo.output;
}

}  // namespace
}  // namespace impnav
