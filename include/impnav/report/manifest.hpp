// The manifest of the thesis figures: scenarios/figures.yaml (format in docs/report.md).
//
// Each entry names one thesis figure (or a pair: a path and its time panels), the runs that
// reproduce it (scenario stems in the folder the manifest's `scenarios` key names, relative to the
// manifest, by default its own folder; the stems are also the run folder names),
// whether the runs are drawn together, and the checks on their summary.json that decide whether
// the thesis' claim holds. Loading is strict: unknown keys, missing keys, duplicate ids, a check
// on a run the manifest does not list, a malformed metric or operator all throw
// impnav::Error("FILE: figures[i] (id): KEY: reason").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace impnav {

// A literal the metric is compared with, or a reference to another metric.
struct CheckValue {
  enum class Kind { number, boolean, string, null, metric };
  Kind kind = Kind::null;
  double number = 0.0;
  bool boolean = false;
  std::string text;         // kind string: the string; kind metric: the metric expression
  std::string run;          // kind metric: the run whose summary holds it
  double scale = 1.0;       // kind metric: compare with scale × that metric
};

struct Check {
  std::string run;          // the run whose summary.json is checked
  std::string metric;       // "reached", "max_abs_torque[2]", "max(max_abs_torque)",
                            // "flags_count.rescaled", ...
  std::string op;           // == != < <= > >=
  CheckValue value;
  std::string note;         // what the check stands for, in the thesis' words (may be empty)
};

struct FigureRun {
  std::string run;          // scenario stem = run folder name
  std::string label;        // legend name on overlays ("" = the run name)
};

struct FigureSpec {
  std::string id;           // HTML anchor: [A-Za-z0-9_-]+
  std::string figures;      // thesis figure numbers, "3.1.1–3.1.2"
  std::string title;
  std::string caption;      // the caption's parameters
  std::string claim;        // what the thesis says happens
  std::vector<FigureRun> runs;
  bool overlay = false;     // draw all runs on common plots
  std::vector<Check> checks;
  std::string notes;        // anything else worth saying in the report (may be empty)
};

struct Manifest {
  std::filesystem::path file;       // where it was loaded from
  std::string title;                // the report's title
  std::string scenarios;            // `scenarios`: the runs' folder relative to the manifest
                                    // ("" = the manifest's own folder)
  std::filesystem::path scenario_dir;  // that folder, resolved against the manifest's folder
  std::vector<FigureSpec> figures;

  // Every run a figure names, then every other run a check compares with, without repeats.
  std::vector<std::string> allRuns() const;
};

Manifest loadManifest(const std::filesystem::path& file);
Manifest parseManifest(const std::string& yaml_text, const std::string& origin);

}  // namespace impnav
