// Random obstacle scenes (the SPEC's `scenes:` block, docs/sweeps.md): each scene drawn from its
// own random stream (seed, scene, i), checked against the base scenario, all before any run.
#pragma once

#include <limits>
#include <optional>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "impnav/io/scenario.hpp"
#include "plan.hpp"
#include "impnav/io/yaml_reader.hpp"
#include "spec_reader.hpp"

namespace impnav::sweep_detail {

inline constexpr int kDefaultAttempts = 1000;
// Scenes are generated and kept before any run (scenes.json lists them): at most this many.
inline constexpr int kMaxScenes = 100000;

struct SceneSpec {
  long count = 0;
  long min_obstacles = 1, max_obstacles = 1;
  double min_radius = 0.05, max_radius = 0.05;
  std::optional<double> lateral;  // [m]; default: half of each obstacle's radius
  double along_lo = 0.25, along_hi = 0.75;
  std::optional<double> margin;
  long attempts = kDefaultAttempts;
  bool endpoints = false;
  std::vector<double> region_min, region_max;  // empty: the arm's reach
  double min_distance = 0.0, max_distance = std::numeric_limits<double>::infinity();
  double joint_margin = 0.1;
  double min_singular_value = 0.05;
};

// Reads the `scenes:` block `s` for an arm of `dof` coordinates.
SceneSpec readSceneSpec(const yaml::Reader& r, const yaml::Value& s, int dof);

// The default margin: the largest repulsion range of the base and the variants (p.variant_yaml),
// plus the success tolerance.
double defaultSceneMargin(const YAML::Node& base, const Sweep::Impl& p);

// Draws every scene (in parallel, on p.threads) into p.scenes and p.scene_edits; a scene that
// cannot be drawn in `sp.attempts` is a SPEC error at `s` naming it and the last reason.
void generateScenes(const yaml::Reader& r, const yaml::Value& s, const SceneSpec& sp,
                    const AnyScenario& base, Sweep::Impl& p);

}  // namespace impnav::sweep_detail
