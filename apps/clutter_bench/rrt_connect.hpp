// The planner baseline of the benchmark (docs/benchmark.md): OMPL's RRT-Connect (Debian
// libompl-dev) in joint space, from the problem's start posture to the IK posture of its target
// (the goal is given as joints: the planner gets more than the controllers, which get the tool
// point only), within the joint limits, with impnav's collision checker (bench/arm_collision.hpp)
// as the state validity checker (obstacles farther than `margin`, self pairs than `self_margin`)
// and OMPL's discrete motion validator at `resolution` (a fraction of the joint space's extent).
//
// It only plans: the path is not executed by a controller. Its "time to reach" is the time of the
// path at the joints' speed limits (no acceleration limit: a lower bound of any execution).
//
// Deterministic: the sampler is seeded from the problem's seed (a local seed, not OMPL's global
// one), and the planner stops on a budget of state-validity checks, not on a wall-clock limit; a
// wall-clock guard (max_seconds) stops runaway problems and is reported when it acts (then the
// result depends on the machine).
#pragma once

#include <cstdint>
#include <vector>

#include "impnav/bench/scene_families.hpp"

namespace impnav::clutter {

struct RrtSettings {
  long check_budget = 60000;   // state-validity checks, then the planner stops
  double max_seconds = 30.0;   // wall-clock guard [s]
  double margin = 0.01;        // [m]
  double self_margin = 0.002;  // [m]
  double resolution = 0.001;   // motion checking step, fraction of the space's extent
};

struct RrtOutcome {
  bool solved = false;          // an exact solution within the budget
  bool wall_limit = false;      // the wall-clock guard stopped it
  long checks = 0;              // state-validity checks used
  std::vector<ChainVec> path;   // the waypoints [rad] (solved)
  double plan_seconds = 0.0;    // the thread's CPU time for planning [s]
};

RrtOutcome planRrtConnect(const bench::BenchArm& arm, const bench::BenchProblem& problem,
                          const RrtSettings& settings);

}  // namespace impnav::clutter
