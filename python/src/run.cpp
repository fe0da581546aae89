// impnav.run and impnav.sweep (python/impnav/__init__.py wraps these): the library's runScenario
// (io/run.hpp) and Sweep (sweep/sweep.hpp), the code behind `impnav run` and `impnav sweep`, so
// the files they write are those of the CLI. Any scenario the loader takes runs (whatever
// AnyScenario holds). The GIL is released while they run.
#include <charconv>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/run.hpp"
#include "impnav/report/plot.hpp"
#include "impnav/sweep/sweep.hpp"

namespace impnav::python {
namespace {

py::dict runScenarioInto(const py::object& source, const std::string& out, bool plots, bool force) {
  const AnyScenario scenario = scenarioFrom(source);
  RunOptions ro;
  ro.force = force;
  ro.plots = plots;
  // As the CLI: pictures that cannot be drawn are a warning; the run's data are kept.
  std::string plot_warning;
  if (plots)
    ro.plot = [&plot_warning](const std::filesystem::path& dir, const std::filesystem::path& final_dir) {
      try {
        plotRun(dir);
      } catch (const Error& e) {
        std::string why = e.what();
        for (std::size_t at; (at = why.find(dir.string())) != std::string::npos;)
          why.replace(at, dir.string().size(), final_dir.string());
        plot_warning = fmt::format("no pictures for {}: {}", final_dir.string(), why);
      }
    };
  RunOutcome r;
  {
    py::gil_scoped_release release;
    r = runScenario(scenario, out, ro);
  }
  if (!plot_warning.empty() && PyErr_WarnEx(PyExc_RuntimeWarning, plot_warning.c_str(), 1) != 0)
    throw py::error_already_set();
  py::dict d;
  d["name"] = r.name;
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

// trajectory.csv (docs/outputs.md) by column: numbers as float64 arrays (an empty cell is NaN),
// the text columns `mode` and `flags` as lists of str.
py::dict readTrajectory(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw Error(fmt::format("{}: cannot read", path));
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  std::string_view rest(text);
  const auto nextLine = [&rest]() {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    return line;
  };
  std::vector<std::string> names;
  for (std::string_view header = nextLine(); !header.empty();) {
    const std::size_t comma = header.find(',');
    names.emplace_back(header.substr(0, comma));
    header = comma == std::string_view::npos ? std::string_view() : header.substr(comma + 1);
  }
  const std::size_t nc = names.size();
  std::vector<bool> is_text(nc);
  for (std::size_t c = 0; c < nc; ++c) is_text[c] = names[c] == "mode" || names[c] == "flags";
  std::vector<std::vector<double>> numbers(nc);
  std::vector<std::vector<std::string>> words(nc);
  long row = 1;
  while (!rest.empty()) {
    std::string_view line = nextLine();
    ++row;
    if (line.empty()) continue;
    for (std::size_t c = 0; c < nc; ++c) {
      const std::size_t comma = line.find(',');
      if (comma == std::string_view::npos && c + 1 < nc)
        throw Error(fmt::format("{}: line {}: expected {} columns", path, row, nc));
      const std::string_view cell = line.substr(0, comma);
      line = comma == std::string_view::npos ? std::string_view() : line.substr(comma + 1);
      if (is_text[c]) {
        words[c].emplace_back(cell);
      } else if (cell.empty()) {
        numbers[c].push_back(std::numeric_limits<double>::quiet_NaN());
      } else {
        double v = 0.0;
        const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (r.ec != std::errc() || r.ptr != cell.data() + cell.size())
          throw Error(fmt::format("{}: line {}: column {}: not a number: {}", path, row, names[c],
                                  std::string(cell)));
        numbers[c].push_back(v);
      }
    }
  }
  py::dict d;
  for (std::size_t c = 0; c < nc; ++c) {
    if (is_text[c]) {
      d[py::str(names[c])] = py::cast(words[c]);
    } else {
      py::array_t<double> a(static_cast<py::ssize_t>(numbers[c].size()));
      std::copy(numbers[c].begin(), numbers[c].end(), a.mutable_data());
      d[py::str(names[c])] = a;
    }
  }
  return d;
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("run_into", &runScenarioInto, py::arg("source"), py::arg("out"), py::arg("plots") = false,
        py::arg("force") = false,
        "Runs one scenario into out/<name>/ as `impnav run` does (trajectory.csv, summary.json, "
        "pictures when plots); returns {name, dir, status, error}. impnav.run() reads them back.");
  m.def("read_trajectory_columns", &readTrajectory, py::arg("path"),
        "trajectory.csv by column: float64 arrays (empty cells NaN); mode and flags as lists of str.");
  m.def("sweep_into", &sweepInto, py::arg("spec"), py::arg("out"), py::arg("threads") = py::none(),
        py::arg("seed") = py::none(), py::arg("keep_runs") = false,
        "Runs a sweep SPEC into out/ as `impnav sweep` does (runs.csv, aggregate.json); returns "
        "{name, runs, invalid, failed, first_invalid_error, wall_s, threads}.");
}

}  // namespace impnav::python
