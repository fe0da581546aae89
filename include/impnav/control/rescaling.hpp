// Cartesian Rescaling (thesis 3.4; the Fortran TORQUE/TORFIX): keep every joint torque within its
// limit by scaling the commanded Cartesian force along its own direction.
//
// The joint torque is affine in the commanded force F: τ(α) = τ0 + α a, with a = Jᵀ Mx F the part
// that F produces and τ0 the compensation terms (Vx, Gx, Fx, joint dampers) that do not scale.
// The largest α in [0, 1] with |τ0_i + α a_i| ≤ τmax_i for every joint is, per joint,
//   α_i = (τmax_i − τ0_i)/a_i  if a_i > 0,   (−τmax_i − τ0_i)/a_i  if a_i < 0,
// and α = min_i α_i. The force keeps its direction, so the path stays straight; only its pace
// changes. When even α = 0 breaks a limit (|τ0_i| > τmax_i: gravity alone is too heavy), the
// torque is clipped and the result says so. The thesis iterates joint by joint; the closed form
// gives the same fixed point in one pass, for any number of saturating joints.
//
// One algorithm for every arm: the vector type V is the thesis arms' fixed-size Vec<N> or a chain
// arm's ChainVec (dynamic size, bounded storage: no heap). For a chain arm (chain_impedance.hpp)
// a is the 6-D (or 3-D) task's Jᵀ Λ F with the null-space and repulsion torques, τ0 the bias
// compensation C q̇ + G − Jᵀ Λ J̇ q̇ and the joint-limit dampers, so the tool's commanded
// acceleration [ẍ; ω̇] keeps its direction.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "impnav/core/types.hpp"

namespace impnav {

template <class V>  // an Eigen column vector of doubles
struct BasicRescaleResult {
  V tau;                 // torque within the limits [N m]
  double scale = 1.0;    // α applied to the force part
  bool rescaled = false; // α < 1
  bool bias_saturated = false;  // τ0 alone broke a limit; clipped
};

template <int N>
using RescaleResult = BasicRescaleResult<Vec<N>>;

// τ0 (bias part) and a (force part) of one size; tau_max(i) the limit of joint i (> 0, may be
// infinite): a vector of the limits (an Eigen vector's operator()), or a function of the index
// that reads them where the model keeps them (a chain arm's joints, chain_impedance.cpp).
template <class V, class Limit>
BasicRescaleResult<V> rescaleTorque(const V& tau0, const V& a, const Limit& tau_max) {
  BasicRescaleResult<V> r;
  double alpha = 1.0;
  for (Eigen::Index i = 0; i < tau0.size(); ++i) {
    const double lim = tau_max(i);
    if (std::abs(tau0[i]) > lim) {
      r.bias_saturated = true;
      alpha = 0.0;
      continue;
    }
    const double t = tau0[i] + a[i];
    if (std::abs(t) <= lim) continue;
    const double bound = a[i] > 0.0 ? (lim - tau0[i]) / a[i] : (-lim - tau0[i]) / a[i];
    alpha = std::min(alpha, std::clamp(bound, 0.0, 1.0));
  }
  r.scale = alpha;
  r.rescaled = alpha < 1.0;
  r.tau = tau0 + alpha * a;
  for (Eigen::Index i = 0; i < tau0.size(); ++i) {
    const double lim = tau_max(i);
    r.tau[i] = std::min(std::max(r.tau[i], -lim), lim);
  }
  return r;
}

// The thesis arms' form (rescaleTorque<N>(...)): the same function on Vec<N>.
template <int N>
RescaleResult<N> rescaleTorque(const Vec<N>& tau0, const Vec<N>& a, const Vec<N>& tau_max) {
  return rescaleTorque<Vec<N>, Vec<N>>(tau0, a, tau_max);
}

}  // namespace impnav
