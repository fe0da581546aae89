// Pictures of a run, drawn by gnuplot from the run directory alone (docs/report.md).
//
// plotRun reads RUN_DIR/trajectory.csv and RUN_DIR/summary.json (docs/outputs.md), writes a
// gnuplot script RUN_DIR/plot.gp that reads the CSV directly, and runs gnuplot on it (a child
// process with an argv, no shell). The script is meant to be edited and re-run by hand:
// `cd RUN_DIR && gnuplot plot.gp`. Pictures, each as .png (pngcairo) and .svg:
//
//   path      the tool-point path: x–y for a planar arm, a 3-D view for a spatial one, with the
//             start, the target (its path when it moves), the obstacles to scale and the closest
//             points the sensor reported within the repulsion range (small triangles)
//   path_xy   spatial arms only: the x–y projection
//   path_xz   spatial arms only: the x–z projection
//   time      the thesis' three panels: (a) tool position, (b) joint angles with the joint
//             limits, (c) actuator torques with the torque limits, against time; a run with
//             a pose target (a rot_error column, docs/poses.md) gets (d): the position error
//             and the rotation error against time, on two axes
//
// A run that stopped on an error or never reached its target is drawn all the same: the pictures
// show what there is and say why it ended. Errors (missing or garbled CSV, garbled summary.json,
// gnuplot missing or failing) throw impnav::Error naming the file and the reason.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace impnav {

struct PlotOptions {
  std::string gnuplot;  // the program to run; "" = $IMPNAV_GNUPLOT if set, else "gnuplot" on PATH
  bool png = true;      // write .png pictures (pngcairo)
  bool svg = true;      // write .svg pictures
};

struct PlotResult {
  std::filesystem::path script;                 // the gnuplot script written
  std::vector<std::filesystem::path> pictures;  // every picture written
  std::string warnings;                         // what gnuplot printed (it succeeded)
};

// The stems of the pictures plotRun draws, in the order a report shows them, for an arm whose
// task space has `task_dims` coordinates (2: planar, 3: spatial).
std::vector<std::string> runPictureStems(int task_dims);

// Draws the pictures of one run directory next to its outputs.
PlotResult plotRun(const std::filesystem::path& run_dir, const PlotOptions& options = {});

// One run of an overlay and the name its curves carry in the legend ("" = the scenario name).
struct OverlayRun {
  std::filesystem::path dir;
  std::string label;
};

// Draws several runs of the same arm on common plots: OUT_STEM_path (x–y, or 3-D), OUT_STEM_xy
// and OUT_STEM_xz (spatial arms), OUT_STEM_position (each tool coordinate against time) and
// OUT_STEM_torques (each joint torque against time, with the limits); script OUT_STEM.gp.
// The script names the CSV files relative to its own folder, so the folder tree can be moved.
PlotResult plotOverlay(const std::vector<OverlayRun>& runs, const std::filesystem::path& out_stem,
                       const std::string& title, const PlotOptions& options = {});
PlotResult plotOverlay(const std::vector<std::filesystem::path>& runs,
                       const std::filesystem::path& out_stem, const std::string& title,
                       const PlotOptions& options = {});

// The stems plotOverlay draws after OUT_STEM ("_path", ...), in report order.
std::vector<std::string> overlayPictureSuffixes(int task_dims);

// Runs gnuplot on `script` with `workdir` as its working directory and stdin from /dev/null;
// returns what it printed. Throws impnav::Error when gnuplot cannot be started (naming the
// program and how to install it) or exits with a failure (with its messages).
std::string runGnuplot(const std::filesystem::path& script, const std::filesystem::path& workdir,
                       const PlotOptions& options = {});

}  // namespace impnav
