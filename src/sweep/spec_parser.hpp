// Reading a sweep SPEC into the plan (Sweep::Impl), in the order the SPEC's blocks depend on
// each other: the header keys, the base, the variants, the scenes, the random samples, the grid.
// Every swept key is tried on the base before anything runs (dryRun).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "impnav/io/scenario.hpp"
#include "impnav/sweep/sweep.hpp"
#include "key_path.hpp"
#include "plan.hpp"
#include "spec_reader.hpp"

namespace impnav::sweep_detail {

// A key under `random:` and its distribution.
struct RandomKey {
  std::string key;
  Path path;
  enum class Kind { uniform, log_uniform, choice } kind = Kind::uniform;
  std::vector<double> lo, hi;  // uniform / log_uniform, per component
  bool vector = false;         // [[lo...], [hi...]]
  YAML::Node choices;          // choice (only read while planning)
};

class SpecParser {
 public:
  SpecParser(const SpecReader& r, Sweep::Impl& p, const SweepOptions& options)
      : r_(r), p_(p), options_(options) {}
  // Fills the plan from the SPEC's top mapping. Throws impnav::Error.
  void parse(const YAML::Node& top);

 private:
  // spec.cpp
  void readHeader(const YAML::Node& top);  // name, description, seed, threads, stuck
  void readBase(const YAML::Node& top);
  void readVariants(const YAML::Node& top);
  void readVariant(const YAML::Node& v, std::size_t i);
  void readScenes(const YAML::Node& top);
  void readGrid(const YAML::Node& top);
  void checkRunCount(const YAML::Node& top) const;
  void expandGrid();
  // The key path of a swept key (under `parent`: grid or random); a SPEC error if it is none.
  Path sweptPath(const YAML::Node& key, const std::string& parent) const;
  // A dry run of `value` at `path` on the base (with the first scene): a typo or an impossible
  // path is a SPEC error at `where`, not a thousand invalid runs.
  void dryRun(const YAML::Node& where, const std::string& spec_path, const Path& path,
              const YAML::Node& value) const;

  // samples.cpp
  void readRandom(const YAML::Node& top);
  RandomKey readRandomKey(const YAML::Node& key, const YAML::Node& distribution) const;
  void readRange(const YAML::Node& d, const std::string& kp, RandomKey& k) const;
  std::vector<std::vector<YAML::Node>> drawSamples() const;
  void expandSamples(const YAML::Node& top);

  const SpecReader& r_;
  Sweep::Impl& p_;
  const SweepOptions& options_;
  YAML::Node base_;                     // the base scenario's tree (name: base)
  std::optional<AnyScenario> base_sc_;  // ... parsed
  std::vector<RandomKey> random_;
  long samples_ = 1;
  std::vector<Columns> random_columns_;
  std::vector<Path> grid_paths_;
  std::vector<std::vector<YAML::Node>> grid_values_;
  std::vector<Columns> grid_columns_;
};

}  // namespace impnav::sweep_detail
