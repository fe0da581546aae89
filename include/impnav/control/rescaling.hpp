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
#pragma once

#include <algorithm>
#include <cmath>

#include "impnav/core/types.hpp"

namespace impnav {

template <int N>
struct RescaleResult {
  Vec<N> tau;            // torque within the limits [N m]
  double scale = 1.0;    // α applied to the force part
  bool rescaled = false; // α < 1
  bool bias_saturated = false;  // τ0 alone broke a limit; clipped
};

template <int N>
RescaleResult<N> rescaleTorque(const Vec<N>& tau0, const Vec<N>& a, const Vec<N>& tau_max) {
  RescaleResult<N> r;
  double alpha = 1.0;
  for (int i = 0; i < N; ++i) {
    if (std::abs(tau0[i]) > tau_max[i]) {
      r.bias_saturated = true;
      alpha = 0.0;
      continue;
    }
    const double t = tau0[i] + a[i];
    if (std::abs(t) <= tau_max[i]) continue;
    const double bound = a[i] > 0.0 ? (tau_max[i] - tau0[i]) / a[i] : (-tau_max[i] - tau0[i]) / a[i];
    alpha = std::min(alpha, std::clamp(bound, 0.0, 1.0));
  }
  r.scale = alpha;
  r.rescaled = alpha < 1.0;
  r.tau = (tau0 + alpha * a).cwiseMax(-tau_max).cwiseMin(tau_max);
  return r;
}

}  // namespace impnav
