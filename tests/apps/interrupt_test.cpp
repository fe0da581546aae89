// No silent data loss (docs/robustness.md): a run killed with SIGKILL at any moment leaves no
// file under a final name that is not complete. Outputs go to a hidden temporary folder that
// replaces DIR/<name> only at the end (io/run.hpp), so after a kill DIR holds either the earlier
// complete run of that name, untouched, or the new complete one; never a mix, never a truncated
// trajectory.csv or summary.json, and nothing else but hidden temporary names.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "apps/hardening_support.hpp"

namespace impnav {
namespace {

using test::fs::path;

const std::string kBody = "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
                          "target: [0.50, -0.10, 0.25]\n"
                          "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]\n"
                          "controller: {repulsion: {gain: 5000, range: 0.05, damping: 10}}\n";

// A run of 40000 s at dt = 1 ms: 4e7 steps, about 5 s of CPU even at 0.13 µs per step (release;
// far more under the sanitizers), so far longer than the 0.5 s the tests wait.
std::string longScenario(const std::string& name) {
  return "name: " + name + "\n" + kBody +
         "simulation: {dt: 0.001, duration: 40000, record_every: 10000}\n";
}

std::string shortScenario(const std::string& name) {
  return "name: " + name + "\n" + kBody + "simulation: {dt: 0.001, duration: 1}\n";
}

// Starts `impnav run`, waits `delay`, checks it is still running, kills it with SIGKILL.
void startAndKill(const path& file, const path& out, const path& io, double delay_s) {
  const test::Child c = test::startCli({"run", file.string(), "--out", out.string(),
                                        "--no-plots", "--quiet"}, io);
  std::this_thread::sleep_for(std::chrono::duration<double>(delay_s));
  int ws = 0;
  ASSERT_EQ(::waitpid(c.pid, &ws, WNOHANG), 0) << "the run ended before it was killed";
  ASSERT_EQ(::kill(c.pid, SIGKILL), 0);
  ASSERT_EQ(::waitpid(c.pid, &ws, 0), c.pid);
  ASSERT_TRUE(WIFSIGNALED(ws));
  EXPECT_EQ(WTERMSIG(ws), SIGKILL);
}

// Every entry of `out` (recursively) other than those under `keep` is hidden (starts with '.').
void expectOnlyHiddenBesides(const path& out, const path& keep = {}) {
  if (!test::fs::exists(out)) return;
  for (auto it = test::fs::recursive_directory_iterator(out);
       it != test::fs::recursive_directory_iterator(); ++it) {
    const path p = it->path();
    if (!keep.empty() && (p == keep || p.parent_path() == keep)) continue;
    const std::string name = p.filename().string();
    EXPECT_EQ(name.front(), '.') << "a non-hidden entry after a kill: " << p;
    EXPECT_NE(name, "trajectory.csv") << p;
    EXPECT_NE(name, "summary.json") << p;
    if (it->is_directory() && name.front() == '.') it.disable_recursion_pending();
  }
}

TEST(Interrupt, KilledLongRunLeavesNoFinalFile) {
  const path dir = test::scratchDir();
  const path file = dir / "long.yaml", out = dir / "out";
  test::writeText(file, longScenario("long"));
  startAndKill(file, out, dir, 0.5);
  EXPECT_FALSE(test::fs::exists(out / "long")) << "a run folder under its final name";
  for (const std::string& f : test::filesUnder(out)) {
    const path p(f);
    EXPECT_NE(p.filename(), "trajectory.csv") << f;
    EXPECT_NE(p.filename(), "summary.json") << f;
  }
  expectOnlyHiddenBesides(out);
}

TEST(Interrupt, KilledRunDoesNotTouchTheEarlierRunOfTheSameName) {
  const path dir = test::scratchDir();
  const path out = dir / "out";
  test::writeText(dir / "first.yaml", shortScenario("same"));
  const test::CliResult first =
      test::runCli({"run", (dir / "first.yaml").string(), "--out", out.string(), "--no-plots",
                    "--quiet"}, dir);
  ASSERT_EQ(first.status, 0) << first.err;
  const std::vector<std::string> files_before = test::filesUnder(out / "same");
  const std::string csv = test::readText(out / "same" / "trajectory.csv");
  const std::string summary = test::readText(out / "same" / "summary.json");
  ASSERT_FALSE(csv.empty());
  ASSERT_FALSE(summary.empty());

  test::writeText(dir / "second.yaml", longScenario("same"));
  startAndKill(dir / "second.yaml", out, dir, 0.5);
  EXPECT_EQ(test::filesUnder(out / "same"), files_before);
  EXPECT_TRUE(test::readText(out / "same" / "trajectory.csv") == csv) << "half-replaced";
  EXPECT_TRUE(test::readText(out / "same" / "summary.json") == summary) << "half-replaced";
  expectOnlyHiddenBesides(out, out / "same");
}

// Kills at many moments spread over a whole run, including while its files are written and moved
// into place over an earlier complete run of the same name. Runs are deterministic, so the
// folder under the final name must be, file for file and byte for byte, either the earlier run or
// the complete new one (summary.json compared without wall_time_s); and when it is missing (killed
// between the two renames), the earlier run is still whole under a hidden name.
TEST(Interrupt, KilledAtAnyMomentLeavesOldOrCompleteNeverPartial) {
  const path dir = test::scratchDir();
  const path file = dir / "mid.yaml", ref_out = dir / "ref", early_out = dir / "early";
  const auto dropWall = [](const std::string& s) {
    std::string out;
    for (const std::string& l : test::lines(s))
      if (l.find("\"wall_time_s\":") == std::string::npos) out += l + "\n";
    return out;
  };
  // The earlier run: 1 s of the same scene.
  test::writeText(dir / "early.yaml", shortScenario("mid"));
  const test::CliResult early = test::runCli(
      {"run", (dir / "early.yaml").string(), "--out", early_out.string(), "--no-plots",
       "--quiet"}, dir);
  ASSERT_EQ(early.status, 0) << early.err;
  const std::string early_csv = test::readText(early_out / "mid" / "trajectory.csv");
  const std::string early_summary = dropWall(test::readText(early_out / "mid" / "summary.json"));
  // The new run: 20 s at 1 ms, every step recorded, a trajectory.csv of several MB, so that
  // writing it takes a measurable share of the run.
  test::writeText(file, "name: mid\n" + kBody + "simulation: {dt: 0.001, duration: 20}\n");
  const auto t0 = std::chrono::steady_clock::now();
  const test::CliResult ref = test::runCli(
      {"run", file.string(), "--out", ref_out.string(), "--no-plots", "--quiet"}, dir);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(ref.status, 0) << ref.err;
  const std::string ref_csv = test::readText(ref_out / "mid" / "trajectory.csv");
  const std::string ref_summary = dropWall(test::readText(ref_out / "mid" / "summary.json"));
  ASSERT_NE(early_csv, ref_csv);

  int killed = 0, completed = 0;
  for (int i = 0; i < 8; ++i) {
    const path out = dir / ("kill" + std::to_string(i));
    test::fs::create_directories(out);
    test::fs::copy(early_out / "mid", out / "mid", test::fs::copy_options::recursive);
    // From half the run's time to just past its end, where the files are written.
    const double delay = total * (0.5 + 0.6 * i / 7.0);
    const test::Child c = test::startCli({"run", file.string(), "--out", out.string(),
                                          "--no-plots", "--quiet"}, dir);
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    int ws = 0;
    if (::waitpid(c.pid, &ws, WNOHANG) == 0) {
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, &ws, 0);
      ++killed;
    } else {
      ++completed;
    }
    const path run = out / "mid";
    if (test::fs::exists(run)) {
      const std::string csv = test::readText(run / "trajectory.csv");
      const std::string summary = dropWall(test::readText(run / "summary.json"));
      const bool is_early = csv == early_csv && summary == early_summary;
      const bool is_new = csv == ref_csv && summary == ref_summary;
      EXPECT_TRUE(is_early || is_new) << "kill " << i << ": " << run << " is neither the earlier "
                                      << "run nor the complete new one";
      EXPECT_EQ(test::filesUnder(run).size(), 3u);  // trajectory.csv, summary.json, .impnav-run
      expectOnlyHiddenBesides(out, run);
    } else {
      // Between the two renames: the earlier run whole under its hidden name.
      bool kept = false;
      for (const auto& e : test::fs::directory_iterator(out))
        if (e.path().filename().string().rfind(".mid.old-", 0) == 0)
          kept = test::readText(e.path() / "trajectory.csv") == early_csv;
      EXPECT_TRUE(kept) << "kill " << i << ": the earlier run is lost";
      expectOnlyHiddenBesides(out);
    }
  }
  EXPECT_GT(killed, 0);
  RecordProperty("killed", killed);
  RecordProperty("completed", completed);
}

// Issue 18, item 4: Ctrl-C printed nothing and left the hidden `.NAME.tmp-PID/` behind. Now a
// word on stderr, the temporary folder removed, exit status 130; for SIGTERM too.
TEST(Interrupt, CtrlCSaysSoRemovesTheTemporaryFolderAndExits130) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const path dir = test::scratchDir() / std::to_string(sig);
    const path file = dir / "long.yaml", out = dir / "out";
    test::writeText(file, longScenario("long"));
    const test::Child c = test::startCli({"run", file.string(), "--out", out.string(),
                                          "--no-plots", "--quiet"}, dir);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    int ws = 0;
    ASSERT_EQ(::waitpid(c.pid, &ws, WNOHANG), 0) << "the run ended before the signal";
    ASSERT_EQ(::kill(c.pid, sig), 0);
    const test::CliResult r = test::waitCli(c, 30.0);
    EXPECT_EQ(r.status, 130) << r.err;
    EXPECT_EQ(r.signal, 0);
    const std::string want = sig == SIGINT ? "impnav: interrupted (SIGINT): the run of 'long' stopped"
                                           : "impnav: interrupted (SIGTERM): the run of 'long' stopped";
    EXPECT_NE(r.err.find(want), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("removed its temporary folder"), std::string::npos) << r.err;
    ASSERT_TRUE(test::fs::exists(out));
    EXPECT_TRUE(test::fs::is_empty(out)) << "left behind: " << test::filesUnder(out).size()
                                         << " files";
  }
}

