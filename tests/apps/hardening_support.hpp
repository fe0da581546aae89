// Helpers of the hardening tests (robustness, determinism, interrupt): run the impnav binary as a
// child process, scratch folders, files.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

extern char** environ;

namespace impnav::test {

namespace fs = std::filesystem;

inline std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline void writeText(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// A fresh folder for the current test: IMPNAV_TEST_TMP/<suite>.<test>-<pid>.
inline fs::path scratchDir() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "hardening" /
                       (name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Regular files under `dir` (recursively), as paths relative to it; "" entries never occur.
inline std::vector<std::string> filesUnder(const fs::path& dir) {
  std::vector<std::string> out;
  if (!fs::exists(dir)) return out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), dir).string());
  return out;
}

struct Child {
  pid_t pid = -1;
  fs::path out_file, err_file;
};

// Starts IMPNAV_CLI_PATH with `args`; stdin from `stdin_file` (or /dev/null), stdout and stderr to
// files in `io_dir`.
inline Child startCli(const std::vector<std::string>& args, const fs::path& io_dir,
                      const fs::path& stdin_file = "/dev/null") {
  Child c;
  c.out_file = io_dir / "cli.stdout";
  c.err_file = io_dir / "cli.stderr";
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, stdin_file.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, c.out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, c.err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> argv_s = {IMPNAV_CLI_PATH};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&c.pid, IMPNAV_CLI_PATH, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start " IMPNAV_CLI_PATH);
  return c;
}

struct CliResult {
  int status = -1;      // exit status, or -1 when killed by a signal
  int signal = 0;       // the signal that ended it, if any
  std::string out, err;
};

// Waits for the child (killing it after `timeout_s`) and collects its output.
inline CliResult waitCli(const Child& c, double timeout_s = 600.0) {
  CliResult r;
  int ws = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (true) {
    const pid_t p = ::waitpid(c.pid, &ws, WNOHANG);
    if (p == c.pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(c.pid, SIGKILL);
      ::waitpid(c.pid, &ws, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(ws)) r.status = WEXITSTATUS(ws);
  if (WIFSIGNALED(ws)) r.signal = WTERMSIG(ws);
  r.out = readText(c.out_file);
  r.err = readText(c.err_file);
  return r;
}

inline CliResult runCli(const std::vector<std::string>& args, const fs::path& io_dir,
                        const fs::path& stdin_file = "/dev/null") {
  return waitCli(startCli(args, io_dir, stdin_file));
}

// Lines of `text` (a last line without '\n' counts).
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Splits one CSV row on ','.
inline std::vector<std::string> csvFields(const std::string& row) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : row) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

}  // namespace impnav::test
