// The thesis-figures report: one self-contained HTML page over the runs of a manifest
// (docs/report.md).
//
// writeReport reads RUNS_ROOT/<run>/summary.json (and the pictures plotRun drew next to it) for
// every run of the manifest, draws the overlays a figure asks for into OUT_DIR/overlays/, and
// writes OUT_DIR/index.html: a summary table (figure, claim, measured outcome, pass/fail), then
// one section per figure with the caption's parameters, the claim, the pictures (relative <img>
// paths to the PNGs, links to the SVGs and the gnuplot scripts), the measured outcome of each
// run and every check with its mark. The page works opened from disk: inline CSS, no script, no
// font or anything else from the network.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "impnav/report/checks.hpp"
#include "impnav/report/manifest.hpp"
#include "impnav/report/plot.hpp"

namespace impnav {

struct ReportOptions {
  PlotOptions plot;               // how pictures are drawn
  bool draw_overlays = true;      // draw the overlays of figures with `overlay: true`
  bool draw_missing = true;       // draw a run's own pictures when they are missing
  std::string command;            // how the runs were made, shown in the footer ("" = none)
};

struct FigureOutcome {
  std::string id;
  bool passed = false;            // every check passed, every run has a summary, >= 1 check
  int checks_passed = 0;
  int checks_failed = 0;
  std::vector<std::string> problems;  // runs missing or stopped, pictures not drawn, ...
};

struct ReportSummary {
  std::filesystem::path index;            // OUT_DIR/index.html
  std::vector<FigureOutcome> figures;
  int figures_passed = 0;
  int figures_failed = 0;
  std::vector<std::string> warnings;      // pictures that could not be drawn
  std::vector<std::string> manifest_errors;  // checks that could not be evaluated (bad metric)
};

ReportSummary writeReport(const Manifest& manifest, const std::filesystem::path& runs_root,
                          const std::filesystem::path& out_dir,
                          const ReportOptions& options = {});

}  // namespace impnav
