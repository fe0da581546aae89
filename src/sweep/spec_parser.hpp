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
#include "impnav/io/yaml_reader.hpp"
#include "spec_reader.hpp"

namespace impnav::sweep_detail {

class SpecParser {
 public:
  SpecParser(const yaml::Reader& r, Sweep::Impl& p, const SweepOptions& options)
      : r_(r), p_(p), options_(options) {}
  // Fills the plan from the SPEC's top mapping. Throws impnav::Error.
  void parse(const YAML::Node& top);

 private:
  // spec.cpp
  void readHeader(const yaml::Map& top);  // name, description, seed, threads, stuck
  void readBase(const yaml::Map& top);
  void readVariants(const yaml::Map& top);
  void readVariant(const yaml::Value& v);
  void readScenes(const yaml::Map& top);
  void readGrid(const yaml::Map& top);
  void checkRunCount(const yaml::Map& top);  // and sets the grid's size
  // The key path of a swept key (an entry of grid or random); a SPEC error if it is none, or if
  // it would change what a sweep keeps fixed (the names, the arm).
  Path sweptPath(const yaml::Value& entry, const std::string& key) const;
  // Every value swept at `path` keeps the base's arm (robot.model cannot be swept).
  void checkSameArm(const yaml::Value& where, const Path& path,
                    const std::vector<YAML::Node>& values) const;
  // A dry run of `value` at `path` on the base (with the first scene): a typo or an impossible
  // path is a SPEC error at `where`, not a thousand invalid runs.
  void dryRun(const yaml::Value& where, const Path& path, const YAML::Node& value) const;

  // samples.cpp
  void readRandom(const yaml::Map& top);
  SampleKey readRandomKey(const yaml::Value& entry, const std::string& key) const;
  void readRange(const yaml::Value& u, bool log, SampleKey& k) const;
  Columns sampleColumns(const SampleKey& k) const;

  const yaml::Reader& r_;
  Sweep::Impl& p_;
  const SweepOptions& options_;
  YAML::Node base_;                     // the base scenario's tree (name: base)
  std::optional<AnyScenario> base_sc_;  // ... parsed
  std::vector<Columns> random_columns_, grid_columns_;
};

}  // namespace impnav::sweep_detail
