// The reactive methods of the benchmark (docs/benchmark.md) run on one problem
// (scene_families.hpp) in closed loop, the plant being the arm's exact rigid-body model:
//   whole_arm        impnav's chain impedance (control/chain_impedance.hpp) + whole-arm
//                    repulsion on every link shape and between non-adjacent links
//                    (control/arm_repulsion.hpp), summed, then clipped to the effort limits
//   tool_only        the thesis' scheme: the same impedance, repulsion on the tool's body only
//                    (the shapes of the last body; no self pairs)
//   potential_field  the plain field without decoupling (potential_field.hpp)
// The loop is the chain simulation's (sim/chain_simulate.hpp): semi-implicit Euler at dt, the
// plant's q̈ from the controller's mass-matrix factor and bias when they are the plant's, else a
// forward-dynamics evaluation; no joint stops (a joint beyond its limit is a failure of the run,
// judged on the record). The run stops at `duration`, or earlier once the tool is within the
// tolerance and the joints are at rest (|q̇| < rest_speed; the scene is static, so it stays).
// The postures are recorded every `record_every` steps (and the last) for the independent judge.
#pragma once

#include <string>
#include <vector>

#include "impnav/bench/potential_field.hpp"
#include "impnav/bench/scene_families.hpp"
#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"

namespace impnav::bench {

enum class ReactiveMethod { whole_arm, tool_only, potential_field };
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
  bool finite = true;             // false: the state stopped being finite (the run ends)
  double final_error = 0.0;       // |x − x_d| at the end [m]
  double min_error = 0.0;         // smallest |x − x_d| over the run [m]
  bool reached = false;           // final_error <= tolerance
  double time_to_reach = -1.0;    // from when the error stayed within the tolerance [s] (-1: not)
  bool stalled = false;           // stopped at rest away from the target (a local minimum)
  double end_time = 0.0;          // [s]
  long steps = 0;                 // control steps run
  double control_seconds = 0.0;   // the controller's own compute, summed over the steps [s]
  double limit_excursion = 0.0;   // largest excursion beyond a joint limit [rad] (0: none)
  double controller_min_clearance = 0.0;  // what the controller's checker saw (impnav geometry) [m]
};

ReactiveOutcome runReactive(const BenchArm& arm, const BenchProblem& problem, ReactiveMethod method,
                            const ReactiveSettings& settings = {});

}  // namespace impnav::bench
