// `impnav sweep SPEC.yaml --out DIR [--threads N] [--seed S] [--keep-runs]`: plan every run
// (a bad SPEC writes nothing, exit 2), run them on all cores, write DIR/runs.csv,
// DIR/aggregate.json (and DIR/scenes.json). Exit 0, or 3 when a run blew up (docs/sweeps.md).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/sweep/sweep.hpp"
#include "progress.hpp"

namespace impnav::cli {
namespace {

struct SweepCommandOptions {
  std::string spec;
  std::string out = "out";
  int threads = 0;
  std::optional<std::uint64_t> seed;
  bool keep_runs = false;
  bool quiet = false;
};

std::string rate(const std::optional<double>& r) {
  return r ? fmt::format("{:5.1f}%", 100.0 * *r) : std::string("    - ");
}

int sweepCommand(const SweepCommandOptions& o) {
  SweepOptions so;
  so.threads = o.threads;
  so.seed = o.seed;
  if (o.keep_runs) so.keep_runs_dir = std::filesystem::path(o.out) / "runs";
  const Sweep sweep = Sweep::load(o.spec, so);

  SweepResult result;
  {
    ProgressLine line(fmt::format("{}: {} runs on {} thread{}", sweep.name(), sweep.runCount(),
                                  sweep.threads(), sweep.threads() == 1 ? "" : "s"),
                      !o.quiet);
    result = sweep.run([&line](std::size_t done, std::size_t total) {
      line.update(total ? static_cast<double>(done) / static_cast<double>(total) : 1.0);
    });
    line.finish();
  }
  sweep.write(result, o.out);

  const SweepStats all = computeSweepStats(result.outcomes);
  if (!o.quiet) {
    fmt::print(stderr, "{}: {} runs in {:.2f} s on {} thread{} ({:.0f} episodes/s) -> {}\n",
               sweep.name(), all.runs, result.wall_s, result.threads,
               result.threads == 1 ? "" : "s",
               result.wall_s > 0 ? static_cast<double>(all.valid) / result.wall_s : 0.0, o.out);
    fmt::print(stderr, "  {:<20} {:>6} {:>7} {:>7} {:>7} {:>8} {:>8}\n", "variant", "runs",
               "success", "collide", "trap", "t_reach", "wall s");
    const std::size_t per =
        result.outcomes.size() / std::max<std::size_t>(sweep.variants().size(), 1);
    for (std::size_t v = 0; v < sweep.variants().size(); ++v) {
      const SweepStats s = computeSweepStats(
          std::span<const SweepOutcome>(result.outcomes.data() + v * per, per));
      fmt::print(stderr, "  {:<20} {:>6} {:>7} {:>7} {:>7} {:>8} {:>8.2f}\n", sweep.variants()[v],
                 s.runs, rate(s.success_rate), rate(s.collision_rate), rate(s.trap_rate),
                 s.mean_time_to_reach ? fmt::format("{:.2f} s", *s.mean_time_to_reach) : "-",
                 v < result.variant_wall_s.size() ? result.variant_wall_s[v] : 0.0);
    }
  }
  if (all.invalid > 0) {
    const auto first = std::find_if(result.outcomes.begin(), result.outcomes.end(),
                                    [](const SweepOutcome& x) { return x.status == 2; });
    fmt::print(stderr, "impnav: {}: {} of {} runs have an invalid scenario and were not run "
                       "(status 2 in runs.csv); the first: run {}: {}\n",
               o.spec, all.invalid, all.runs, first - result.outcomes.begin(), first->error);
  }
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
  cmd->add_option("--seed", opts->seed, "seed of the scenes and random samples (default: the "
                                        "SPEC's seed, else 0)");
  cmd->add_flag("--keep-runs", opts->keep_runs,
                "also write every run's trajectory.csv and summary.json under DIR/runs/");
  cmd->add_flag("--quiet", opts->quiet, "no progress bar or summary table");
  cmd->callback([opts, &status]() { status = sweepCommand(*opts); });
}

}  // namespace impnav::cli
