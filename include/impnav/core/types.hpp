// Fixed-size linear-algebra types used throughout impnav.
//
// Both built-in arms have as many joints as the tool point has Cartesian coordinates
// (planar2: q in R^2, tool (x, y); elbow3: q in R^3, tool (x, y, z)), so joint space and task
// space share the dimension N and every Jacobian is square. All quantities are SI.
#pragma once

#include <Eigen/Dense>

namespace impnav {

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;
template <int N>
using Mat = Eigen::Matrix<double, N, N>;

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace impnav
