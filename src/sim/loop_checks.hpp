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

}  // namespace impnav::sim_detail
