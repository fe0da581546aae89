// The target: static, moving on a straight line, or on a circle (thesis 3.5).
//
// Circle as in the Fortran R3DIMP: Xd(t) = position + r (cos ωt, sin ωt[, 0]), in the plane
// z = const around `position`. Line: Xd(t) = position + v t.
#pragma once

#include <cmath>

#include "impnav/core/types.hpp"

namespace impnav {

enum class TargetMotion { fixed, line, circle };

template <int N>
struct Target {
  TargetMotion motion = TargetMotion::fixed;
  Vec<N> position = Vec<N>::Zero();  // static position / line start / circle centre [m]
  Vec<N> velocity = Vec<N>::Zero();  // line: velocity [m/s]
  double radius = 0.0;               // circle radius [m]
  double omega = 0.0;                // circle angular rate [rad/s]

  Vec<N> positionAt(double t) const {
    switch (motion) {
      case TargetMotion::line: return position + velocity * t;
      case TargetMotion::circle: {
        Vec<N> p = position;
        p[0] += radius * std::cos(omega * t);
        p[1] += radius * std::sin(omega * t);
        return p;
      }
      case TargetMotion::fixed: break;
    }
    return position;
  }
  Vec<N> velocityAt(double t) const {
    switch (motion) {
      case TargetMotion::line: return velocity;
      case TargetMotion::circle: {
        Vec<N> v = Vec<N>::Zero();
        v[0] = -radius * omega * std::sin(omega * t);
        v[1] = radius * omega * std::cos(omega * t);
        return v;
      }
      case TargetMotion::fixed: break;
    }
    return Vec<N>::Zero();
  }
};

}  // namespace impnav
