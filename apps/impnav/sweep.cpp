// `impnav sweep SPEC.yaml --out DIR [--threads N] [--seed S] [--keep-runs]`: plan every run
// (a bad SPEC writes nothing, exit 2), run them on all cores while streaming DIR/runs.csv, then
// write DIR/aggregate.json (and DIR/scenes.json). Exit 0, 3 when a run blew up, 130 when
// interrupted (Ctrl-C, SIGTERM): the finished runs are written, aggregate.json says "partial"
// (docs/sweeps.md).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/interrupt.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/sweep/sweep.hpp"
#include "progress.hpp"

namespace impnav::cli {
namespace {

struct SweepCommandOptions {
  std::string spec;
  std::string out = "out";
  int threads = 0;
  std::optional<std::string> seed;
  bool keep_runs = false;
  bool quiet = false;
};

std::string rate(const std::optional<double>& r) {
  return r ? fmt::format("{:5.1f}%", 100.0 * *r) : std::string("    - ");
}

std::string bytesText(double b) {
  if (b >= 1e9) return fmt::format("{:.1f} GB", b / 1e9);
  if (b >= 1e6) return fmt::format("{:.1f} MB", b / 1e6);
  return fmt::format("{:.0f} kB", std::max(b / 1e3, 1.0));
}

// --seed as the SPEC's `seed`: 0 to 2^64 - 1, nothing else (CLI11 would wrap "-1" around).
std::optional<std::uint64_t> seedOption(const std::optional<std::string>& text) {
  if (!text) return std::nullopt;
  const std::optional<std::uint64_t> seed = parseSweepSeed(*text);
  if (!seed) throw Error(fmt::format("--seed: {}, got {}", kSeedDomain, printableExcerpt(*text)));
  return seed;
}

// What will run and how much it writes, before it starts.
void announce(const Sweep& sweep, const SweepCommandOptions& o) {
  const double bytes = static_cast<double>(sweep.expectedRunsCsvBytes());
  if (o.quiet && bytes < 1e9) return;
  fmt::print(stderr, "impnav: {}: {} runs ({} grid points x {} samples x {} scenes x {} variants) "
                     "on {} thread{}; {}/runs.csv will be about {}{}\n",
             sweep.name(), sweep.runCount(), sweep.gridPoints(), sweep.samples(),
             std::max<std::size_t>(sweep.scenes().size(), 1), sweep.variants().size(),
             sweep.threads(), sweep.threads() == 1 ? "" : "s", o.out, bytesText(bytes),
             o.keep_runs ? ", plus every run's folder under runs/" : "");
}

void printTable(const Sweep& sweep, const SweepResult& result, const SweepCommandOptions& o) {
  const SweepStats& all = result.stats;
  fmt::print(stderr, "{}: {} runs in {:.2f} s on {} thread{} ({:.0f} episodes/s) -> {}\n",
             sweep.name(), all.runs, result.wall_s, result.threads,
             result.threads == 1 ? "" : "s",
             result.wall_s > 0 ? static_cast<double>(all.valid) / result.wall_s : 0.0, o.out);
  fmt::print(stderr, "  {:<20} {:>6} {:>7} {:>7} {:>7} {:>8} {:>8}\n", "variant", "runs",
             "success", "collide", "trap", "t_reach", "wall s");
  for (std::size_t v = 0; v < sweep.variants().size() && v < result.variant_stats.size(); ++v) {
    const SweepStats& s = result.variant_stats[v];
    fmt::print(stderr, "  {:<20} {:>6} {:>7} {:>7} {:>7} {:>8} {:>8.2f}\n", sweep.variants()[v],
               s.runs, rate(s.success_rate), rate(s.collision_rate), rate(s.trap_rate),
               s.mean_time_to_reach ? fmt::format("{:.2f} s", *s.mean_time_to_reach) : "-",
               v < result.variant_wall_s.size() ? result.variant_wall_s[v] : 0.0);
  }
}

int sweepCommand(const SweepCommandOptions& o) {
  SweepOptions so;
  so.threads = o.threads;
  so.seed = seedOption(o.seed);
  if (o.keep_runs) so.keep_runs_dir = std::filesystem::path(o.out) / "runs";
  const Sweep sweep = Sweep::load(o.spec, so);
  announce(sweep, o);

  installInterruptHandlers();
  SweepResult result;
  {
    ProgressLine line(fmt::format("{}: {} runs on {} thread{}", sweep.name(), sweep.runCount(),
                                  sweep.threads(), sweep.threads() == 1 ? "" : "s"),
                      !o.quiet, 10.0);
    SweepControl control;
    control.progress = [&line](std::size_t done, std::size_t total) {
      line.update(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0);
    };
    control.stop = [] { return interruptRequested(); };
    result = sweep.runInto(o.out, control);
    line.finish();
  }
  if (result.interrupted) {
    fmt::print(stderr, "impnav: interrupted ({}): {}: {} of {} runs finished and written to "
                       "{}/runs.csv; aggregate.json marked partial. Run the same command again "
                       "to redo the sweep (the same runs, the same results).\n",
               signalName(interruptSignal()), sweep.name(), result.finished, sweep.runCount(),
               o.out);
    return kExitInterrupted;
  }
  if (!o.quiet) printTable(sweep, result, o);
  const SweepStats& all = result.stats;
  if (all.invalid > 0)
    fmt::print(stderr, "impnav: {}: {} of {} runs have an invalid scenario and were not run "
                       "(status 2 in runs.csv); the first: run {}: {}\n",
               o.spec, all.invalid, all.runs, *result.first_invalid, result.first_invalid_error);
  if (all.failed > 0) {
    fmt::print(stderr, "impnav: {}: {} runs blew up (status 3 in runs.csv)\n", o.spec, all.failed);
    return kExitRunFailed;
  }
  return kExitOk;
}

}  // namespace

void addSweepCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<SweepCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a sweep SPEC (grid, random samples, obstacle scenes, controller variants) "
               "on all cores; write runs.csv and aggregate.json");
  cmd->add_option("spec", opts->spec, "sweep SPEC YAML file (docs/sweeps.md)")->required();
  cmd->add_option("--out", opts->out, "output folder (default: out)");
  cmd->add_option("--threads", opts->threads,
                  "worker threads (default: the SPEC's threads, else every core)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--seed", opts->seed, "seed of the scenes and random samples, 0 to 2^64 - 1 "
                                        "(default: the SPEC's seed, else 0)");
  cmd->add_flag("--keep-runs", opts->keep_runs,
                "also write every run's trajectory.csv and summary.json under DIR/runs/");
  cmd->add_flag("--quiet", opts->quiet, "no progress bar or summary table");
  cmd->callback([opts, &status]() { status = sweepCommand(*opts); });
}

}  // namespace impnav::cli
