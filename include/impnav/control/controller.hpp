// The control step: sensed state → joint torques (thesis ch. 3–4 put together).
//
//   sense the closest obstacle point → trap detection / navigation mode → Cartesian force
//   (attraction + repulsion, or the navigation force) → decoupling torque → joint-limit dampers
//   → Cartesian Rescaling (saturation: rescale) → finite-torque guard
//
// controlStep is a function of the constant model and parameters, the sensed state and the
// obstacles, plus the small ControlState it carries between steps (the trap timer and the
// navigation side). It allocates nothing and does no I/O: it could run in a 1 kHz loop on a real
// arm. The joint-space PD baseline (joint_pd.hpp) shares the same entry point.
#pragma once

#include <cstdint>
#include <span>

#include "impnav/control/navigation.hpp"
#include "impnav/control/obstacles.hpp"
#include "impnav/control/params.hpp"
#include "impnav/control/target.hpp"
#include "impnav/model/arm_terms.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

// What the controller keeps between steps.
template <int N>
struct ControlState {
  NavigationState<N> nav;
  Vec<N> q_goal = Vec<N>::Zero();         // joint_pd: last valid target joints (IK) [rad]
  Vec<N> q_goal_target = Vec<N>::Zero();  // the target point q_goal was solved for [m]
  bool has_q_goal = false;
};

template <int N>
struct ControlOutput {
  Vec<N> tau = Vec<N>::Zero();      // commanded joint torques [N m] (before the actuators clip)
  Vec<N> force = Vec<N>::Zero();    // commanded Cartesian force per unit mass, after rescaling [m/s^2]
  Vec<N> x = Vec<N>::Zero();        // tool point the controller computed [m]
  Vec<N> xdot = Vec<N>::Zero();     // tool velocity [m/s]
  Vec<N> target = Vec<N>::Zero();   // target position at this time [m]
  SensedPoint<N> sensed;            // what the proximity sensor reported
  ControlMode mode = ControlMode::impedance;
  double scale = 1.0;               // Cartesian Rescaling factor α
  std::uint32_t flags = 0;          // StepFlag bits (flags.hpp)
};

// One control step at time t (the controller's own clock), with sampling period dt [s] (used by
// the trap timer). `model` is the controller's model of the arm (its torque limits are the
// actuators'). `terms` is a workspace the caller owns (so that a caller that also needs the arm
// terms gets them for free); it is overwritten.
template <int N>
ControlOutput<N> controlStep(const Model<N>& model, const ControllerParams& params,
                             const Target<N>& target, std::span<const Obstacle<N>> obstacles,
                             const Vec<N>& q, const Vec<N>& qd, double t, double dt,
                             ControlState<N>& state, ArmTerms<N>& terms);

}  // namespace impnav
