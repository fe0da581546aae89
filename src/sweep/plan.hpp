// The plan of a sweep (Sweep::Impl): everything Sweep::parse decided, from which each run's
// scenario is built. A run is (variant, grid point, sample, scene), numbered with the variant
// slowest and the scene fastest; its scenario is the base's YAML tree with the scene's, the
// sample's and the grid point's edits applied and the variant's overlay merged on top.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sweep/sweep.hpp"
#include "key_path.hpp"

namespace impnav::sweep_detail {

inline constexpr double kMaxRuns = 1e7;

// Lambdas joined into one overload set (visitScenario's callers: one for a chain, one for N).
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
// Debian 12's clang 14 has no aggregate deduction (P1816): the guide says it.
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

// The one place that tells the kinds of scenario apart: calls `f(scenario, std::integral_constant<
// int, N>{})` with N the task-space coordinates (2 or 3) for a thesis arm, and `f(chain)` for an
// arm from a file (a URDF / MJCF or a bundled one; its tool point is 3-D).
template <class F>
decltype(auto) visitScenario(const AnyScenario& s, F&& f) {
  if (const auto* c = std::get_if<ChainScenario>(&s)) return f(*c);
  if (const auto* s2 = std::get_if<Scenario<2>>(&s)) return f(*s2, std::integral_constant<int, 2>{});
  return f(std::get<Scenario<3>>(s), std::integral_constant<int, 3>{});
}

// Which arm a scenario runs (a sweep runs one): its name (robot.model, or a file's stem), the
// coordinates of its tool point and its joints.
struct ArmOf {
  std::string name;
  int dof = 0;     // task-space coordinates (runs.csv's start_*, target_*)
  int joints = 0;
  bool chain = false;  // an arm from a file
  bool operator==(const ArmOf&) const = default;
};
ArmOf armOf(const AnyScenario& s);

template <int N>
std::vector<double> toStd(const Vec<N>& v) {
  return std::vector<double>(v.data(), v.data() + N);
}

// One column group of runs.csv for a swept key: its names and how a value splits into cells.
struct Columns {
  std::vector<std::string> names;
  bool components = false;  // a list of scalars, one cell each
};
Columns columnsFor(const std::string& key, const std::vector<YAML::Node>& values);
void appendCells(const Columns& c, const YAML::Node& v, std::vector<std::string>& cells);

// A value a swept key takes, as the run's edit (YAML text) and as runs.csv cells.
struct SweptValue {
  std::string yaml;
  std::vector<std::string> cells;
};

// A key under `grid:` and its values.
struct GridKey {
  Path path;
  std::vector<SweptValue> values;
};

// A key under `random:` and its distribution. A sample's values are drawn when its runs are
// built, sample i from its own stream (seed, sample, i): the plan holds no per-sample data, so a
// sweep of millions of samples takes no memory for them.
struct SampleKey {
  std::string key;
  Path path;
  enum class Kind { uniform, log_uniform, choice } kind = Kind::uniform;
  std::vector<double> lo, hi;        // uniform / log_uniform, per component
  bool vector = false;               // [[lo...], [hi...]]: a list, one cell per component
  std::vector<SweptValue> choices;   // choice
};

}  // namespace impnav::sweep_detail

namespace impnav {

struct Sweep::Impl {
  std::string origin, name, description;
  std::uint64_t seed = 0;
  int threads = 1;
  std::optional<std::filesystem::path> keep_runs_dir;

  std::string base_yaml;
  int dof = 3;
  std::string arm;  // the arm's name (robot.model)
  bool chain = false;  // an arm from a file: runs.csv adds final_rotation_error
  bool target_is_map = false;

  std::vector<std::string> variant_names;
  std::vector<std::string> variant_yaml;   // overlays
  std::vector<sweep_detail::GridKey> grid;           // the first key varies slowest
  std::size_t grid_points = 1;
  std::vector<sweep_detail::SampleKey> sample_keys;  // in the SPEC's order
  std::size_t sample_count = 1;
  std::vector<std::vector<sweep_detail::Edit>> scene_edits;
  std::vector<std::string> columns;
  bool has_grid = false, has_random = false, has_scenes = false;
  std::vector<SweepScene> scenes;
  double margin = 0.0;
  StuckCriterion stuck;
  double plan_s = 0.0;

  std::size_t G() const { return grid_points; }
  std::size_t R() const { return sample_count; }
  std::size_t S() const { return std::max<std::size_t>(scene_edits.size(), 1); }
  std::size_t V() const { return variant_names.size(); }
  std::size_t runs() const { return V() * G() * R() * S(); }

  struct Index {
    std::size_t v, g, r, s;
  };
  Index split(std::size_t run) const {
    Index ix;
    ix.s = run % S();
    run /= S();
    ix.r = run % R();
    run /= R();
    ix.g = run % G();
    ix.v = run / G();
    return ix;
  }

  std::string runName(std::size_t run) const;    // run000042-<variant>
  std::string runOrigin(std::size_t run) const;  // "<spec>: run 42 (run000042-<variant>)"

  // The run's scenario tree: base, scene, sample, grid point, variant, name.
  YAML::Node build(const YAML::Node& base, const std::vector<YAML::Node>& overlays,
                   std::size_t run) const;
  std::vector<YAML::Node> loadOverlays() const;
  std::vector<std::string> parameterValues(std::size_t run) const;
  // The edits and runs.csv cells of grid point g (plan.cpp) and of sample r (samples.cpp).
  void gridPoint(std::size_t g, std::vector<sweep_detail::Edit>* edits,
                 std::vector<std::string>* cells) const;
  void sample(std::size_t r, std::vector<sweep_detail::Edit>* edits,
              std::vector<std::string>* cells) const;

  // Runs everything (execution.cpp), handing each outcome to `sink` in run order.
  using RunSink = std::function<void(std::size_t, const SweepOutcome&)>;
  SweepResult stream(const RunSink& sink, const SweepControl& control) const;

  // runs.csv (outputs.cpp): the header line, and one run's row.
  std::string runsCsvHeader() const;
  void appendRunsCsvRow(fmt::memory_buffer& buf, std::size_t run, const SweepOutcome& o) const;
};

}  // namespace impnav
