// Rotations in 3-D: unit quaternions [w, x, y, z], rotation matrices, roll-pitch-yaw angles
// about fixed axes x-y-z (URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll)), the exponential and
// logarithm maps, and the orientation error of a pose controller.
//
// Orientation error (control/chain_pose_impedance.hpp): e_R = log(R_d Rᵀ), the rotation vector
// (unit axis times angle, in the base frame) that turns the current orientation R into the
// desired one R_d: exp([e_R]×) R = R_d, |e_R| = θ ∈ [0, π], the shorter way round. It is defined
// for every pair of rotations (no Euler-angle singularity); at exactly θ = π both senses are as
// short, and one of them is returned. Computed through the quaternion of R_d Rᵀ (Shepperd's
// method in Eigen, accurate near π), whose sign is chosen with w ≥ 0.
//
// Everything is inline, allocates nothing and throws nothing; callers check their input (a
// quaternion of zero norm is the loader's error, not this header's).
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "impnav/core/types.hpp"

namespace impnav {

using Quat = Eigen::Matrix<double, 4, 1, Eigen::DontAlign>;  // [w, x, y, z], unit norm

// The rotation of the quaternion [w, x, y, z] (normalised here; norm > 0 required).
inline Mat3 rotationFromQuaternion(const Quat& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}

// The unit quaternion [w, x, y, z] of R (an orthonormal matrix), with w ≥ 0 (of q and −q, the
// one that is the rotation by an angle in [0, π]).
inline Quat quaternionFromRotation(const Mat3& R) {
  Eigen::Quaterniond e(R);
  e.normalize();
  Quat q(e.w(), e.x(), e.y(), e.z());
  if (q[0] < 0.0) q = -q;
  return q;
}

// R = Rz(yaw) Ry(pitch) Rx(roll): rotations about the fixed base axes x, then y, then z.
inline Mat3 rotationFromRpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy[2], Vec3::UnitZ()) * Eigen::AngleAxisd(rpy[1], Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy[0], Vec3::UnitX()))
      .toRotationMatrix();
}

// [roll, pitch, yaw] with pitch ∈ [−π/2, π/2], roll, yaw ∈ [−π, π]; at pitch = ±π/2 (gimbal
// lock: cos(pitch) < 1e-9) roll = 0 and yaw carries the whole rotation about z.
inline Vec3 rpyFromRotation(const Mat3& R) {
  const double c = std::hypot(R(0, 0), R(1, 0));  // cos(pitch) ≥ 0
  const double pitch = std::atan2(-R(2, 0), c);     // well conditioned, unlike asin near ±π/2
  if (c < 1e-9) {
    // cos(pitch) = 0: R depends on yaw ∓ roll only (R(0,1) = ∓sin(yaw ∓ roll), R(1,1) = cos(..)).
    return Vec3(0.0, pitch, std::atan2(-R(0, 1), R(1, 1)));
  }
  return Vec3(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

// exp([w]×): the rotation by |w| about w / |w| (identity for w = 0).
inline Mat3 rotationExp(const Vec3& w) {
  const double theta = w.norm();
  if (theta < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

// log(R) as a rotation vector w, |w| ∈ [0, π], exp([w]×) = R (R orthonormal).
inline Vec3 rotationLog(const Mat3& R) {
  const Quat q = quaternionFromRotation(R);  // w ≥ 0: the angle is in [0, π]
  const Vec3 v(q[1], q[2], q[3]);
  const double s = v.norm();                  // sin(θ/2)
  // θ = 2 atan2(s, w); w = (θ / s) v. For small s, θ / s = (2 / w) (1 − s² / (3 w²) + ...).
  if (s < 1e-8) return (2.0 / q[0]) * (1.0 - s * s / (3.0 * q[0] * q[0])) * v;
  return (2.0 * std::atan2(s, q[0]) / s) * v;
}

// The orientation error e_R = log(R_d Rᵀ) (see the top of this file) [rad].
inline Vec3 orientationError(const Mat3& R_desired, const Mat3& R) {
  return rotationLog(R_desired * R.transpose());
}

// The angle θ ∈ [0, π] of the rotation between R and R_d (|orientationError|) [rad].
inline double rotationAngle(const Mat3& R_desired, const Mat3& R) {
  const Quat q = quaternionFromRotation(R_desired * R.transpose());
  return 2.0 * std::atan2(Vec3(q[1], q[2], q[3]).norm(), q[0]);
}

}  // namespace impnav
