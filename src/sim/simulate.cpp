#include "impnav/sim/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/format.h>

#include "impnav/control/controller.hpp"
#include "impnav/model/arm_terms.hpp"
#include "impnav/sim/integrators.hpp"
#include "loop_checks.hpp"

namespace impnav {
namespace {

using namespace sim_detail;  // NOLINT: the checks both loops share

// Keeps the rows in memory: the in-memory simulate().
template <int N>
class VectorSink final : public TrajectorySink<N> {
 public:
  explicit VectorSink(std::vector<StepRecord<N>>& rows) : rows_(rows) {}
  void record(const StepRecord<N>& row) override { rows_.push_back(row); }

 private:
  std::vector<StepRecord<N>>& rows_;
};

}  // namespace

template <int N>
long recordedRows(const Scenario<N>& sc) {
  const long n_steps = stepCount(sc.duration, sc.dt);
  const long every = std::max(1, sc.record_every);
  return n_steps / every + 1 + (n_steps % every != 0 ? 1 : 0);
}

template <int N>
SimResult<N> simulate(const Scenario<N>& sc, const std::function<void(double)>& progress) {
  SimResult<N> res;
  res.records.reserve(static_cast<std::size_t>(recordedRows(sc) + 1));
  VectorSink<N> sink(res.records);
  SimOptions options;
  options.progress = progress;
  res.metrics = simulate(sc, sink, options);
  return res;
}

template <int N>
RunMetrics simulate(const Scenario<N>& sc, TrajectorySink<N>& sink, const SimOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::function<void(double)>& progress = options.progress;
  const Model<N> plant = buildModel(sc.arm);
  const Model<N>& controller_model = plant;  // compensation errors live in the parameters
  const std::span<const Obstacle<N>> obstacles(sc.obstacles);

  RunMetrics m;
  const long n_steps = stepCount(sc.duration, sc.dt);
  const int every = std::max(1, sc.record_every);
  m.max_abs_torque.assign(N, 0.0);
  m.max_commanded_torque.assign(N, 0.0);

  PathMetrics<N> path(sc.target, sc.start_x, sc.dt, n_steps, m);

  PlantState<N> state;
  state.q = sc.start_q;
  ControlState<N> cstate;
  ArmTerms<N> terms;
  const long progress_every = std::max(1L, n_steps / 200);
  const std::string hint = blowUpHint(sc.target);

  for (long k = 0; k <= n_steps; ++k) {
    const double t = static_cast<double>(k) * sc.dt;
    const ControlOutput<N> out = controlStep<N>(controller_model, sc.controller, sc.target, obstacles,
                                                state.q, state.qd, t, sc.dt, cstate, terms);
    // A non-finite torque ends the run, but the state it was computed at is still recorded
    // (with the clamped torque 0 and the `clamped` flag), so every metric describes that state.
    const bool clamped = (out.flags & kFlagClamped) != 0;
    if (clamped) {
      m.status = 3;
      m.error = RunError{k, t, "the controller's torque is not finite (gains too large?)"};
    }
    std::uint32_t flags = out.flags;
    const Vec<N> tau = clipTorque(sc.arm, out.tau);
    for (int i = 0; i < N; ++i) {
      const double cmd = std::abs(out.tau[i]);
      if (cmd > sc.arm.tau_max[i] * (1.0 + 1e-12)) {
        flags |= kFlagSaturated;
        m.torque_limit_exceeded = true;
      }
      m.max_commanded_torque[i] = std::max(m.max_commanded_torque[i], cmd);
      m.max_abs_torque[i] = std::max(m.max_abs_torque[i], std::abs(tau[i]));
      m.max_joint_limit_excursion =
          std::max({m.max_joint_limit_excursion, state.q[i] - sc.arm.q_max[i], sc.arm.q_min[i] - state.q[i]});
    }
    for (int b = 0; b < kFlagCount; ++b)
      if (flags & (1u << b)) ++m.flag_steps[b];

    // Metrics of this state.
    const Vec<N>& x = out.x;
    const double err = (x - out.target).norm();
    path.observe(x, err, err <= sc.tolerance, t, m);
    if (out.sensed.valid)
      m.min_clearance = m.min_clearance ? std::min(*m.min_clearance, out.sensed.distance)
                                        : out.sensed.distance;
    if (out.mode == ControlMode::navigation && k < n_steps && !clamped) m.navigation_time += sc.dt;

    if (k % every == 0 || k == n_steps || clamped) {
      StepRecord<N> r;
      r.t = t;
      r.x = x;
      r.target = out.target;
      r.q = state.q;
      r.qd = state.qd;
      r.tau = tau;
      r.has_obstacles = out.sensed.valid;
      r.clearance = out.sensed.distance;
      r.sensed = out.sensed.point;
      r.mode = out.mode;
      r.flags = flags;
      sink.record(r);
    }
    if (k == n_steps || clamped) break;

    // The controller's model is the plant's, so its arm terms at this state give the plant's
    // acceleration without another dynamics evaluation.
    const Vec<N> qdd0 = accelerationFromTerms(plant, terms, state.qd, tau);
    integrateFrom(plant, state, tau, qdd0, sc.dt, sc.integrator);
    m.steps = k + 1;
    if (auto fault = stateFault(state.q, state.qd, hint)) {
      m.status = 3;
      m.error = RunError{k + 1, static_cast<double>(k + 1) * sc.dt, *fault};
      break;
    }
    if (sc.joint_stops && applyJointStops(sc.arm, state)) ++m.joint_stop_steps;
    if (progress && k % progress_every == 0) progress(static_cast<double>(k) / static_cast<double>(n_steps));
    if (options.stop && k % kStopPollSteps == 0 && options.stop()) {
      m.stopped = true;
      break;
    }
  }
  m.trap_detected = cstate.nav.trap_detected;
  path.finish(m);
  m.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (progress && !m.stopped) progress(1.0);
  return m;
}

template SimResult<2> simulate(const Scenario<2>&, const std::function<void(double)>&);
template SimResult<3> simulate(const Scenario<3>&, const std::function<void(double)>&);
template RunMetrics simulate(const Scenario<2>&, TrajectorySink<2>&, const SimOptions&);
template RunMetrics simulate(const Scenario<3>&, TrajectorySink<3>&, const SimOptions&);
template long recordedRows(const Scenario<2>&);
template long recordedRows(const Scenario<3>&);

}  // namespace impnav
