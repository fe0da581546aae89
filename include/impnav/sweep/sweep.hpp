// Sweeps: many runs of one base scenario over a grid of values, random samples and random
// obstacle scenes, compared across controller variants (docs/sweeps.md).
//
// A SPEC file holds a `base:` scenario plus `grid:`, `random:`, `scenes:` and `variants:`. Every
// run's scenario is built by editing the YAML tree of the base and handing the text to
// parseScenario, so each run is validated exactly like a scenario file. Everything random is
// drawn from counter-based streams of (seed, stream, index) before anything runs, so the runs and
// their results do not depend on the number of threads or on the order in which they finish.
//
// Errors in the SPEC throw impnav::Error("<file>: <key>: <reason> (line L)").
//
// The sweep layer sits above io (it reads YAML and builds scenarios with the scenario loader) and
// sim; nothing below includes it. Its parts, each in a file of its own under src/sweep/: the SPEC
// (spec.cpp, samples.cpp, spec_reader.cpp), the scenes (scenes.cpp), the plan of the runs
// (plan.cpp, key_path.cpp, yaml_text.cpp), execution (execution.cpp, parallel.hpp), statistics
// (statistics.cpp) and the output files (outputs.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "impnav/sweep/statistics.hpp"

namespace impnav {

// A seed as the SPEC and --seed take it: decimal digits, 0 to 2^64 - 1 (no sign, no exponent);
// nullopt otherwise. Messages say kSeedDomain.
std::optional<std::uint64_t> parseSweepSeed(std::string_view text);
inline constexpr const char* kSeedDomain = "must be an integer from 0 to 2^64 - 1";

struct SweepOptions {
  int threads = 0;                     // worker threads; 0 = std::thread::hardware_concurrency()
  std::optional<std::uint64_t> seed;   // overrides the SPEC's `seed`
  // When set, every run also writes <keep_runs_dir>/<run name>/{trajectory.csv, summary.json}
  // (every step recorded, as `impnav run --no-plots` would).
  std::optional<std::filesystem::path> keep_runs_dir;
};

// A generated obstacle scene (the `scenes:` block): tool points and obstacles, N = 2 or 3
// coordinates each [m].
struct SweepScene {
  struct Ball {
    std::vector<double> center;
    double radius = 0.0;
  };
  std::vector<double> start, target;   // the scene's start and (initial) target points
  std::vector<Ball> obstacles;
  int attempts = 1;                    // how many draws it took to get a valid scene
};

// When a run that did not reach counts as stuck.
struct StuckCriterion {
  double window = 2.0;      // [s] the last `window` seconds of the run ...
  double distance = 0.002;  // [m] ... within this distance of the final tool point
};

struct SweepResult {
  std::vector<SweepOutcome> outcomes;      // one per finished run, in run order (Sweep::run only)
  SweepStats stats;                        // over the finished runs
  std::vector<SweepStats> variant_stats;   // per variant, over its finished runs
  std::size_t finished = 0;                // runs [0, finished) ran: all unless interrupted
  bool interrupted = false;                // stopped by SweepControl::stop before the end
  std::optional<std::size_t> first_invalid;  // the first run with status 2, and its reason
  std::string first_invalid_error;
  std::vector<double> variant_wall_s;      // wall time of each variant's phase [s]
  std::vector<double> variant_cpu_s;       // CPU time of the process during each phase [s]
  double wall_s = 0.0;                     // all phases [s]
  double cpu_s = 0.0;                      // CPU time of the process, all phases [s]
  int threads = 1;
};

// How a sweep runs.
struct SweepControl {
  // Called now and then from the calling thread with (finished runs, all runs); may be empty.
  std::function<void(std::size_t, std::size_t)> progress;
  // Polled between runs: once true no further run starts, the runs in progress finish, and the
  // result holds the runs before the first that did not run (e.g. the CLI's Ctrl-C flag).
  std::function<bool()> stop;
};

class Sweep {
 public:
  // Reads and checks the SPEC, generates every scene and random sample. Throws impnav::Error.
  static Sweep load(const std::filesystem::path& spec, const SweepOptions& options = {});
  // Same, from YAML text; `origin` names it in messages (and a relative `base:` file is looked
  // up next to it).
  static Sweep parse(const std::string& yaml_text, const std::string& origin,
                     const SweepOptions& options = {});

  Sweep(Sweep&&) noexcept;
  Sweep& operator=(Sweep&&) noexcept;
  ~Sweep();

  const std::string& name() const;
  std::uint64_t seed() const;
  int threads() const;                          // resolved thread count
  std::size_t runCount() const;
  std::size_t gridPoints() const;               // 1 without `grid:`
  std::size_t samples() const;                  // 1 without `random:`
  const std::vector<SweepScene>& scenes() const;  // empty without `scenes:`
  double sceneMargin() const;                   // kept between obstacle surfaces and endpoints [m]
  double planSeconds() const;                   // wall time of load/parse (scene generation) [s]
  const std::vector<std::string>& variants() const;
  const StuckCriterion& stuck() const;

  // The swept parameters' columns of runs.csv, and one run's values for them (as written).
  const std::vector<std::string>& parameterColumns() const;
  std::vector<std::string> parameterValues(std::size_t run) const;
  std::size_t variantOf(std::size_t run) const;

  // The YAML text the run's scenario is parsed from. Throws impnav::Error when the run's edits
  // cannot be applied (e.g. an index past the end of a list).
  std::string scenarioYaml(std::size_t run) const;

  // Runs everything on threads() threads and keeps every outcome (result.outcomes). For small
  // sweeps; runInto keeps none.
  SweepResult run(const std::function<void(std::size_t, std::size_t)>& progress = {}) const;
  SweepResult run(const SweepControl& control) const;

  // Runs everything on threads() threads and streams DIR/runs.csv as the runs finish, in run
  // order, keeping no outcome (memory does not grow with the number of runs); then writes
  // DIR/aggregate.json (and DIR/scenes.json). runs.csv is written under a temporary name
  // (DIR/.runs.csv.tmp-PID) and renamed into place at the end; when control.stop ends the sweep
  // early, runs.csv holds the finished runs and aggregate.json says "partial": true.
  SweepResult runInto(const std::filesystem::path& dir, const SweepControl& control = {}) const;

  std::string runsCsv(const SweepResult& result) const;  // from result.outcomes
  std::string aggregateJson(const SweepResult& result) const;
  std::string scenesJson() const;
  // Writes runs.csv, aggregate.json (and scenes.json with `scenes:`) into `dir`, each atomically.
  void write(const SweepResult& result, const std::filesystem::path& dir) const;
  // About how large runs.csv will be [bytes] (a row of typical width per run).
  std::uintmax_t expectedRunsCsvBytes() const;

  struct Impl;  // the plan; opaque here (src/sweep/plan.hpp)

 private:
  explicit Sweep(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace impnav
