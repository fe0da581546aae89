// `impnav run` and the user's data (issue 18; docs/robustness.md, "Never deleting a user's
// data"). Each test is named after the defect it fixes: DIR/<name> is replaced only when it is an
// earlier impnav run; a user's folder or file there, or the scenario file being run, survives.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "apps/hardening_support.hpp"

namespace impnav {
namespace {

using test::CliResult;
using test::fs::path;

const std::string kScene = "robot: {model: planar2}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n"
                           "simulation: {duration: 0.2}\n";

std::string scene(const std::string& name) { return "name: " + name + "\n" + kScene; }

CliResult run(const std::vector<std::string>& files, const path& out, const path& io,
              const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"run"};
  args.insert(args.end(), files.begin(), files.end());
  args.insert(args.end(), {"--out", out.string(), "--no-plots", "--quiet"});
  args.insert(args.end(), extra.begin(), extra.end());
  return test::runCli(args, io);
}

// One line, "impnav: error: PATH: ...", with the given fragment.
void expectRefusal(const CliResult& r, const path& target, const std::string& fragment) {
  EXPECT_EQ(r.status, 2) << r.err;
  const std::vector<std::string> lines = test::lines(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("impnav: error: " + target.string() + ": ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(fragment), std::string::npos) << lines[0];
}

// Nothing but `keep` under `out` (no run folder, no hidden temporary one).
void expectOnly(const path& out, const std::vector<std::string>& keep) {
  std::vector<std::string> names;
  for (const auto& e : test::fs::directory_iterator(out)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  std::vector<std::string> want = keep;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(names, want);
}

// Item 1: `impnav run` deleted a user's folder mydata/ (with notes.txt) of the scenario's name.
TEST(RunDataSafety, UserFolderOfTheNameIsNotDeleted) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "s.yaml", scene("mydata"));
  test::writeText(out / "mydata" / "notes.txt", "my notes\n");
  const CliResult r = run({(dir / "s.yaml").string()}, out, dir);
  expectRefusal(r, out / "mydata", "not an earlier impnav run");
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(test::readText(out / "mydata" / "notes.txt"), "my notes\n");
  EXPECT_EQ(test::filesUnder(out / "mydata"), std::vector<std::string>{"notes.txt"});
  expectOnly(out, {"mydata"});
}

// Item 1: a notes.txt the user put into an earlier run's folder was deleted with the old run.
TEST(RunDataSafety, UserFileInsideAnEarlierRunIsNotDeleted) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "s.yaml", scene("r"));
  ASSERT_EQ(run({(dir / "s.yaml").string()}, out, dir).status, 0);
  test::writeText(out / "r" / "notes.txt", "mine\n");
  const std::string csv = test::readText(out / "r" / "trajectory.csv");
  const CliResult r = run({(dir / "s.yaml").string()}, out, dir);
  expectRefusal(r, out / "r", "also holds notes.txt that impnav did not write");
  EXPECT_EQ(test::readText(out / "r" / "notes.txt"), "mine\n");
  EXPECT_EQ(test::readText(out / "r" / "trajectory.csv"), csv);
  expectOnly(out, {"r"});
}

// Item 1: an ordinary file named like the scenario was replaced by the run's folder.
TEST(RunDataSafety, OrdinaryFileOfTheNameIsNotReplaced) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "s.yaml", scene("report"));
  test::writeText(out / "report", "a file\n");
  const CliResult r = run({(dir / "s.yaml").string()}, out, dir);
  expectRefusal(r, out / "report", "exists and is a file");
  EXPECT_EQ(test::readText(out / "report"), "a file\n");
  expectOnly(out, {"report"});
}

// Item 1: `impnav run d/myscen/myscen.yaml --out d` deleted the scenario file itself. Refused
// even with --force, and nothing is run.
TEST(RunDataSafety, ScenarioFileInsideTheTargetFolderIsNeverDeleted) {
  const path dir = test::scratchDir(), d = dir / "d";
  const path file = d / "myscen" / "myscen.yaml";
  test::writeText(file, kScene);
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{}, std::vector<std::string>{"--force"}}) {
    const CliResult r = run({file.string()}, d, dir, extra);
    expectRefusal(r, d / "myscen", "impnav never deletes its input");
    EXPECT_EQ(test::readText(file), kScene);
    expectOnly(d, {"myscen"});
  }
}

// Item 1, the same through the name: `name: s.yaml` would make DIR/<name> the scenario file.
TEST(RunDataSafety, ScenarioFileNamedAsTheRunIsNeverDeleted) {
  const path dir = test::scratchDir();
  test::writeText(dir / "s.yaml", scene("s.yaml"));
  const CliResult r = run({(dir / "s.yaml").string()}, dir, dir, {"--force"});
  expectRefusal(r, dir / "s.yaml", "impnav never deletes its input");
  EXPECT_EQ(test::readText(dir / "s.yaml"), scene("s.yaml"));
}

// Item 1: a refusal for one scenario writes nothing for any (every DIR/<name> is checked first).
TEST(RunDataSafety, OneRefusedFolderWritesNothingForTheOthers) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "a.yaml", scene("a"));
  test::writeText(dir / "b.yaml", scene("b"));
  test::writeText(out / "b" / "keep.txt", "x");
  const CliResult r = run({(dir / "a.yaml").string(), (dir / "b.yaml").string()}, out, dir);
  expectRefusal(r, out / "b", "not an earlier impnav run");
  expectOnly(out, {"b"});
}

