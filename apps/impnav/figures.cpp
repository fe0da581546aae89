// `impnav figures [--out DIR]`: runs every scenario of the thesis-figures manifest
// (scenarios/figures.yaml, docs/report.md) into DIR/runs/<name>/, draws the pictures and
// the overlays, and writes DIR/index.html. Every scenario is loaded before anything runs (a bad
// one: exit 2, nothing written). Exit 0 when every run reached its end, even if a claim fails
// (the report says so); 3 if a run blew up; 2 on bad input (including a check naming a field
// that summary.json does not have).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/run.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/report/report.hpp"
#include "progress.hpp"

namespace impnav::cli {
namespace {

namespace fs = std::filesystem;

struct FiguresOptions {
  std::string out = "figures";
  std::string manifest;
  std::vector<std::string> only;
  bool report_only = false;
  bool skip_missing = false;
  bool quiet = false;
};

// The bundled scenarios: the source tree when it is there (a build tree), else the installed
// copy.
fs::path scenariosDir() {
  std::error_code ec;
  const fs::path source = IMPNAV_SOURCE_SCENARIOS;
  if (fs::is_directory(source / "thesis", ec)) return source;
  return IMPNAV_INSTALL_SCENARIOS;
}

// The figures asked for (all, or those of --only) and every run they need, including the runs
// their checks compare with.
Manifest select(const Manifest& all, const std::vector<std::string>& only) {
  if (only.empty()) return all;
  Manifest m = all;
  m.figures.clear();
  for (const std::string& id : only) {
    bool found = false;
    for (const FigureSpec& f : all.figures)
      if (f.id == id) {
        m.figures.push_back(f);
        found = true;
      }
    if (!found) {
      std::vector<std::string> ids;
      for (const FigureSpec& f : all.figures) ids.push_back(f.id);
      throw Error(fmt::format("--only: no figure '{}' in {} (figures: {})", id,
                              all.file.string(), fmt::join(ids, ", ")));
    }
  }
  return m;
}


int figuresCommand(const FiguresOptions& o) {
  const fs::path manifest_file =
      o.manifest.empty() ? scenariosDir() / "figures.yaml" : fs::path(o.manifest);
  const Manifest full = loadManifest(manifest_file);
  Manifest manifest = select(full, o.only);
  const fs::path out = o.out;
  const fs::path runs_root = out / "runs";
  const fs::path scenario_dir = full.scenario_dir;
  // Also the runs a selected figure's checks compare with (a check's `value: {run: ...}`).
  const std::vector<std::string> needed = manifest.allRuns();

  int status = kExitOk;
  if (!o.report_only) {
    // Load every scenario first: a bad file stops everything before anything is written.
    std::vector<std::pair<std::string, AnyScenario>> scenarios;
    std::vector<std::string> missing;
    for (const std::string& run : needed) {
      const fs::path file = scenario_dir / (run + ".yaml");
      std::error_code ec;
      if (!fs::exists(file, ec)) {
        missing.push_back(file.string());
        continue;
      }
      AnyScenario sc = loadScenario(file);
      if (scenarioName(sc) != run)
        throw Error(fmt::format("{}: name: '{}' differs from the file's stem '{}', which the "
                                "manifest uses as the run folder name", file.string(),
                                scenarioName(sc), run));
      scenarios.emplace_back(run, std::move(sc));
    }
    if (!missing.empty() && !o.skip_missing) {
      throw Error(fmt::format("{}: {} scenario file(s) the manifest lists are missing (run with "
                              "--skip-missing to report them as not run):\n  {}",
                              manifest_file.string(), missing.size(),
                              fmt::join(missing, "\n  ")));
    }
    for (const std::string& f : missing)
      fmt::print(stderr, "impnav: warning: {}: no such scenario, reported as not run\n", f);

    std::size_t k = 0;
    for (const auto& [run, sc] : scenarios) {
      ++k;
      ProgressLine line(fmt::format("[{}/{}] {}", k, scenarios.size(), run), !o.quiet);
      RunOptions ro;
      ro.plots = true;
      ro.plot = defaultPlotter();
      ro.progress = [&line](double f) { line.update(f); };
      const RunOutcome r = runScenario(sc, runs_root, ro);
      line.finish();
      if (r.status != 0) {
        fmt::print(stderr, "impnav: {}: the run stopped: {}\n", run, r.error);
        status = kExitRunFailed;
      } else if (!o.quiet) {
        fmt::print(stderr, "[{}/{}] {}: done\n", k, scenarios.size(), run);
      }
    }
  }

  ReportOptions ro;
  ro.command = "impnav figures --out " + out.string();
  const ReportSummary s = writeReport(manifest, runs_root, out, ro);
  for (const std::string& w : s.warnings) fmt::print(stderr, "impnav: warning: {}\n", w);
  for (const std::string& e : s.manifest_errors) fmt::print(stderr, "impnav: error: {}\n", e);
  std::error_code ec;
  const fs::path index = fs::absolute(s.index, ec).lexically_normal();
  fmt::print("{} of {} figures reproduced; open the report: file://{}\n", s.figures_passed,
             manifest.figures.size(), index.string());
  if (!s.manifest_errors.empty()) return kExitBadInput;
  return status;
}

}  // namespace

void addFiguresCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<FiguresOptions>();
  CLI::App* cmd = app.add_subcommand(
      "figures", "Run the thesis' figures and write the report DIR/index.html");
  cmd->add_option("--out", opts->out, "report folder (default: figures); runs go to DIR/runs");
  cmd->add_option("--manifest", opts->manifest,
                  "figures manifest (default: the bundled scenarios/figures.yaml)");
  cmd->add_option("--only", opts->only, "only these figure ids (and the runs they compare with)");
  cmd->add_flag("--report-only", opts->report_only,
                "do not run anything: rewrite the report from the runs already in DIR/runs");
  cmd->add_flag("--skip-missing", opts->skip_missing,
                "report the manifest's scenarios that have no file as not run, instead of "
                "refusing to start");
  cmd->add_flag("--quiet", opts->quiet, "no progress lines");
  cmd->callback([opts, &status]() { status = figuresCommand(*opts); });
}

}  // namespace impnav::cli
