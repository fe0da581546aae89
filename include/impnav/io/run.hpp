// Running scenarios and writing their outputs (docs/outputs.md).
//
// runScenario simulates one loaded scenario and writes DIR/<name>/{trajectory.csv, summary.json}
// and, unless disabled, the pictures. Everything is written into a hidden temporary folder that
// replaces DIR/<name> at the end, so a run killed at any moment leaves either the earlier run of
// that name or the complete new one.
//
// DIR/<name> is replaced only when it is an earlier impnav run (a folder holding the marker file
// kRunMarker and nothing but the files listed in it, or a run folder of an older impnav: only
// trajectory.csv, summary.json naming that scenario, and pictures); anything else is refused
// (impnav::Error) unless RunOptions::force. A folder holding one of the inputs (a scenario file
// being run) is refused even with force.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "impnav/io/scenario.hpp"

namespace impnav {

// The marker file impnav writes into every run folder; it lists the files the run wrote.
inline constexpr const char* kRunMarker = ".impnav-run";

struct RunOptions {
  bool plots = true;                       // also draw the run's pictures
  // Draws the pictures of a run folder (trajectory.csv + summary.json already written); the CLI
  // sets it to the gnuplot plotter (report/plot.hpp). Empty: no pictures.
  // Called with the folder the run is being written to (a hidden temporary one) and the folder it
  // will be moved to, which is the one to name in messages.
  std::function<void(const std::filesystem::path& dir, const std::filesystem::path& final_dir)> plot;
  std::function<void(double)> progress;    // called with the fraction done (0..1), may be empty
  bool force = false;                      // replace DIR/<name> whatever it is (not an input)
  // Files that must never be deleted, besides the scenario's own source (the CLI passes every
  // scenario file of the command).
  std::vector<std::filesystem::path> inputs;
  // Polled while the run goes on; true stops it: its temporary folder is removed and
  // runScenario throws impnav::Interrupted (io/interrupt.hpp). May be empty.
  std::function<bool()> stop;
};

struct RunOutcome {
  std::string name;                 // scenario name
  std::filesystem::path dir;        // DIR/<name>
  int status = 0;                   // 0 ran to its end, 3 blew up (summary.json "error" set)
  std::string error;                // reason when status != 0
  bool reached = false;             // summary.json "reached"
  std::optional<double> time_to_reach;  // [s]
  double final_error = 0.0;         // [m]
  long joint_stop_steps = 0;        // steps after which a joint was on its mechanical stop
  // Arms from files with joint velocity limits (RunMetrics::max_joint_speed_ratio ..): the peak
  // of max_i |q̇_i| / v_max,i, its joint's name, and the steps above 1.
  std::optional<double> max_joint_speed_ratio;
  std::string max_joint_speed_joint;
  long joint_speed_limit_steps = 0;
  // What was tidied up in DIR before the run: temporary folders left by impnav processes that
  // no longer run (removed), an earlier run such a process had moved aside (restored).
  std::vector<std::string> notes;
};

// Removes the hidden temporary folders `.NAME.tmp-PID` that impnav runs which no longer run (PID
// not alive) left in `out_root`, and restores or removes their `.NAME.old-PID` (an earlier run
// moved aside: restored as NAME when NAME is missing). Only folders holding nothing but impnav's
// files are touched. Returns one note per folder handled.
std::vector<std::string> removeStaleTemporaries(const std::filesystem::path& out_root);

// Throws impnav::Error (naming the path and what to do) when `final_dir` may not be replaced by
// a run of the scenario `name` (see above); returns when it does not exist or may be replaced.
void checkRunFolderReplaceable(const std::filesystem::path& final_dir, const std::string& name,
                               const RunOptions& options,
                               const std::filesystem::path& scenario_source = {});

// Warnings about a loaded scenario that can run but will not do what it looks like (one line
// each, without "warning:"): torque limits too small to hold the start pose against gravity.
std::vector<std::string> scenarioWarnings(const AnyScenario& scenario);

RunOutcome runScenario(const AnyScenario& scenario, const std::filesystem::path& out_root,
                       const RunOptions& options = {});

}  // namespace impnav
