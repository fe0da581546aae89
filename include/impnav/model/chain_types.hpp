// The joint-space shapes of a chain arm (chain.hpp): Eigen's fixed maximum sizes, so that no
// algorithm on a Chain allocates on the heap.
#pragma once

#include <Eigen/Dense>

namespace impnav {

inline constexpr int kMaxChainJoints = 8;

// n-vector (joint space), n x n matrix and 3 x n Jacobian with n <= kMaxChainJoints (no heap).
using ChainVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxChainJoints, 1>;
using ChainMat =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxChainJoints, kMaxChainJoints>;
using ChainJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxChainJoints>;

}  // namespace impnav
