// What the closed loops of sim/simulate.cpp and sim/chain_simulate.cpp share: the checks of a
// step's state, the likely cause of a blow-up, the path metrics. Private to src/sim.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav::sim_detail {

template <int N>
double segmentDistance(const Vec<N>& p, const Vec<N>& a, const Vec<N>& b) {
  const Vec<N> d = b - a;
  const double dd = d.squaredNorm();
  const double s = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + s * d - p).norm();
}

// Beyond this a moving target, not the step size, is named as the likely cause of a blow-up
// [m/s]: five times the fastest tool motion of any bundled scenario (2 m/s, the falling arm of
// fig5_0_7); no arm of about a metre's reach follows a target that fast.
inline constexpr double kFollowableTargetSpeed = 10.0;
inline constexpr const char* kDefaultHint = "dt too large for the gains?";

// The likely cause of a blow-up, for its reason.
template <int N>
std::string blowUpHint(const Target<N>& target) {
  double speed = 0.0;
  std::string how;
  if (target.motion == TargetMotion::circle) {
    speed = target.radius * std::abs(target.omega);
    how = fmt::format("radius {:g} m x omega {:g} rad/s", target.radius, target.omega);
  } else if (target.motion == TargetMotion::line) {
    speed = target.velocity.norm();
    how = "the norm of its velocity";
  }
  if (speed > kFollowableTargetSpeed)
    return fmt::format("the target moves at {:.3g} m/s ({}), far faster than the arm can follow "
                       "(more than {:g} m/s): slow the target down",
                       speed, how, kFollowableTargetSpeed);
  return kDefaultHint;
}

template <class V>
std::optional<std::string> stateFault(const V& q, const V& qd, const std::string& hint) {
  if (!q.allFinite() || !qd.allFinite())
    return hint == kDefaultHint ? std::string("the state is no longer finite")
                                : fmt::format("the state is no longer finite ({})", hint);
  for (int i = 0; i < qd.size(); ++i) {
    if (std::abs(qd[i]) > kMaxJointRate)
      return fmt::format(
          "joint rate |qd{}| = {:.3g} rad/s exceeds {:g} rad/s: the integration is unstable ({})",
          static_cast<int>(i) + 1, std::abs(qd[i]), kMaxJointRate, hint);
  }
  return std::nullopt;
}

inline long stepCount(double duration, double dt) {
  return std::max(1L, std::lround(duration / dt));
}

// The metrics of the tool point's path (docs/outputs.md): when it came within the tolerances to
// stay, the final error, the deviation from the straight start-goal segment and the overshoot
// along it (fixed target), the worst tracking error over the last period (moving target: one
// circle period, else 2 s) and the path length. observe() each recorded state, finish() once.
template <int N>
class PathMetrics {
 public:
  PathMetrics(const Target<N>& target, const Vec<N>& start_x, double dt, long n_steps, RunMetrics& m)
      : static_target_(target.motion == TargetMotion::fixed),
        start_x_(start_x),
        goal_(target.position),
        approach_((goal_ - start_x).norm()),
        axis_(approach_ > 0.0 ? Vec<N>((goal_ - start_x) / approach_) : Vec<N>::Zero()),
        x_prev_(start_x) {
    if (static_target_) {
      m.max_path_deviation = 0.0;
      m.overshoot = 0.0;
    }
    double window = 2.0;
    if (target.motion == TargetMotion::circle && target.omega != 0.0)
      window = 2.0 * kPi / std::abs(target.omega);
    window_start_ = static_cast<double>(n_steps) * dt - window;
    if (!static_target_) m.max_tracking_error_last_period = 0.0;
  }

  // The tool at `x` [m], `err` from the target [m], `within` every tolerance, at time t [s].
  void observe(const Vec<N>& x, double err, bool within, double t, RunMetrics& m) {
    if (within) {
      if (!inside_) inside_since_ = t;
      inside_ = true;
    } else {
      inside_ = false;
    }
    m.final_error = err;
    if (static_target_) {
      m.max_path_deviation =
          std::max(*m.max_path_deviation, segmentDistance<N>(x, start_x_, goal_));
      m.overshoot = std::max(*m.overshoot, (x - start_x_).dot(axis_) - approach_);
    } else if (t >= window_start_ - 1e-12) {
      m.max_tracking_error_last_period = std::max(*m.max_tracking_error_last_period, err);
    }
    m.path_length += (x - x_prev_).norm();
    x_prev_ = x;
  }

  // Reached: within the tolerances at the end of a run that did not fail.
  void finish(RunMetrics& m) const {
    m.reached = inside_ && m.status == 0;
    if (m.reached) m.time_to_reach = inside_since_;
    if (m.overshoot) m.overshoot = std::max(*m.overshoot, 0.0);
  }

 private:
  bool static_target_;
  Vec<N> start_x_, goal_;
  double approach_;
  Vec<N> axis_;
  double window_start_ = 0.0;
  bool inside_ = false;
  double inside_since_ = 0.0;
  Vec<N> x_prev_;
};

}  // namespace impnav::sim_detail
