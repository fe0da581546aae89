// Running the `impnav` CLI from a test through the shell, and the files around it: a fresh
// scratch folder under the build's test tmp and a file's bytes. (For a CLI run with its own
// stdin, a timeout, or a signal sent to it, tests/apps/hardening_support.hpp starts it directly.)
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace impnav::testing {

struct CliRun {
  int status = -1;     // exit status; -1 when it did not exit normally
  std::string output;  // stdout and stderr, interleaved as written
};

// `env` (e.g. "VAR='x'", may be empty) and the CLI with a shell-quoted argument string (the
// test's own fixed arguments).
inline CliRun runCli(const std::string& args, const std::string& env = "") {
  const std::string command = env + " '" + IMPNAV_CLI_PATH + "' " + args + " 2>&1";
  CliRun r;
  FILE* p = popen(command.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  std::size_t got = 0;
  while ((got = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, got);
  const int w = pclose(p);
  r.status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return r;
}

// IMPNAV_TEST_TMP/<group>/<name>, emptied.
inline std::filesystem::path freshDir(const std::string& group, const std::string& name) {
  const std::filesystem::path d = std::filesystem::path(IMPNAV_TEST_TMP) / group / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace impnav::testing
