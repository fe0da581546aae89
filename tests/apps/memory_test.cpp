// Issue 18, item 2: `impnav run` held every recorded row in memory (and the whole CSV as one
// string), so memory grew with the run's length (10^7 steps: 5.2 GB) and out-of-memory was
// reported as bad input. Now the rows stream to trajectory.csv: resident memory is flat in the
// number of steps (docs/robustness.md, "Long runs"; scripts/peak_rss.sh measures 2e6 steps).
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "apps/hardening_support.hpp"
#include "support/sanitized.hpp"

namespace impnav {
namespace {

using test::fs::path;

constexpr bool kSanitized = IMPNAV_SANITIZED != 0;

struct Measured {
  int status = -1;
  long max_rss_kb = 0;  // the child's peak resident set [KiB]
  std::string err;
};

// Runs the CLI as a child and reads its peak resident memory from wait4().
Measured runMeasured(const std::vector<std::string>& args, const path& dir) {
  const test::Child c = test::startCli(args, dir);
  int ws = 0;
  struct rusage ru {};
  Measured m;
  if (::wait4(c.pid, &ws, 0, &ru) != c.pid) return m;
  m.status = WIFEXITED(ws) ? WEXITSTATUS(ws) : -1;
  m.max_rss_kb = ru.ru_maxrss;
  m.err = test::readText(c.err_file);
  return m;
}

std::string scene(const std::string& name, double duration) {
  return "name: " + name + "\nrobot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
         "target: [0.50, -0.10, 0.25]\n"
         "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]\n"
         "simulation: {dt: 0.0005, duration: " + std::to_string(duration) + ", record_every: 1}\n";
}

// 1e5 and 5e5 steps, every one recorded (about 37 MB and 185 MB of CSV): the peak resident
// memory differs by less than 8 MB (it grew by ~500 bytes a row before: ~200 MB here).
TEST(Memory, ResidentMemoryDoesNotGrowWithTheNumberOfSteps) {
  if (kSanitized) GTEST_SKIP() << "AddressSanitizer's shadow memory and quarantine dominate RSS";
  const path dir = test::scratchDir();
  std::vector<long> rss;
  std::vector<std::uintmax_t> csv_bytes;
  for (const auto& [name, duration] : {std::pair<const char*, double>{"short", 50.0},
                                       std::pair<const char*, double>{"long", 250.0}}) {
    const path file = dir / (std::string(name) + ".yaml"), out = dir / "out";
    test::writeText(file, scene(name, duration));
    const Measured m =
        runMeasured({"run", file.string(), "--out", out.string(), "--no-plots", "--quiet"}, dir);
    ASSERT_EQ(m.status, 0) << m.err;
    rss.push_back(m.max_rss_kb);
    csv_bytes.push_back(test::fs::file_size(out / name / "trajectory.csv"));
    test::fs::remove_all(out / name);
  }
  RecordProperty("rss_short_kb", std::to_string(rss[0]));
  RecordProperty("rss_long_kb", std::to_string(rss[1]));
  EXPECT_GT(csv_bytes[1], 4 * csv_bytes[0]) << "the long run did not write ~5 times the rows";
  EXPECT_LT(rss[1] - rss[0], 8 * 1024) << "peak RSS " << rss[0] << " KiB for 1e5 steps, "
                                        << rss[1] << " KiB for 5e5";
  EXPECT_LT(rss[1], 100 * 1024) << "peak RSS of the 5e5-step run: " << rss[1] << " KiB";
}

// Out of memory is not bad input: under an address-space limit too small for what it is given
// (a 4 MB scenario of one long list makes yaml-cpp build millions of nodes), impnav says "out
// of memory" and exits 1, never 2, and writes nothing.
TEST(Memory, OutOfMemoryIsNotReportedAsBadInput) {
  if (kSanitized) GTEST_SKIP() << "AddressSanitizer cannot run under an address-space limit";
  const path dir = test::scratchDir();
  std::string big = "description: [";
  while (big.size() < 4'000'000) big += "1,";
  big += "1]\n";
  test::writeText(dir / "big.yaml", big);
  const path out = dir / "out";
  const pid_t pid = ::fork();
  if (pid == 0) {
    struct rlimit lim {};
    lim.rlim_cur = lim.rlim_max = 160ul << 20;
    ::setrlimit(RLIMIT_AS, &lim);
    const int fd = ::open((dir / "err.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 2);
    const std::string file = (dir / "big.yaml").string(), out_s = out.string();
    ::execl(IMPNAV_CLI_PATH, IMPNAV_CLI_PATH, "run", file.c_str(), "--out", out_s.c_str(),
            "--no-plots", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int ws = 0;
  ASSERT_EQ(::waitpid(pid, &ws, 0), pid);
  const std::string err = test::readText(dir / "err.txt");
  ASSERT_TRUE(WIFEXITED(ws)) << "ended by a signal: " << err;
  EXPECT_EQ(WEXITSTATUS(ws), 1) << err;
  EXPECT_NE(err.find("out of memory"), std::string::npos) << err;
  EXPECT_FALSE(test::fs::exists(out));
}

}  // namespace
}  // namespace impnav
