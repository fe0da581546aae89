// Fixed-step integration of the plant q̈ = M⁻¹ (τ − C q̇ − G − F), τ held over the step.
//
//   euler          the thesis' scheme, A.1.6.2–3 (and the Fortran ARMDYN):
//                  q̇' = q̇ + q̈ dt,   q' = q + q̇ dt + ½ q̈ dt²
//   semi_implicit  symplectic Euler: q̇' = q̇ + q̈ dt,   q' = q + q̇' dt
//   rk4            classical 4th-order Runge–Kutta on (q, q̇)
#pragma once

#include <optional>
#include <string_view>

#include "impnav/core/types.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

enum class Integrator { euler, semi_implicit, rk4 };

std::string_view toString(Integrator integrator);
std::optional<Integrator> parseIntegrator(std::string_view name);

template <int N>
struct PlantState {
  Vec<N> q = Vec<N>::Zero();   // joint angles [rad]
  Vec<N> qd = Vec<N>::Zero();  // joint rates [rad/s]
  double t = 0.0;              // time [s]
};

// Actuator saturation: each τ_i clipped to [-tau_max_i, tau_max_i] (physical clipping).
template <int N>
Vec<N> clipTorque(const ArmParameters<N>& params, const Vec<N>& tau) {
  return tau.cwiseMax(-params.tau_max).cwiseMin(params.tau_max);
}

// The arm's mechanical joint stops, at its joint limits [q_min, q_max]: an inelastic stop. A joint
// that has passed its limit over the step is put back on it and its rate into the stop is zeroed
// (the rate away from the stop is kept: the arm leaves the stop freely). No bounce, no stop
// stiffness; the controller's joint-limit dampers (control/joint_limits.hpp) are unchanged.
// Returns whether any joint was stopped. Allocates nothing.
template <int N>
bool applyJointStops(const ArmParameters<N>& params, PlantState<N>& state) {
  bool stopped = false;
  for (int i = 0; i < N; ++i) {
    if (state.q[i] > params.q_max[i]) {
      state.q[i] = params.q_max[i];
      if (state.qd[i] > 0.0) state.qd[i] = 0.0;
      stopped = true;
    } else if (state.q[i] < params.q_min[i]) {
      state.q[i] = params.q_min[i];
      if (state.qd[i] < 0.0) state.qd[i] = 0.0;
      stopped = true;
    }
  }
  return stopped;
}

// Advances the state by dt with the torque τ the actuators apply (already clipped). Returns the
// acceleration at the start of the step [rad/s^2]. Allocates nothing. Uses forwardDynamicsFast
// (arm_terms.hpp: the closed forms of the built-in arms, the generic algorithms otherwise).
template <int N>
Vec<N> integrate(const Model<N>& model, PlantState<N>& state, const Vec<N>& tau, double dt,
                 Integrator integrator);

// The same step when the caller already has the acceleration at the start of the step (the
// closed loop computes the arm terms at this state for the controller anyway): one dynamics
// evaluation less for euler and semi_implicit.
template <int N>
Vec<N> integrateFrom(const Model<N>& model, PlantState<N>& state, const Vec<N>& tau,
                     const Vec<N>& qdd0, double dt, Integrator integrator);

// The same step through the generic reference forwardDynamics (dynamics.hpp), for tests.
template <int N>
Vec<N> integrateGeneric(const Model<N>& model, PlantState<N>& state, const Vec<N>& tau, double dt,
                        Integrator integrator);

}  // namespace impnav
