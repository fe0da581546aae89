// impnav.run and impnav.sweep (python/impnav/__init__.py wraps these): the library's runScenario
// (io/run.hpp) and Sweep (sweep/sweep.hpp), the code behind `impnav run` and `impnav sweep`, so
// the files they write are those of the CLI. Any scenario the loader takes runs (whatever
// AnyScenario holds). The GIL is released while they run.
#include <optional>
#include <string>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/run.hpp"
#include "impnav/report/plot.hpp"
#include "impnav/sweep/sweep.hpp"

namespace impnav::python {
namespace {

std::string scenarioName(const AnyScenario& s) {
  return std::visit([](const auto& sc) { return sc.name; }, s);
}

py::dict runScenarioInto(const py::object& source, const std::string& out, bool plots, bool force) {
  const AnyScenario scenario = scenarioFrom(source);
  RunOptions ro;
  ro.force = force;
  ro.plots = plots;
  if (plots) ro.plot = [](const std::filesystem::path& dir, const std::filesystem::path&) { plotRun(dir); };
  RunOutcome r;
  {
    py::gil_scoped_release release;
    r = runScenario(scenario, out, ro);
  }
  py::dict d;
  d["name"] = r.name.empty() ? scenarioName(scenario) : r.name;
  d["dir"] = r.dir.string();
  d["status"] = r.status;
  d["error"] = r.error;
  return d;
}

py::dict sweepInto(const py::object& spec, const std::string& out, std::optional<int> threads,
                   std::optional<std::uint64_t> seed, bool keep_runs) {
  SweepOptions so;
  if (threads) {
    if (*threads < 1 || *threads > 1024)
      throw Error(fmt::format("--threads: {} not in range [1 - 1024]", *threads));
    so.threads = *threads;
  }
  so.seed = seed;
  if (keep_runs) so.keep_runs_dir = std::filesystem::path(out) / "runs";
  const std::optional<std::string> text = yamlText(spec);
  const Sweep sweep = text ? Sweep::parse(*text, "sweep", so)
                           : Sweep::load(py::str(py::module_::import("os").attr("fspath")(spec)).cast<std::string>(), so);
  SweepResult result;
  {
    py::gil_scoped_release release;
    result = sweep.runInto(out);
  }
  py::dict d;
  d["name"] = sweep.name();
  d["runs"] = result.stats.runs;
  d["invalid"] = result.stats.invalid;
  d["failed"] = result.stats.failed;
  d["first_invalid_error"] = result.first_invalid_error;
  d["wall_s"] = result.wall_s;
  d["threads"] = result.threads;
  return d;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("run_into", &runScenarioInto, py::arg("source"), py::arg("out"), py::arg("plots") = false,
        py::arg("force") = false,
        "Runs one scenario into out/<name>/ as `impnav run` does (trajectory.csv, summary.json, "
        "pictures when plots); returns {name, dir, status, error}. impnav.run() reads them back.");
  m.def("sweep_into", &sweepInto, py::arg("spec"), py::arg("out"), py::arg("threads") = py::none(),
        py::arg("seed") = py::none(), py::arg("keep_runs") = false,
        "Runs a sweep SPEC into out/ as `impnav sweep` does (runs.csv, aggregate.json); returns "
        "{name, runs, invalid, failed, first_invalid_error, wall_s, threads}.");
}

}  // namespace impnav::python
