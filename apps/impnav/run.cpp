// `impnav run FILE... --out DIR`: load every scenario first (a bad one writes nothing), check
// that every DIR/<name> may be replaced (only an earlier impnav run, unless --force; never an
// input), then run each, writing DIR/<name>/. Exit 0 when every run reached its end, 3 when one
// blew up, 130 when interrupted (SIGINT, SIGTERM: the run in progress is discarded, finished ones
// are kept).
#include <sys/statvfs.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/interrupt.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/run.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "impnav/sim/simulate.hpp"
#include "progress.hpp"

namespace impnav::cli {
namespace {

namespace fs = std::filesystem;

struct RunCommandOptions {
  std::vector<std::string> files;
  std::string out = "out";
  bool no_plots = false;
  bool quiet = false;
  bool force = false;
};

// Beyond this a word is said before the run starts [bytes].
constexpr std::uint64_t kLargeCsvBytes = 1'000'000'000;

std::string sizeText(double bytes) {
  if (bytes >= 1e9) return fmt::format("{:.1f} GB", bytes / 1e9);
  return fmt::format("{:.0f} MB", bytes / 1e6);
}

// Free space where `out` is or will be created [bytes], if known.
std::optional<double> freeBytes(fs::path out) {
  std::error_code ec;
  out = fs::absolute(out, ec);
  while (!out.empty() && !fs::exists(out, ec) && out != out.parent_path()) out = out.parent_path();
  struct statvfs st {};
  if (::statvfs(out.c_str(), &st) != 0) return std::nullopt;
  return static_cast<double>(st.f_bavail) * static_cast<double>(st.f_frsize);
}

// A word on stderr before a run that writes a trajectory.csv of gigabytes.
void warnLargeOutput(const AnyScenario& any, const std::string& out) {
  std::visit(
      [&](const auto& sc) {
        const int n = scenarioDof(any);
        const long rows = recordedRows(sc);
        bool orientation = false;
        if constexpr (std::is_same_v<std::decay_t<decltype(sc)>, ChainScenario>)
          orientation = sc.target_orientation.has_value();
        const std::uint64_t bytes =
            expectedTrajectoryBytes(n, !sc.obstacles.empty(), rows, orientation);
        if (bytes < kLargeCsvBytes) return;
        std::string free_text;
        if (const auto free = freeBytes(fs::path(out)))
          free_text = fmt::format("; {} free there{}", sizeText(*free),
                                  *free < static_cast<double>(bytes) ? ": NOT ENOUGH" : "");
        fmt::print(stderr,
                   "impnav: {}: note: trajectory.csv will hold {} rows, about {} (record_every "
                   "{}; raise simulation.record_every to write fewer){}\n",
                   sc.name, rows, sizeText(static_cast<double>(bytes)), sc.record_every,
                   free_text);
      },
      any);
}

int runCommand(const RunCommandOptions& o) {
  std::vector<AnyScenario> scenarios;
  std::set<std::string> names;
  for (const std::string& f : o.files) {
    scenarios.push_back(loadScenario(f));
    const std::string name = scenarioName(scenarios.back());
    if (!names.insert(name).second)
      throw Error(fmt::format("{}: name: another scenario given is also named '{}'; runs would "
                              "overwrite each other in {}/{}", f, name, o.out, name));
  }
  // Every DIR/<name> is checked before anything runs: one that may not be replaced (not an
  // earlier impnav run, or holding a scenario file) is bad input and nothing is written.
  const std::vector<fs::path> inputs(o.files.begin(), o.files.end());
  RunOptions check;
  check.force = o.force;
  check.inputs = inputs;
  for (const AnyScenario& sc : scenarios)
    checkRunFolderReplaceable(fs::path(o.out) / scenarioName(sc), scenarioName(sc), check);
  // Runs that can start but will not do what they look like (even with --quiet).
  for (const AnyScenario& sc : scenarios)
    for (const std::string& w : scenarioWarnings(sc))
      fmt::print(stderr, "impnav: {}: warning: {}\n", scenarioName(sc), w);

  // Ctrl-C or a kill: the run in progress stops, its temporary folder goes, finished runs stay.
  installInterruptHandlers();
  int status = kExitOk;
  std::vector<std::string> finished;
  for (const AnyScenario& sc : scenarios) {
    const std::string name = scenarioName(sc);
    if (interruptRequested()) break;
    warnLargeOutput(sc, o.out);
    ProgressLine line(name, !o.quiet);
    RunOptions ro;
    ro.plots = !o.no_plots;
    ro.plot = defaultPlotter();
    ro.progress = [&line](double f) { line.update(f); };
    ro.force = o.force;
    ro.inputs = inputs;
    ro.stop = [] { return interruptRequested(); };
    RunOutcome r;
    try {
      r = runScenario(sc, o.out, ro);
    } catch (const Interrupted& e) {
      line.finish();
      throw Interrupted(fmt::format("{}{}", e.what(),
                                    finished.empty() ? std::string()
                                                     : "; finished runs kept: " +
                                                           fmt::format("{}", fmt::join(finished, ", "))));
    }
    line.finish();
    for (const std::string& note : r.notes) fmt::print(stderr, "impnav: note: {}\n", note);
    finished.push_back(r.dir.string());
    if (r.status != 0) {
      fmt::print(stderr, "impnav: {}: the run stopped: {}\n", name, r.error);
      status = kExitRunFailed;
    } else if (!o.quiet) {
      const std::string how =
          r.reached ? fmt::format("reached the target at t = {:g} s", *r.time_to_reach)
                    : fmt::format("did NOT reach the target (final error {:.3g} m)", r.final_error);
      const std::string stops =
          r.joint_stop_steps > 0
              ? fmt::format(", joints on their stops in {} steps", r.joint_stop_steps)
              : std::string();
      const std::string speeds =
          r.joint_speed_limit_steps > 0 && r.max_joint_speed_ratio
              ? fmt::format(", joint speeds over their limits in {} steps (peak {:.3g} x the "
                            "limit of {})",
                            r.joint_speed_limit_steps, *r.max_joint_speed_ratio,
                            r.max_joint_speed_joint)
              : std::string();
      fmt::print(stderr, "{}: done, {}{}{} -> {}\n", name, how, stops, speeds, r.dir.string());
    }
  }
  if (interruptRequested() && finished.size() < scenarios.size())
    throw Interrupted(fmt::format("stopped before the next run; finished runs kept: {}",
                                  fmt::join(finished, ", ")));
  return status;
}

}  // namespace

void addRunCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<RunCommandOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run scenario files, one output folder each");
  cmd->add_option("files", opts->files, "scenario YAML files")->required();
  cmd->add_option("--out", opts->out, "output folder (default: out)");
  cmd->add_flag("--no-plots", opts->no_plots, "write only trajectory.csv and summary.json");
  cmd->add_flag("--quiet", opts->quiet, "no progress or done lines");
  cmd->add_flag("--force", opts->force,
                "replace DIR/<name> even when it is not an earlier impnav run (never an input)");
  cmd->callback([opts, &status]() { status = runCommand(*opts); });
}

}  // namespace impnav::cli
