// `impnav run FILE... --out DIR`: load every scenario first (a bad one writes nothing), then run
// each, writing DIR/<name>/. Exit 0 when every run reached its end, 3 when one blew up.
#include <unistd.h>

#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/run.hpp"
#include "impnav/io/scenario.hpp"
#include "progress.hpp"

namespace impnav::cli {
namespace {

struct RunCommandOptions {
  std::vector<std::string> files;
  std::string out = "out";
  bool no_plots = false;
  bool quiet = false;
};

std::string scenarioName(const AnyScenario& s) {
  return std::visit([](const auto& sc) { return sc.name; }, s);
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
  int status = kExitOk;
  for (const AnyScenario& sc : scenarios) {
    const std::string name = scenarioName(sc);
    ProgressLine line(name, !o.quiet);
    RunOptions ro;
    ro.plots = !o.no_plots;
    ro.plot = defaultPlotter();
    ro.progress = [&line](double f) { line.update(f); };
    const RunOutcome r = runScenario(sc, o.out, ro);
    line.finish();
    if (r.status != 0) {
      fmt::print(stderr, "impnav: {}: the run stopped: {}\n", name, r.error);
      status = kExitRunFailed;
    } else if (!o.quiet) {
      fmt::print(stderr, "{}: done -> {}\n", name, r.dir.string());
    }
  }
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
  cmd->callback([opts, &status]() { status = runCommand(*opts); });
}

}  // namespace impnav::cli
