// Pictures of runs: generated gnuplot scripts that read trajectory.csv directly. The parts are
// in plot_parts.hpp (data, script text, path pictures, time pictures).
#include "impnav/report/plot.hpp"

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "plot_parts.hpp"

namespace impnav {

using namespace plot;  // NOLINT: this file is the parts' one user

namespace {

std::string formatsOf(const PlotOptions& o) {
  if (o.png && o.svg) return "png svg";
  if (o.png) return "png";
  if (o.svg) return "svg";
  throw Error("plot options: neither png nor svg pictures asked for");
}

PlotResult finish(const fs::path& script, const fs::path& dir, const std::string& script_text,
                  const std::vector<std::string>& stems, const PlotOptions& options) {
  writeFileAtomically(script, script_text);
  PlotResult result;
  result.script = script;
  result.warnings = runGnuplot(script.filename(), dir, options);
  for (const std::string& stem : stems) {
    for (const char* ext : {"png", "svg"}) {
      if ((std::string(ext) == "png" && !options.png) || (std::string(ext) == "svg" && !options.svg))
        continue;
      const fs::path p = dir / (stem + "." + ext);
      std::error_code ec;
      if (!fs::exists(p, ec) || fs::file_size(p, ec) == 0)
        throw Error(fmt::format("{}: gnuplot did not write {}: {}", script.string(), p.string(),
                                result.warnings));
      result.pictures.push_back(p);
    }
  }
  return result;
}

}  // namespace

std::vector<std::string> runPictureStems(int task_dims) {
  if (task_dims == 3) return {"path", "path_xy", "path_xz", "time"};
  return {"path", "time"};
}

std::vector<std::string> overlayPictureSuffixes(int task_dims) {
  if (task_dims == 3) return {"_path", "_xy", "_xz", "_position", "_torques"};
  return {"_path", "_position", "_torques"};
}

PlotResult plotRun(const fs::path& run_dir, const PlotOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw Error(fmt::format("{}: not a run directory (no such folder)", run_dir.string()));
  const std::string formats = formatsOf(options);
  RunPlot r = loadRun(run_dir, run_dir, "", "");
  r.arm = armFigure(r.meta, r.scan, kArmInstants);
  const std::string end = outcome(r);
  const std::string sub = end.empty() ? "" : "\n" + end;

  Script s;
  preamble(s, fmt::format("impnav: the pictures of run '{}'", r.meta.name), formats);
  columns(s, r);
  s("R = {}   # repulsion range: sensed points farther than this are not drawn",
    num(std::isfinite(r.meta.sense_range) ? r.meta.sense_range : 1e300));
  s("sensed_every = {}", r.sensed_every);
  marks(s, r);
  armBlocks(s, r);
  s("");
  if (r.scan.task_dims == 3) {
    spacePicture(s, {r}, "path", r.meta.name + ": tool-point path" + sub);
    planePicture(s, {r}, 0, 1, "path_xy", r.meta.name + ": x–y projection" + sub);
    planePicture(s, {r}, 0, 2, "path_xz", r.meta.name + ": x–z projection" + sub);
  } else {
    planePicture(s, {r}, 0, 1, "path", r.meta.name + ": tool-point path (x–y)" + sub);
  }
  timePicture(s, r, "time", r.meta.name + ": against time" + sub);
  return finish(run_dir / "plot.gp", run_dir, s.text(), runPictureStems(r.scan.task_dims),
                options);
}

PlotResult plotOverlay(const std::vector<OverlayRun>& runs, const fs::path& out_stem,
                       const std::string& title, const PlotOptions& options) {
  if (runs.empty()) throw Error(fmt::format("{}: an overlay needs at least one run",
                                            out_stem.string()));
  const std::string formats = formatsOf(options);
  fs::path dir = out_stem.parent_path();
  if (dir.empty()) dir = ".";
  const std::string stem = out_stem.filename().string();
  if (stem.empty()) throw Error(fmt::format("{}: an overlay needs a file stem", out_stem.string()));
  fs::create_directories(dir);
  std::vector<RunPlot> plots;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    plots.push_back(loadRun(runs[i].dir, dir, fmt::format("r{}_", i + 1), runs[i].label));
    if (plots.back().scan.task_dims != plots.front().scan.task_dims ||
        plots.back().scan.joints != plots.front().scan.joints)
      throw Error(fmt::format("{}: cannot overlay {} ({} coordinates, {} joints) on {} ({}, {})",
                              out_stem.string(), runs[i].dir.string(),
                              plots.back().scan.task_dims, plots.back().scan.joints,
                              runs[0].dir.string(), plots.front().scan.task_dims,
                              plots.front().scan.joints));
  }
  Script s;
  preamble(s, fmt::format("impnav: overlay '{}'", title), formats);
  for (const RunPlot& r : plots) {
    columns(s, r);
    marks(s, r);
    s("");
  }
  const std::vector<std::string> suffixes = overlayPictureSuffixes(plots[0].scan.task_dims);
  if (plots[0].scan.task_dims == 3) {
    spacePicture(s, plots, stem + "_path", title + ": tool-point paths");
    planePicture(s, plots, 0, 1, stem + "_xy", title + ": x–y projection");
    planePicture(s, plots, 0, 2, stem + "_xz", title + ": x–z projection");
  } else {
    planePicture(s, plots, 0, 1, stem + "_path", title + ": tool-point paths (x–y)");
  }
  overlayTimePicture(s, plots, false, stem + "_position", title + ": tool position");
  overlayTimePicture(s, plots, true, stem + "_torques", title + ": actuator torques");
  std::vector<std::string> stems;
  for (const std::string& suffix : suffixes) stems.push_back(stem + suffix);
  return finish(dir / (stem + ".gp"), dir, s.text(), stems, options);
}

PlotResult plotOverlay(const std::vector<fs::path>& runs, const fs::path& out_stem,
                       const std::string& title, const PlotOptions& options) {
  std::vector<OverlayRun> labelled;
  for (const fs::path& p : runs) labelled.push_back({p, ""});
  return plotOverlay(labelled, out_stem, title, options);
}

}  // namespace impnav
