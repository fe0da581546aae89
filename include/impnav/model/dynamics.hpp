// Rigid-body dynamics of the chain: M(q) q̈ + C(q, q̇) q̇ + G(q) + F(q̇) = τ   (thesis A.1.6.1).
//
// The reference algorithms are generic: recursive Newton–Euler (inverseDynamics, bias) and the
// composite-rigid-body algorithm (massMatrix). They work for any Model built by buildModel.
#pragma once

#include "impnav/core/types.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

// Recursive Newton–Euler: τ = M q̈ + C q̇ + G (no friction) [N m].
template <int N>
Vec<N> inverseDynamics(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, const Vec<N>& qdd);

// Same, with gravity set to zero (C q̇ + M q̈ only).
template <int N>
Vec<N> inverseDynamicsNoGravity(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                                const Vec<N>& qdd);

// Bias C(q, q̇) q̇ + G(q) [N m].
template <int N>
Vec<N> bias(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd);

// Gravity term G(q) [N m].
template <int N>
Vec<N> gravityTorque(const Model<N>& model, const Vec<N>& q);

// Composite-rigid-body mass matrix M(q) (N x N, symmetric positive definite) [kg m^2].
template <int N>
Mat<N> massMatrix(const Model<N>& model, const Vec<N>& q);

// Joint friction τ_f = v q̇ + c sign(q̇) (A.1.3.17), sign(0) = 0 [N m].
template <int N>
Vec<N> frictionTorque(const ArmParameters<N>& params, const Vec<N>& qd) {
  Vec<N> s;
  for (int i = 0; i < N; ++i) s[i] = qd[i] > 0.0 ? 1.0 : (qd[i] < 0.0 ? -1.0 : 0.0);
  return params.viscous.cwiseProduct(qd) + params.coulomb.cwiseProduct(s);
}

// Forward dynamics q̈ = M⁻¹ (τ − C q̇ − G − F) [rad/s^2]; τ is applied as given (no clipping).
template <int N>
Vec<N> forwardDynamics(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, const Vec<N>& tau);

// Kinetic + potential energy (no friction), for conservation checks [J].
template <int N>
double totalEnergy(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd);

}  // namespace impnav
