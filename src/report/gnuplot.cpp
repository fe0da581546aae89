// Running gnuplot as a child process: posix_spawnp with an argv (no shell, nothing of the paths
// is ever interpreted), stdin from /dev/null, stdout and stderr captured through one pipe.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/report/plot.hpp"

extern char** environ;

namespace impnav {
namespace {

std::string programOf(const PlotOptions& options) {
  if (!options.gnuplot.empty()) return options.gnuplot;
  if (const char* env = std::getenv("IMPNAV_GNUPLOT"); env != nullptr && *env != '\0') return env;
  return "gnuplot";
}

// The last lines of gnuplot's output, which hold the error, trimmed for a message.
std::string tail(const std::string& text, std::size_t max_chars = 1500) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  if (t.size() > max_chars) t = "..." + t.substr(t.size() - max_chars);
  return t;
}

struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
};

}  // namespace

std::string runGnuplot(const std::filesystem::path& script, const std::filesystem::path& workdir,
                       const PlotOptions& options) {
  const std::string program = programOf(options);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0)
    throw Error(fmt::format("{}: cannot run gnuplot: pipe: {}", script.string(),
                            std::strerror(errno)));

  FileActions fa;
  posix_spawn_file_actions_addopen(&fa.actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&fa.actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&fa.actions, fds[1], STDERR_FILENO);
  const std::string dir = workdir.empty() ? std::string(".") : workdir.string();
  posix_spawn_file_actions_addchdir_np(&fa.actions, dir.c_str());

  const std::string script_arg = script.string();
  std::vector<char*> argv = {const_cast<char*>(program.c_str()),
                             const_cast<char*>(script_arg.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &fa.actions, nullptr, argv.data(), environ);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    if (rc == ENOENT)
      throw Error(fmt::format(
          "{}: cannot draw the pictures: '{}' not found (install Debian's gnuplot-nox, e.g. with "
          "scripts/setup.sh, or name the program in $IMPNAV_GNUPLOT)", script.string(), program));
    throw Error(fmt::format("{}: cannot start '{}' in {}: {}", script.string(), program, dir,
                            std::strerror(rc)));
  }

  std::string output;
  char buf[4096];
  while (true) {
    const ssize_t got = read(fds[0], buf, sizeof buf);
    if (got > 0) {
      if (output.size() < (1u << 20)) output.append(buf, static_cast<std::size_t>(got));
      continue;
    }
    if (got < 0 && errno == EINTR) continue;
    break;
  }
  close(fds[0]);

  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0) {
    if (errno != EINTR)
      throw Error(fmt::format("{}: waiting for gnuplot: {}", script.string(), std::strerror(errno)));
  }
  if (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0) return output;
  // posix_spawnp may report a failed exec (a missing chdir target, say) as exit status 127.
  if (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 127 && output.empty())
    throw Error(fmt::format("{}: cannot start '{}' in {} (missing program or folder)",
                            script.string(), program, dir));
  const std::string how = WIFEXITED(wstatus)
                              ? fmt::format("exit status {}", WEXITSTATUS(wstatus))
                              : fmt::format("signal {}", WIFSIGNALED(wstatus) ? WTERMSIG(wstatus)
                                                                              : -1);
  throw Error(fmt::format("{}: gnuplot failed ({}): {}", (workdir / script).string(), how,
                          tail(output)));
}

}  // namespace impnav
