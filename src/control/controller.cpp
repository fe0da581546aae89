#include "impnav/control/controller.hpp"

#include <cmath>

#include "impnav/control/flags.hpp"
#include "impnav/control/impedance.hpp"
#include "impnav/control/joint_limits.hpp"
#include "impnav/control/joint_pd.hpp"
#include "impnav/control/repulsion.hpp"
#include "impnav/control/rescaling.hpp"
#include "impnav/control/singularity.hpp"
#include "impnav/control/singularity_escape.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

// Trap detection and the navigation mode switch (navigation.hpp). Returns true when a trap was
// detected at this step.
template <int N>
bool updateNavigation(const NavigationParams& np, const RepulsionParams& rp,
                      std::span<const Obstacle<N>> obstacles, const SensedPoint<N>& sensed,
                      const Vec<N>& x, const Vec<N>& xdot, const Vec<N>& xd, double dt,
                      NavigationState<N>& nav) {
  if (!sensed.valid) {
    nav.mode = ControlMode::impedance;
    nav.slow_time = 0.0;
    return false;
  }
  const double range = rp.enabled ? rp.range : 0.0;
  const bool slow = xdot.squaredNorm() < np.trap_speed * np.trap_speed;
  // The line of sight (a pass over every obstacle) only when its answer can matter.
  const auto blocked = [&] { return !lineOfSightClear<N>(obstacles, x, xd); };
  if (nav.mode == ControlMode::impedance) {
    const bool near = sensed.distance < range;
    nav.slow_time = (slow && near && blocked()) ? nav.slow_time + dt : 0.0;
    if (nav.slow_time >= np.trap_time) {
      // Without navigation the trap is only detected and reported (Figs. 4.3.1–4.3.2).
      nav.slow_time = -1e300;  // report each trap once while it lasts
      nav.trap_detected = true;
      if (!np.enabled) return true;
      nav.slow_time = 0.0;
      nav.mode = ControlMode::navigation;
      nav.axis = navigationAxis<N>(sensed.normal, xd - x);
      ++nav.episodes;
      return true;
    }
    return false;
  }
  // Navigating: leave when the line of sight is free; reverse the side on a stall.
  if (!blocked()) {
    nav.mode = ControlMode::impedance;
    nav.slow_time = 0.0;
    return false;
  }
  nav.slow_time = slow ? nav.slow_time + dt : 0.0;
  if (nav.slow_time >= np.trap_time) {
    nav.axis = -nav.axis;  // stalled: go round the other way
    nav.slow_time = 0.0;
  }
  return false;
}

}  // namespace

template <int N>
ControlOutput<N> controlStep(const Model<N>& model, const ControllerParams& p,
                             const Target<N>& target, std::span<const Obstacle<N>> obstacles,
                             const Vec<N>& q, const Vec<N>& qd, double t, double dt,
                             ControlState<N>& state, ArmTerms<N>& terms) {
  ControlOutput<N> out;
  const ArmParameters<N>& arm = model.params;
  computeArmTerms(model, q, qd, terms);
  out.x = terms.x;
  out.xdot = terms.J * qd;
  out.target = target.positionAt(t);
  const Vec<N> target_vel = target.velocityAt(t);
  out.sensed = senseClosest<N>(obstacles, out.x);
  if (out.sensed.valid && out.sensed.distance < 0.0) out.flags |= kFlagInsideObstacle;

  bool limit_active = false;
  const Vec<N> damper =
      jointLimitDamping<N>(q, qd, arm.q_min, arm.q_max, p.joint_limit_damping, limit_active);
  if (limit_active) out.flags |= kFlagJointLimit;

  Vec<N> tau_force, tau_bias;
  if (p.type == ControllerType::joint_pd) {
    out.mode = ControlMode::pd;
    // The target's joints, solved again only when the target point has changed.
    if (!state.has_q_goal || out.target != state.q_goal_target) {
      Vec<N> q_goal;
      if (inverseKinematicsUnchecked(model, out.target, q_goal)) {
        state.q_goal = q_goal;
        state.q_goal_target = out.target;
        state.has_q_goal = true;
      }
    }
    const Vec<N> goal = state.has_q_goal ? state.q_goal : q;
    tau_force = jointPdTorque<N>(p.stiffness, p.damping, goal, q, qd);
    tau_bias = damper;
    if (p.compensation.gravity) tau_bias += terms.gravity;
    if (p.compensation.friction) tau_bias += frictionTorque(arm, qd);
  } else {
    if (updateNavigation<N>(p.navigation, p.repulsion, obstacles, out.sensed, out.x, out.xdot,
                            out.target, dt, state.nav))
      out.flags |= kFlagTrap;
    out.mode = state.nav.mode;
    Vec<N> F;
    if (out.mode == ControlMode::navigation) {
      // Attraction and repulsion off; the tangential force and the damper B Ẋ (Fortran R3DC3).
      const Vec<N> dir = navigationDirection<N>(out.sensed.normal, state.nav);
      double magnitude = p.navigation.gain;
      if constexpr (navigationScheme<N>() == NavigationScheme::circular) {
        // CNS (4.5.1): Kc |Rom| / R, Rom from the closest point to the tool.
        const double range = p.repulsion.enabled ? p.repulsion.range : 1.0;
        magnitude *= std::max(out.sensed.distance, 0.0) / range;
      }
      F = magnitude * dir - p.damping * out.xdot;
    } else {
      F = attractiveForce<N>(p.stiffness, p.damping, out.x, out.xdot, out.target, target_vel) +
          repulsiveForce<N>(p.repulsion, out.sensed, out.xdot);
    }
    const DampedInverse<N> Jinv(terms.J, p.singularity);
    if (Jinv.damped()) out.flags |= kFlagSingular;
    const DecouplingTorque<N> dec = decouplingTorque<N>(terms, Jinv, p.compensation, arm, qd, F);
    tau_force = dec.force_part;
    addSingularityEscape<N>(model, p, Jinv, terms.M, q, F, tau_force);
    tau_bias = dec.bias_part + damper;
    out.force = F;
  }

  if (p.saturation == Saturation::rescale) {
    const RescaleResult<N> r = rescaleTorque<N>(tau_bias, tau_force, arm.tau_max);
    out.tau = r.tau;
    out.scale = r.scale;
    out.force *= r.scale;
    if (r.rescaled) out.flags |= kFlagRescaled;
    if (r.bias_saturated) out.flags |= kFlagBiasSaturated;
  } else {
    out.tau = tau_bias + tau_force;
  }
  if (!out.tau.allFinite()) {
    out.tau.setZero();
    out.flags |= kFlagClamped;
  }
  return out;
}

template ControlOutput<2> controlStep(const Model<2>&, const ControllerParams&, const Target<2>&,
                                      std::span<const Obstacle<2>>, const Vec<2>&, const Vec<2>&,
                                      double, double, ControlState<2>&, ArmTerms<2>&);
template ControlOutput<3> controlStep(const Model<3>&, const ControllerParams&, const Target<3>&,
                                      std::span<const Obstacle<3>>, const Vec<3>&, const Vec<3>&,
                                      double, double, ControlState<3>&, ArmTerms<3>&);

}  // namespace impnav
