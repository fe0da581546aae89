// `impnav view RUN_DIR...`: writes or refreshes each run folder's view.html (report/view.hpp)
// from its trajectory.csv and summary.json. Every folder is tried; exit 2 if any could not be
// written (it says which file and why), or when the viewer bundle is missing.
#include "view.hpp"

#include <cstdlib>
#include <memory>
#include <string>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/report/view.hpp"

namespace impnav::cli {

namespace fs = std::filesystem;

fs::path viewerScript() {
  std::error_code ec;
  if (const char* env = std::getenv("IMPNAV_VIEWER"); env && *env) return env;
  const fs::path source = IMPNAV_SOURCE_VIEWER;
  if (fs::is_regular_file(source, ec)) return source;
  const fs::path installed = IMPNAV_INSTALL_VIEWER;
  if (fs::is_regular_file(installed, ec)) return installed;
  return {};
}

namespace {

std::string noViewer(const fs::path& script) {
  return fmt::format("no 3-D views (view.html): {} (scripts/setup.sh builds it; or 'npm ci && "
                     "npm run build' in view/; $IMPNAV_VIEWER names another)",
                     script.empty() ? std::string("the viewer bundle is not built")
                                    : script.string() + ": the viewer bundle is missing");
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (std::size_t at = 0; (at = text.find(from, at)) != std::string::npos; at += to.size())
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

void writeRunView(const fs::path& dir, const fs::path& final_dir) {
  static bool warned_no_viewer = false;
  ViewOptions options;
  options.viewer_script = viewerScript();
  std::error_code ec;
  if (options.viewer_script.empty() || !fs::is_regular_file(options.viewer_script, ec)) {
    if (!warned_no_viewer)
      fmt::print(stderr, "impnav: warning: {}\n", noViewer(options.viewer_script));
    warned_no_viewer = true;
    return;
  }
  try {
    writeView(dir, options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "impnav: warning: no 3-D view for {}: {}\n", final_dir.string(),
               replaced(e.what(), dir.string(), final_dir.string()));
  }
}

namespace {

struct ViewCommandOptions {
  std::vector<std::string> dirs;
  bool quiet = false;
};

int viewCommand(const ViewCommandOptions& o) {
  ViewOptions options;
  options.viewer_script = viewerScript();
  std::error_code ec;
  if (options.viewer_script.empty() || !fs::is_regular_file(options.viewer_script, ec))
    throw Error(noViewer(options.viewer_script));
  int status = kExitOk;
  for (const std::string& dir : o.dirs) {
    try {
      const ViewResult r = writeView(dir, options);
      if (!o.quiet)
        fmt::print("{}: {} of {} rows, {:.0f} kB\n", r.file.string(), r.frames, r.rows,
                   static_cast<double>(r.bytes) / 1000.0);
    } catch (const Error& e) {
      fmt::print(stderr, "impnav: error: {}\n", e.what());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace

void addViewCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<ViewCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Write the interactive 3-D view of run folders (view.html, opens from disk)");
  cmd->add_option("dirs", opts->dirs, "run folders (each with trajectory.csv and summary.json)")
      ->required();
  cmd->add_flag("--quiet", opts->quiet, "print nothing on success");
  cmd->callback([opts, &status]() { status = viewCommand(*opts); });
}

}  // namespace impnav::cli
