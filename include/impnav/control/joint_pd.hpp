// The joint-space PD baseline (thesis 3.1.5): each joint servoes independently to the target's
// joints from inverse kinematics,
//   τ = Kp (q_d − q) − Kv q̇ + G(q) + F(q̇)      (G and F as `compensation` says),
// so the tool reaches the target on a curved path. For a moving target q_d follows IK of Xd(t);
// when Xd(t) is out of reach the last valid q_d is kept.
#pragma once

#include "impnav/core/types.hpp"

namespace impnav {

template <int N>
Vec<N> jointPdTorque(double kp, double kv, const Vec<N>& q_goal, const Vec<N>& q, const Vec<N>& qd) {
  return kp * (q_goal - q) - kv * qd;
}

}  // namespace impnav
