// A scenario: one YAML file of shared/spec/scenario.md, loaded, validated and resolved.
//
// Everything is checked at load time (types, domains, unknown keys, dimensions, reachability of
// the start and the target, joint limits, obstacles covering the start or the target); an error
// throws impnav::Error with "FILE: KEY: reason". A loaded Scenario can always start.
#pragma once

#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "impnav/control/obstacles.hpp"
#include "impnav/control/params.hpp"
#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"
#include "impnav/model/parameters.hpp"
#include "impnav/sim/integrators.hpp"

namespace impnav {

template <int N>
struct Scenario {
  std::string name;          // `name`, default: the file's stem
  std::string description;   // `description`
  std::string source;        // the file it came from ("" when built in code)

  ArmParameters<N> arm;      // the plant: `robot` (model + overrides)

  Vec<N> start_q = Vec<N>::Zero();  // resolved start joints [rad] (IK when `start` is a point)
  Vec<N> start_x = Vec<N>::Zero();  // the start tool point [m]
  Target<N> target;                 // `target`
  std::vector<Obstacle<N>> obstacles;  // `obstacles`

  ControllerParams controller;      // `controller`

  double dt = 0.004;                // `simulation.dt` [s]
  double duration = 15.0;           // `simulation.duration` [s]
  Integrator integrator = Integrator::euler;  // `simulation.integrator`
  int record_every = 1;             // `simulation.record_every`: write every k-th step

  double tolerance = 0.002;         // `success.tolerance` [m]
};

using AnyScenario = std::variant<Scenario<2>, Scenario<3>>;

// Loads and validates one file. Throws impnav::Error("<file>: <key>: <reason>").
AnyScenario loadScenario(const std::filesystem::path& file);

// Same, from YAML text; `origin` names it in messages (and gives the default name).
AnyScenario parseScenario(const std::string& yaml_text, const std::string& origin);

}  // namespace impnav
