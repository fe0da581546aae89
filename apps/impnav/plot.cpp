// `impnav plot RUN_DIR...`: (re)draws the pictures of run folders from their trajectory.csv and
// summary.json alone; with --overlay STEM, also draws them together on common plots. Every
// folder is tried; exit 2 if any could not be drawn (missing or garbled files, no gnuplot).
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/report/plot.hpp"

namespace impnav::cli {
namespace {

struct PlotCommandOptions {
  std::vector<std::string> dirs;
  std::string overlay;
  std::string title;
  std::vector<std::string> labels;
  bool no_svg = false;
  bool no_png = false;
  bool quiet = false;
};

int plotCommand(const PlotCommandOptions& o) {
  PlotOptions po;
  po.svg = !o.no_svg;
  po.png = !o.no_png;
  if (!po.svg && !po.png) throw Error("--no-png and --no-svg together leave nothing to draw");
  if (!o.labels.empty() && o.overlay.empty()) throw Error("--label needs --overlay");
  if (!o.labels.empty() && o.labels.size() != o.dirs.size())
    throw Error(fmt::format("--label: {} labels for {} run folders (give one per folder, in "
                            "order)", o.labels.size(), o.dirs.size()));
  int status = kExitOk;
  for (const std::string& dir : o.dirs) {
    try {
      const PlotResult r = plotRun(dir, po);
      if (!o.quiet)
        fmt::print("{}: {} pictures, script {}\n", dir, r.pictures.size(), r.script.string());
    } catch (const Error& e) {
      fmt::print(stderr, "impnav: error: {}\n", e.what());
      status = kExitBadInput;
    }
  }
  if (!o.overlay.empty()) {
    std::vector<OverlayRun> runs;
    for (std::size_t i = 0; i < o.dirs.size(); ++i)
      runs.push_back({o.dirs[i], o.labels.empty() ? std::string() : o.labels[i]});
    const std::string title = o.title.empty() ? std::filesystem::path(o.overlay).filename().string()
                                              : o.title;
    try {
      const PlotResult r = plotOverlay(runs, o.overlay, title, po);
      if (!o.quiet)
        fmt::print("{}: {} pictures, script {}\n", o.overlay, r.pictures.size(),
                   r.script.string());
    } catch (const Error& e) {
      fmt::print(stderr, "impnav: error: {}\n", e.what());
      status = kExitBadInput;
    }
  }
  return status;
}

}  // namespace

void addPlotCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<PlotCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Draw the pictures of run folders (gnuplot; PNG and SVG next to the data)");
  cmd->add_option("dirs", opts->dirs, "run folders (each with trajectory.csv and summary.json)")
      ->required();
  cmd->add_option("--overlay", opts->overlay,
                  "also draw the runs together: STEM_path.png, STEM_position.png, ... and "
                  "STEM.gp");
  cmd->add_option("--title", opts->title, "title of the overlay (default: its stem)");
  cmd->add_option("--label", opts->labels, "legend name of each run on the overlay, in order");
  cmd->add_flag("--no-svg", opts->no_svg, "PNG only");
  cmd->add_flag("--no-png", opts->no_png, "SVG only");
  cmd->add_flag("--quiet", opts->quiet, "print nothing on success");
  cmd->callback([opts, &status]() { status = plotCommand(*opts); });
}

}  // namespace impnav::cli