// An earlier impnav run is recognised by its marker and replaced; the marker lists the files.
TEST(RunDataSafety, EarlierImpnavRunIsReplaced) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "s.yaml", scene("r"));
  ASSERT_EQ(run({(dir / "s.yaml").string()}, out, dir).status, 0);
  const std::string marker = test::readText(out / "r" / ".impnav-run");
  EXPECT_NE(marker.find("\ntrajectory.csv\n"), std::string::npos) << marker;
  EXPECT_NE(marker.find("\nsummary.json\n"), std::string::npos) << marker;
  test::writeText(dir / "s.yaml", scene("r") + "success: {tolerance: 0.5}\n");
  const CliResult second = run({(dir / "s.yaml").string()}, out, dir);
  EXPECT_EQ(second.status, 0) << second.err;
  EXPECT_NE(test::readText(out / "r" / "summary.json").find("\"tolerance\": 0.5"),
            std::string::npos);
  expectOnly(out, {"r"});
}

// A run folder of an older impnav (no marker: trajectory.csv and a summary.json naming this
// scenario, and pictures) is replaced; one whose summary.json names another scenario is not.
TEST(RunDataSafety, OlderImpnavRunWithoutMarkerIsReplaced) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "s.yaml", scene("r"));
  ASSERT_EQ(run({(dir / "s.yaml").string()}, out, dir).status, 0);
  test::fs::remove(out / "r" / ".impnav-run");
  test::writeText(out / "r" / "path.svg", "<svg/>");
  const CliResult r = run({(dir / "s.yaml").string()}, out, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(test::fs::exists(out / "r" / ".impnav-run"));
  EXPECT_FALSE(test::fs::exists(out / "r" / "path.svg"));

  test::fs::remove(out / "r" / ".impnav-run");
  const std::string other = test::readText(out / "r" / "summary.json");
  std::string renamed = other;
  renamed.replace(renamed.find("\"scenario\": \"r\""), 15, "\"scenario\": \"x\"");
  test::writeText(out / "r" / "summary.json", renamed);
  expectRefusal(run({(dir / "s.yaml").string()}, out, dir), out / "r", "no .impnav-run marker");
}

// --force replaces a folder that is not an impnav run (the user asked for it).
TEST(RunDataSafety, ForceReplacesAUserFolder) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "s.yaml", scene("mydata"));
  test::writeText(out / "mydata" / "notes.txt", "x");
  const CliResult r = run({(dir / "s.yaml").string()}, out, dir, {"--force"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(test::fs::exists(out / "mydata" / "notes.txt"));
  EXPECT_TRUE(test::fs::exists(out / "mydata" / "trajectory.csv"));
}

// Item 9's other side: a 200-byte name (100 x e-acute) is accepted and runs (its hidden
// temporary folder name stays within the file system's 255 bytes).
TEST(RunDataSafety, NameOf200BytesRuns) {
  const path dir = test::scratchDir(), out = dir / "out";
  std::string name;
  for (int i = 0; i < 100; ++i) name += "\xc3\xa9";
  test::writeText(dir / "s.yaml", scene(name));
  const CliResult r = run({(dir / "s.yaml").string()}, out, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(test::fs::exists(out / name / "summary.json"));
}

// Item 10: torque limits below what holds the arm up ran to "done" with no word. Now a warning
// at load naming the joint, the torque it needs and its limit, and a console line that says the
// run did not reach and that joints rested on their stops; exit 0 (the run is valid).
TEST(RunConsole, WeakTorqueLimitsWarnAndTheLineSaysNotReached) {
  const path dir = test::scratchDir(), out = dir / "out";
  test::writeText(dir / "weak.yaml", "robot: {model: elbow3, torque_limits: [2, 8, 3]}\n"
                                     "start: [0.45, 0.20, 0.25]\ntarget: [0.30, 0.20, 0.30]\n"
                                     "simulation: {duration: 5}\n");
  const CliResult r = test::runCli(
      {"run", (dir / "weak.yaml").string(), "--out", out.string(), "--no-plots"}, dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("impnav: weak: warning: robot.torque_limits cannot hold the start pose "
                       "against gravity (joint 2 needs "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("its limit is 8 N m"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("weak: done, did NOT reach the target (final error "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("joints on their stops in "), std::string::npos) << r.err;

  // A scenario that reaches says so, with no warning.
  test::writeText(dir / "fine.yaml", "name: fine\nrobot: {model: planar2}\nstart: [0.45, 0.10]\n"
                                     "target: [0.20, 0.35]\nsimulation: {duration: 10}\n");
  const CliResult f = test::runCli(
      {"run", (dir / "fine.yaml").string(), "--out", out.string(), "--no-plots"}, dir);
  EXPECT_EQ(f.status, 0) << f.err;
  EXPECT_EQ(f.err.find("warning"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("fine: done, reached the target at t = "), std::string::npos) << f.err;
  EXPECT_EQ(f.err.find("stops"), std::string::npos) << f.err;
}

}  // namespace
}  // namespace impnav
