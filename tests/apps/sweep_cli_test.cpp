// `impnav sweep` (apps/impnav/sweep.cpp).
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "apps/hardening_support.hpp"
#include "support/sanitized.hpp"
#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

TEST(Sweep, CommandWritesTheOutputsOrNothingOnABadSpec) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_cli-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml") << kSmall;
  std::ofstream(dir / "bad.yaml") << std::string(kBase) << "grid: {controller.stifness: [1]}\n";
  const std::string quiet = " --quiet 2>" + (dir / "stderr.txt").string();
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "a").string() +
                   " --threads 1" + quiet), 0);
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "b").string() +
                   " --threads 2" + quiet), 0);
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "b" / "runs.csv"));
  EXPECT_EQ(slurp(dir / "a" / "scenes.json"), slurp(dir / "b" / "scenes.json"));
  EXPECT_FALSE(fs::exists(dir / "a" / "runs"));
  const nlohmann::json a = nlohmann::json::parse(slurp(dir / "b" / "aggregate.json"));
  EXPECT_EQ(a["runs"], 20);
  EXPECT_EQ(a["threads"], 2);
  EXPECT_EQ(a["seed"], 11);
  // --seed overrides the SPEC's.
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "c").string() +
                   " --seed 12" + quiet), 0);
  EXPECT_NE(slurp(dir / "a" / "runs.csv"), slurp(dir / "c" / "runs.csv"));

  // --keep-runs: every run's folder too, and the same runs.csv.
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "k").string() +
                   " --keep-runs" + quiet), 0);
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "k" / "runs.csv"));
  const nlohmann::json kept =
      nlohmann::json::parse(slurp(dir / "k" / "runs" / "run000013-navigation" / "summary.json"));
  EXPECT_EQ(kept["scenario"], "run000013-navigation");
  EXPECT_TRUE(fs::exists(dir / "k" / "runs" / "run000000-repulsion" / "trajectory.csv"));

  EXPECT_EQ(runCli("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "d").string() +
                   quiet), 2);
  EXPECT_FALSE(fs::exists(dir / "d"));
  EXPECT_NE(slurp(dir / "stderr.txt").find("grid.controller.stifness"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Issue 18: the sweep's defects, each test named after it.

const std::string kPlanarBase = "base:\n  robot: {model: planar2}\n  start: [0.25, 0.04]\n"
                                "  target: [0.45, 0.10]\n  simulation: {duration: 0.02}\n";

// Issue 18.3: `base:` naming a special file hung (/dev/zero grew, a FIFO blocked), a folder gave
// "basic_filebuf::underflow" without file or key, a 5 MiB file "not a mapping". Now: the checks
// of `impnav run`, in a message naming the SPEC, the key and the file.
TEST(SweepIssue18, BaseNamingASpecialFileFolderOrHugeFileIsRefusedLikeRun) {
  const fs::path dir = scratchDir();
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  fs::create_directories(dir / "folder");
  writeText(dir / "huge.yaml", "# " + std::string(5u << 20, 'x') + "\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"/dev/zero", "is not a regular file"},
      {(dir / "fifo").string(), "is not a regular file"},
      {(dir / "folder").string(), "is a directory, not a scenario file"},
      {(dir / "huge.yaml").string(), "a scenario file may be at most 4194304 bytes"}};
  for (const auto& [base, reason] : cases) {
    writeText(dir / "spec.yaml", "base: " + base + "\n");
    const auto t0 = std::chrono::steady_clock::now();
    // A hang is killed after 20 s and fails here.
    const CliResult r = waitCli(startCli({"sweep", (dir / "spec.yaml").string(), "--out",
                                          (dir / "out").string(), "--quiet"}, dir), 20.0);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 20.0);
    EXPECT_EQ(r.status, 2) << base << ": " << r.err;
    EXPECT_NE(r.err.find("spec.yaml: base: " + base + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
  }
}

// Issue 18.6: `--seed -1` and `--seed 18446744073709551616` silently became 2^64 - 1 while the
// same values in the SPEC were refused. Now refused alike: exit 2, the same wording.
TEST(SweepIssue18, SeedOutOfRangeOnTheCommandLineIsRefusedLikeInTheSpec) {
  const fs::path dir = scratchDir();
  writeText(dir / "spec.yaml", kPlanarBase + "grid: {controller.stiffness: [2, 4]}\n");
  for (const std::string seed : {"-1", "18446744073709551616", "1e3", "0x10", "+5"}) {
    const CliResult cli = test::runCli({"sweep", (dir / "spec.yaml").string(), "--out",
                                        (dir / "out").string(), "--seed", seed, "--quiet"}, dir);
    EXPECT_EQ(cli.status, 2) << seed;
    EXPECT_NE(cli.err.find("--seed: must be an integer from 0 to 2^64 - 1, got " + seed),
              std::string::npos) << cli.err;
    EXPECT_FALSE(fs::exists(dir / "out")) << seed;
    writeText(dir / "in_spec.yaml", kPlanarBase + "seed: " + seed + "\n");
    const CliResult spec = test::runCli({"sweep", (dir / "in_spec.yaml").string(), "--out",
                                         (dir / "out").string(), "--quiet"}, dir);
    EXPECT_EQ(spec.status, 2) << seed;
    EXPECT_NE(spec.err.find("seed: must be an integer from 0 to 2^64 - 1, got "),
              std::string::npos) << spec.err;
    EXPECT_NE(spec.err.find(seed), std::string::npos) << spec.err;
  }
  const CliResult top = test::runCli({"sweep", (dir / "spec.yaml").string(), "--out",
                                      (dir / "out").string(), "--seed", "18446744073709551615",
                                      "--quiet"}, dir);
  EXPECT_EQ(top.status, 0) << top.err;
  EXPECT_EQ(nlohmann::json::parse(readText(dir / "out" / "aggregate.json"))["seed"].get<std::uint64_t>(),
            18446744073709551615ull);
}

// Kills the child at the end of the test if it still runs (a failed ASSERT must not leave a
// sweep of 10^7 runs behind).
struct KillOnExit {
  pid_t pid;
  ~KillOnExit() {
    int ws = 0;
    if (::waitpid(pid, &ws, WNOHANG) == 0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &ws, 0);
    }
  }
};

long residentKiB(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

// Waits until `file` exists and is at least `bytes` long (or `timeout_s` passes).
bool waitForFile(const fs::path& file, std::uintmax_t bytes, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    std::error_code ec;
    if (fs::exists(file, ec) && fs::file_size(file, ec) >= bytes) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::string hiddenRunsCsv(const fs::path& out, pid_t pid) {
  return (out / (".runs.csv.tmp-" + std::to_string(pid))).string();
}

// Issue 18.8: a sweep of 10^7 runs grew ~125 MB/s with no output for 40 s. Now it says how
// large runs.csv will be, starts at once, streams runs.csv (rows on disk while it runs) and its
// memory stays flat.
TEST(SweepIssue18, TenMillionRunsSayTheSizeStreamRunsCsvAndKeepMemoryFlat) {
  const fs::path dir = scratchDir();
  writeText(dir / "big.yaml", "name: big\n" + kPlanarBase +
                                  "random:\n  samples: 10000000\n"
                                  "  controller.stiffness: {uniform: [2, 8]}\n");
  const fs::path out = dir / "out";
  const Child c = startCli({"sweep", (dir / "big.yaml").string(), "--out", out.string(),
                            "--threads", "2"}, dir);
  const KillOnExit guard{c.pid};
  // Rows reach the disk within seconds of the start.
  ASSERT_TRUE(waitForFile(hiddenRunsCsv(out, c.pid), 64u << 10, 30.0)) << readText(c.err_file);
  [[maybe_unused]] const long rss0 = residentKiB(c.pid);
  const std::uintmax_t size0 = fs::file_size(hiddenRunsCsv(out, c.pid));
  std::this_thread::sleep_for(std::chrono::seconds(2));
  [[maybe_unused]] const long rss1 = residentKiB(c.pid);
  const std::uintmax_t size1 = fs::file_size(hiddenRunsCsv(out, c.pid));
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  const CliResult r = waitCli(c, 60.0);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_GT(size1, size0) << "runs.csv does not grow while the sweep runs";
#if !IMPNAV_SANITIZED  // ASan's quarantine holds freed memory by design
  EXPECT_LT(rss1 - rss0, 16 * 1024) << "resident memory grew from " << rss0 << " to " << rss1
                                    << " KiB in 2 s";
  EXPECT_LT(rss1, 100 * 1024) << rss1 << " KiB resident";
#endif
  EXPECT_NE(r.err.find("big: 10000000 runs"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("runs.csv will be about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(" GB"), std::string::npos) << r.err;
}

// Issue 18.4: Ctrl-C printed nothing and lost every finished run. Now: a word on stderr, runs.csv
// with the finished runs (in run order, complete rows), aggregate.json marked partial with the
// counts, no temporary file left, exit 130; the same command then redoes the sweep.
TEST(SweepIssue18, CtrlCKeepsTheFinishedRunsSaysSoAndLeavesNoTemporaryFile) {
  const fs::path dir = scratchDir();
  writeText(dir / "spec.yaml", "name: long\n" + kPlanarBase +
                                   "random:\n  samples: 100000\n"
                                   "  controller.stiffness: {uniform: [2, 8]}\n"
                                   "variants: [{name: a}, {name: b, controller.damping: 6}]\n");
  const fs::path out = dir / "out";
  const Child c = startCli({"sweep", (dir / "spec.yaml").string(), "--out", out.string(),
                            "--threads", "2", "--quiet"}, dir);
  const KillOnExit guard{c.pid};
  ASSERT_TRUE(waitForFile(hiddenRunsCsv(out, c.pid), 16u << 10, 30.0)) << readText(c.err_file);
  ASSERT_EQ(::kill(c.pid, SIGINT), 0);
  const CliResult r = waitCli(c, 60.0);
  EXPECT_EQ(r.status, 130) << r.err;
  EXPECT_NE(r.err.find("interrupted (SIGINT)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("of 200000 runs finished and written to"), std::string::npos) << r.err;
  std::vector<std::string> files = filesUnder(out);
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"aggregate.json", "runs.csv"}))
      << "a temporary file is left";
  const std::vector<std::string> rows = lines(readText(out / "runs.csv"));
  ASSERT_GE(rows.size(), 2u);
  const nlohmann::json a = nlohmann::json::parse(readText(out / "aggregate.json"));
  EXPECT_EQ(a["partial"], true);
  EXPECT_EQ(a["planned_runs"], 200000);
  EXPECT_EQ(a["runs"].get<std::size_t>(), rows.size() - 1);
  EXPECT_LT(a["runs"].get<std::size_t>(), 200000u);
  EXPECT_NE(r.err.find(fmt::format(" {} of 200000 runs", rows.size() - 1)), std::string::npos);
  for (std::size_t i = 1; i < rows.size(); ++i) {  // runs 0..k-1, each row complete
    const std::vector<std::string> f = csvFields(rows[i]);
    ASSERT_EQ(f[0], std::to_string(i - 1));
    ASSERT_EQ(f.size(), csvFields(rows[0]).size()) << rows[i];
  }
}

}  // namespace
}  // namespace impnav
