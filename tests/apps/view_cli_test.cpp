// `impnav view` (apps/impnav/view.cpp) as a user runs it, and the view that `impnav run` writes
// for every run: a page per folder, exit 2 with the folder and the reason for a bad one, and a
// run that never fails for want of the viewer bundle.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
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

Result cli(const std::string& env, const std::string& args) {
  const std::string command = env + " '" + IMPNAV_CLI_PATH + "' " + args + " 2>&1";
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
  const fs::path d = fs::path(IMPNAV_TEST_TMP) / "view_cli" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ViewCli, WritesEachFolderAndFailsOnTheBadOne) {
  const fs::path root = tmpDir("folders");
  const fs::path script = root / "viewer.js";
  std::ofstream(script) << "/* the test's viewer */";
  testing::writeSynthRun(root / "a", testing::planarAroundCircle("a"));
  fs::create_directories(root / "no_csv");
  const std::string env = "IMPNAV_VIEWER='" + script.string() + "'";
  Result r = cli(env, fmt::format("view '{}' '{}'", (root / "a").string(),
                                  (root / "no_csv").string()));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("no_csv/trajectory.csv: missing"), std::string::npos) << r.output;
  ASSERT_TRUE(fs::exists(root / "a" / "view.html")) << r.output;
  EXPECT_NE(slurp(root / "a" / "view.html").find("/* the test's viewer */"), std::string::npos);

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
  Result r = cli("IMPNAV_VIEWER='" + script.string() + "'",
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

}  // namespace
}  // namespace impnav
