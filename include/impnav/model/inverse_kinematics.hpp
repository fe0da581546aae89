// Closed-form inverse kinematics of the tool point, with the thesis' branch.
//
// elbow3 (A.1.2 and the Fortran INVKIN): q1 = atan2(y, x), elbow-down branch q3 <= 0
// (ATAN2(-C, D)); on the base axis (x = y = 0) q1 = 0. planar2 (A.2.1.4–5): q2 = atan2(C, D) >= 0.
// An unreachable point, or one whose solution breaks a joint limit, throws impnav::Error that
// names the point.
#pragma once

#include "impnav/core/types.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

template <int N>
Vec<N> inverseKinematics(const Model<N>& model, const Vec<N>& x);

// Same, but without the joint-limit check (for reporting where a point would put the joints).
template <int N>
bool inverseKinematicsUnchecked(const Model<N>& model, const Vec<N>& x, Vec<N>& q);

// True when q is inside [q_min, q_max] for every joint (tolerance tol) [rad].
template <int N>
bool withinJointLimits(const Model<N>& model, const Vec<N>& q, double tol = 1e-12);

}  // namespace impnav
