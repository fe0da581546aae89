// Joint-limit dampers (thesis 3.3.1): outside [qmin, qmax] a joint gets τ_i = (Jᵀ f)_i − Kq q̇_i.
//
// Like the thesis, the damper acts on any motion of a joint that is past its limit; it brings the
// joint to rest there and lets the Cartesian force lead it back inside.
#pragma once

#include "impnav/core/types.hpp"

namespace impnav {

// The damper torque −Kq q̇ on every joint outside its limits [N m]; `active` tells if any acted.
template <int N>
Vec<N> jointLimitDamping(const Vec<N>& q, const Vec<N>& qd, const Vec<N>& q_min, const Vec<N>& q_max,
                         double kq, bool& active) {
  Vec<N> tau = Vec<N>::Zero();
  active = false;
  if (kq <= 0.0) return tau;
  for (int i = 0; i < N; ++i) {
    if (q[i] > q_max[i] || q[i] < q_min[i]) {
      tau[i] = -kq * qd[i];
      active = true;
    }
  }
  return tau;
}

}  // namespace impnav
