// Forward kinematics of the tool point: position, position Jacobian and J̇ q̇.
//
// Generic over the chain of model.hpp. Task space is the first N coordinates of the tool point
// in the base frame: (x, y) for planar2, (x, y, z) for elbow3 (thesis A.1.1.4–6, A.2.1.2–3).
#pragma once

#include <array>

#include "impnav/core/types.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

// World poses of every joint frame for one configuration.
template <int N>
struct Frames {
  std::array<Mat3, N> R{};   // base_R_i
  std::array<Vec3, N> o{};   // origin of frame i in the base frame [m]
  Vec3 tool = Vec3::Zero();  // tool point in the base frame [m]
  // z_i in the base frame is R[i].col(2)
};

template <int N>
Frames<N> forwardKinematics(const Model<N>& model, const Vec<N>& q);

// Tool point, task coordinates (N) [m].
template <int N>
Vec<N> toolPosition(const Model<N>& model, const Vec<N>& q);

// Position Jacobian dX/dq (N x N) [m/rad], rows x, y[, z].
template <int N>
Mat<N> toolJacobian(const Model<N>& model, const Vec<N>& q);

// Tool-point acceleration bias J̇(q, q̇) q̇ (N) [m/s^2]: the tool acceleration when q̈ = 0.
template <int N>
Vec<N> toolJdotQd(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd);

}  // namespace impnav
