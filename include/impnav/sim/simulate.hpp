// The closed loop of one scenario: sense → control → actuators → dynamics → integrate → check.
//
// The plant is always the arm as specified (the scenario's `robot`), with its mechanical joint
// stops at the joint limits unless `robot.joint_stops: false` (integrators.hpp applyJointStops);
// the controller uses that same Model and compensates what `controller.compensation` says (the
// errors of its model, e.g. a scaled inertia, are parameters of the controller, not a second
// Model). Every step is
// checked: a state that stops being finite, or a joint rate beyond kMaxJointRate, ends the run
// with status 3 and a reason; nothing non-finite is ever recorded.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "impnav/control/flags.hpp"
#include "impnav/control/navigation.hpp"
#include "impnav/sim/scenario.hpp"

namespace impnav {

inline constexpr double kMaxJointRate = 1e4;  // [rad/s]: beyond this the integration diverged

template <int N>
struct StepRecord {
  double t = 0.0;                  // [s]
  Vec<N> x, target, q, qd, tau;    // tool [m], target [m], joints [rad], rates [rad/s], applied τ [N m]
  bool has_obstacles = false;
  double clearance = 0.0;          // nearest obstacle surface [m] (valid when has_obstacles)
  Vec<N> sensed;                   // closest sensed surface point [m] (valid when has_obstacles)
  ControlMode mode = ControlMode::impedance;
  std::uint32_t flags = 0;         // StepFlag bits
};

struct RunError {
  long step = 0;       // the step whose state failed the check
  double time = 0.0;   // [s]
  std::string reason;
};

// The metrics of summary.json (docs/outputs.md), over every step (not only recorded ones).
struct RunMetrics {
  bool reached = false;
  std::optional<double> time_to_reach;   // [s]
  double final_error = 0.0;              // [m]
  std::optional<double> final_rotation_error;  // [rad], arms from files with an orientation target
  std::optional<double> min_clearance;   // [m]
  std::optional<double> min_self_clearance;  // arms from files with collision shapes [m]
  std::vector<double> max_abs_torque;    // applied, per joint [N m]
  std::vector<double> max_commanded_torque;  // before clipping, per joint [N m]
  bool torque_limit_exceeded = false;
  std::optional<double> max_path_deviation;  // [m], static targets
  double path_length = 0.0;              // [m]
  double max_joint_limit_excursion = 0.0;  // [rad]
  bool trap_detected = false;
  double navigation_time = 0.0;          // [s]
  long steps = 0;
  double wall_time_s = 0.0;
  std::optional<double> overshoot;       // [m], static targets
  std::optional<double> max_tracking_error_last_period;  // [m], moving targets
  std::array<long, kFlagCount> flag_steps{};  // steps with each flag
  int status = 0;                        // 0 ran to its end, 3 blew up
  std::optional<RunError> error;
  bool stopped = false;                  // ended early by SimOptions::stop (not a result)
  long joint_stop_steps = 0;             // steps after which a joint was on its stop (not in
                                         // summary.json: the console line says it)
  // Arms from files whose joints have velocity limits (ChainJoint::velocity_limit, the file's
  // <limit velocity>; unset without any): the peak over every step of max_i |q̇_i| / v_max,i [-],
  // the joint where it was (index into the chain's joints), and the steps where it was above 1
  // (a real arm would refuse them: a Franka aborts on a velocity violation).
  std::optional<double> max_joint_speed_ratio;
  int max_joint_speed_joint = -1;
  long joint_speed_limit_steps = 0;
};

template <int N>
struct SimResult {
  std::vector<StepRecord<N>> records;
  RunMetrics metrics;
};

// Receives the recorded rows while the run goes on (the first step, every record_every-th, the
// last, and a failing step), so that a run's memory does not grow with its length.
template <int N>
class TrajectorySink {
 public:
  virtual ~TrajectorySink() = default;
  virtual void record(const StepRecord<N>& row) = 0;
};

struct SimOptions {
  std::function<void(double)> progress;  // gets the fraction done now and then; may be empty
  // Polled every kStopPollSteps steps; when it returns true the run ends there, with
  // RunMetrics::stopped set (the caller discards it: an interrupt). May be empty.
  std::function<bool()> stop;
};

inline constexpr long kStopPollSteps = 1024;

// Runs the scenario, handing each recorded row to `sink` as it is made; the metrics are computed
// on the fly. Memory does not depend on the number of steps.
template <int N>
RunMetrics simulate(const Scenario<N>& scenario, TrajectorySink<N>& sink,
                    const SimOptions& options = {});

// Runs the scenario and keeps every recorded row in memory (library users, tests). `progress`
// (may be empty) gets the fraction done now and then.
template <int N>
SimResult<N> simulate(const Scenario<N>& scenario,
                      const std::function<void(double)>& progress = {});

// The number of rows a run records when it reaches its end (header not counted).
template <int N>
long recordedRows(const Scenario<N>& scenario);

}  // namespace impnav
