// A scenario as plain data: the arm, the start, the target, the obstacles, the controller and the
// simulation settings, resolved (start joints and start point both known). simulate() takes it;
// io/scenario.hpp loads one from a file (the only place that knows YAML); code may also build one
// by hand. The fields are those of docs/scenario-format.md.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "impnav/control/params.hpp"
#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"
#include "impnav/geometry/sphere.hpp"
#include "impnav/model/parameters.hpp"
#include "impnav/sim/chain_scenario.hpp"
#include "impnav/sim/integrators.hpp"

namespace impnav {

template <int N>
struct Scenario {
  std::string name;          // `name`, default: the file's stem
  std::string description;   // `description`
  std::string source;        // the file it came from ("" when built in code)

  ArmParameters<N> arm;      // the plant: `robot` (model + overrides)
  // `robot.joint_stops`: the plant's joints stop mechanically at the joint limits (an inelastic
  // stop, sim/integrators.hpp applyJointStops); false lets them pass (the thesis' simulation).
  bool joint_stops = true;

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

// The thesis arms (planar2, elbow3) and an arm from a file (sim/chain_scenario.hpp).
using AnyScenario = std::variant<Scenario<2>, Scenario<3>, ChainScenario>;

// The number of joints of the scenario's arm.
inline int scenarioDof(const AnyScenario& s) {
  if (const auto* c = std::get_if<ChainScenario>(&s)) return c->dof();
  return std::holds_alternative<Scenario<2>>(s) ? 2 : 3;
}

// The scenario's name (its run folder).
inline const std::string& scenarioName(const AnyScenario& s) {
  return std::visit([](const auto& x) -> const std::string& { return x.name; }, s);
}

}  // namespace impnav