// Item 4: the runs finished before the interrupt are kept, and the message says which.
TEST(Interrupt, CtrlCKeepsTheRunsFinishedBeforeIt) {
  const path dir = test::scratchDir();
  const path out = dir / "out";
  test::writeText(dir / "a.yaml", shortScenario("a"));
  test::writeText(dir / "b.yaml", longScenario("b"));
  const test::Child c = test::startCli({"run", (dir / "a.yaml").string(), (dir / "b.yaml").string(),
                                        "--out", out.string(), "--no-plots", "--quiet"}, dir);
  // Wait until the first run is in place, then a little more.
  for (int i = 0; i < 600 && !test::fs::exists(out / "a" / "summary.json"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  const test::CliResult r = test::waitCli(c, 30.0);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("finished runs kept: " + (out / "a").string()), std::string::npos) << r.err;
  EXPECT_TRUE(test::fs::exists(out / "a" / "trajectory.csv"));
  EXPECT_FALSE(test::fs::exists(out / "b"));
  expectOnlyHiddenBesides(out, out / "a");
  for (const auto& e : test::fs::directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().rfind(".b.", 0), std::string::npos) << e.path();
}

// A pid that no process has now: a child that has already exited and been reaped.
pid_t deadPid() {
  const pid_t p = ::fork();
  if (p == 0) ::_exit(0);
  int ws = 0;
  ::waitpid(p, &ws, 0);
  return p;
}

// Item 4: `.NAME.tmp-PID/` folders of processes that no longer run were never removed. A later
// run removes them, restores an earlier run a killed process had moved aside (`.NAME.old-PID`
// with no NAME), and leaves alone those of live processes and folders holding foreign files.
TEST(Interrupt, LaterRunsRemoveTemporaryFoldersOfDeadProcesses) {
  const path dir = test::scratchDir();
  const path out = dir / "out";
  const std::string dead = std::to_string(deadPid()), alive = std::to_string(::getpid());
  test::writeText(out / (".x.tmp-" + dead) / "trajectory.csv", "t,x\n0,1\n");
  test::writeText(out / (".x.tmp-" + dead) / ".summary.json.tmp-7", "{");
  test::writeText(out / (".y.tmp-" + alive) / "trajectory.csv", "t\n");
  test::writeText(out / (".u.tmp-" + dead) / "mine.txt", "not impnav's\n");
  test::writeText(out / (".z.old-" + dead) / "trajectory.csv", "t\n");
  test::writeText(out / (".z.old-" + dead) / "summary.json", "{}\n");
  test::writeText(dir / "s.yaml", shortScenario("s"));
  const test::CliResult r = test::runCli(
      {"run", (dir / "s.yaml").string(), "--out", out.string(), "--no-plots", "--quiet"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(test::fs::exists(out / (".x.tmp-" + dead)));
  EXPECT_NE(r.err.find("removed " + (out / (".x.tmp-" + dead)).string()), std::string::npos) << r.err;
  EXPECT_TRUE(test::fs::exists(out / (".y.tmp-" + alive) / "trajectory.csv"));
  EXPECT_TRUE(test::fs::exists(out / (".u.tmp-" + dead) / "mine.txt"));
  EXPECT_FALSE(test::fs::exists(out / (".z.old-" + dead)));
  EXPECT_EQ(test::readText(out / "z" / "summary.json"), "{}\n");
  EXPECT_NE(r.err.find("restored " + (out / "z").string()), std::string::npos) << r.err;
}

// Item 4 with SIGKILL (nothing can tidy up then): the next run into the same folder removes what
// the killed one left.
TEST(Interrupt, WhatAKilledRunLeftIsRemovedByTheNextRun) {
  const path dir = test::scratchDir();
  const path file = dir / "long.yaml", out = dir / "out";
  test::writeText(file, longScenario("long"));
  startAndKill(file, out, dir, 0.5);
  ASSERT_FALSE(test::fs::is_empty(out)) << "the kill left nothing to tidy (test premise)";
  test::writeText(dir / "s.yaml", shortScenario("s"));
  const test::CliResult r = test::runCli(
      {"run", (dir / "s.yaml").string(), "--out", out.string(), "--no-plots", "--quiet"}, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> left;
  for (const auto& e : test::fs::directory_iterator(out)) left.push_back(e.path().filename());
  EXPECT_EQ(left, std::vector<std::string>{"s"});
}

}  // namespace
}  // namespace impnav
