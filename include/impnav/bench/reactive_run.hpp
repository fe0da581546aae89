// The reactive methods of the benchmark (docs/benchmark.md) run on one problem
// (scene_families.hpp) in closed loop, the plant being the arm's exact rigid-body model:
//   whole_arm        impnav's controller for an arm from a file, run as a ChainScenario by the
//                    chain simulation (sim/chain_simulate.hpp: chain impedance + whole-arm
//                    repulsion on every link shape and between non-adjacent links, summed, then
//                    clipped to the effort limits) — the scenario is built in code
//                    (benchScenario), so the benchmark runs exactly what `impnav run` runs
//   tool_only        the thesis' scheme, the same scenario with the shapes of the tool's body only
//                    (the last body: repulsion on it alone; no self pairs)
//   potential_field  the plain field without decoupling (potential_field.hpp), the benchmark's
//                    own law; its plant step is the chain simulation's (chainAdvance)
// The chain simulation's settings for all three: semi-implicit Euler at dt, no joint stops (a
// joint beyond its limit is a failure of the run, judged on the record), a run of `duration`
// that ends early once the tool is within the tolerance with the joints at rest (|q̇| <
// rest_speed), or once the joints have been at rest (|q̇| < stall_speed) for stall_time away
// from the target (a local minimum of the static scene). The early end is checked on the
// recorded rows (every record_every steps) and acts at the chain simulation's stop poll
// (SimOptions::stop, every kStopPollSteps steps), so a run may go on up to 2 s of simulated time
// past the moment it is decided. The postures are recorded every `record_every` steps (and the
// last) for the independent judge.
#pragma once

#include <string>
#include <vector>

#include "impnav/bench/potential_field.hpp"
#include "impnav/bench/scene_families.hpp"
#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/sim/chain_scenario.hpp"

namespace impnav::bench {

enum class ReactiveMethod { whole_arm, tool_only, potential_field, navigation };
const char* toString(ReactiveMethod m);

struct ReactiveSettings {
  double dt = 0.002;             // [s]
  double duration = 10.0;        // [s]
  double tolerance = 0.01;       // tool within this of the target: reached [m]
  double rest_speed = 0.02;      // |q̇| below this with the tool within tolerance: stop [rad/s]
  double stall_speed = 0.005;    // |q̇| below this for stall_time away from the target: stop
  double stall_time = 0.5;       //   (stalled at an equilibrium of the static scene) [rad/s], [s]
  int record_every = 5;          // postures recorded every 5 steps (10 ms)
  ChainImpedanceParams impedance;             // K = 4, B = 4 (defaults), null space Dn = 3
  bool home_posture = true;                   // impnav: the null space held at the home posture
  double posture_stiffness = 2.0;             // Kn [1/s^2] (as scenarios/examples/15)
  ArmRepulsionParams repulsion = wholeArmRepulsion();
  PotentialFieldGains field;
  // impnav with navigation: the whole-arm scenario with controller.navigation (trap escape,
  // control/arm_navigation.hpp) at the thesis' SNS gain Ks = 1 and the default trap_speed and
  // trap_time; its run does not end early on a stall (a trap is declared after trap_time).
  NavigationParams navigation{true, 1.0, NavigationParams{}.trap_speed, NavigationParams{}.trap_time};
  static ArmRepulsionParams wholeArmRepulsion() {
    ArmRepulsionParams p;
    p.obstacles = {true, 3000.0, 0.05, 10.0};
    p.self = {true, 3000.0, 0.03, 10.0};
    return p;
  }
};

struct ReactiveOutcome {
  std::vector<double> t;          // recorded times [s]
  std::vector<ChainVec> q;        // recorded postures [rad]
  bool finite = true;             // false: the run blew up (status 3; the state stopped being finite)
  double final_error = 0.0;       // |x − x_d| at the end [m]
  double min_error = 0.0;         // smallest |x − x_d| over the recorded rows [m]
  bool reached = false;           // within the tolerance at the end of a run that did not blow up
  double time_to_reach = -1.0;    // from when the error stayed within the tolerance [s] (-1: not)
  bool stalled = false;           // stopped at rest away from the target (a local minimum)
  double end_time = 0.0;          // [s]
  long steps = 0;                 // control steps run
  double compute_seconds = 0.0;   // the thread's CPU time for the whole closed loop [s]
  double limit_excursion = 0.0;   // largest excursion beyond a joint limit [rad] (0: none)
  bool trap_detected = false;     // the chain simulation declared a trap (impnav methods)
  double navigation_time = 0.0;   // time spent navigating [s]
};

// The ChainScenario of an impnav method (whole_arm, tool_only) on a problem: the arm, the start,
// the fixed target point, the obstacles (static), the controller (settings.impedance, the null
// space held at the home posture, settings.repulsion; the tool-only variant: the chain with the
// last body's shapes only and no self pairs), semi-implicit Euler at settings.dt for
// settings.duration, no joint stops, record_every and tolerance from the settings. Throws
// impnav::Error for the potential field (not an impnav controller).
ChainScenario benchScenario(const BenchArm& arm, const BenchProblem& problem, ReactiveMethod method,
                            const ReactiveSettings& settings = {});

ReactiveOutcome runReactive(const BenchArm& arm, const BenchProblem& problem, ReactiveMethod method,
                            const ReactiveSettings& settings = {});

}  // namespace impnav::bench
