// Everything the controller and the plant need of an arm at one state, computed in one pass.
//
// The hot path. The generic implementation runs the reference algorithms (kinematics.hpp,
// dynamics.hpp); the built-in arms use closed forms of the same physics where available, and
// tests keep the two equal.
#pragma once

#include "impnav/core/types.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

template <int N>
struct ArmTerms {
  Vec<N> x = Vec<N>::Zero();        // tool point [m]
  Mat<N> J = Mat<N>::Zero();        // position Jacobian dX/dq (N x N) [m/rad]
  Vec<N> Jdot_qd = Vec<N>::Zero();  // J̇ q̇ [m/s^2]
  Mat<N> M = Mat<N>::Zero();        // joint-space mass matrix [kg m^2]
  Vec<N> coriolis = Vec<N>::Zero(); // C(q, q̇) q̇, centrifugal and Coriolis V (A.1.3.15) [N m]
  Vec<N> gravity = Vec<N>::Zero();  // G(q) [N m]
};

// Fills `out` for (q, q̇). Allocates nothing.
template <int N>
void computeArmTerms(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, ArmTerms<N>& out);

// The same through the generic reference algorithms only (for tests and benchmarks).
template <int N>
void computeArmTermsGeneric(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                            ArmTerms<N>& out);

}  // namespace impnav
