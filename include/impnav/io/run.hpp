// Running scenarios and writing their outputs (shared/spec/scenario.md, "What a run writes").
//
// runScenario simulates one loaded scenario and writes DIR/<name>/{trajectory.csv, summary.json}
// (each written to a temporary name and renamed, so an interrupted run never leaves a complete-
// looking truncated file), and, unless disabled, the pictures.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "impnav/io/scenario.hpp"

namespace impnav {

struct RunOptions {
  bool plots = true;                       // also draw the run's pictures
  // Draws the pictures of a run folder (trajectory.csv + summary.json already written); the CLI
  // sets it to the gnuplot plotter (report/plot.hpp). Empty: no pictures.
  // Called with the folder the run is being written to (a hidden temporary one) and the folder it
  // will be moved to, which is the one to name in messages.
  std::function<void(const std::filesystem::path& dir, const std::filesystem::path& final_dir)> plot;
  std::function<void(double)> progress;    // called with the fraction done (0..1), may be empty
};

struct RunOutcome {
  std::string name;                 // scenario name
  std::filesystem::path dir;        // DIR/<name>
  int status = 0;                   // 0 ran to its end, 3 blew up (summary.json "error" set)
  std::string error;                // reason when status != 0
};

RunOutcome runScenario(const AnyScenario& scenario, const std::filesystem::path& out_root,
                       const RunOptions& options = {});

}  // namespace impnav
