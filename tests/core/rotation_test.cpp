// core/rotation.hpp: quaternion <-> matrix <-> rpy round trips, rpy against its definition
// (fixed axes x-y-z), and the orientation error against its definition exp([e]×) R = R_d with
// |e| ∈ [0, π] on random pairs, at exactly π and just below it, and near 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "impnav/core/rotation.hpp"

namespace impnav {
namespace {

Mat3 randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Quat q(g(rng), g(rng), g(rng), g(rng));
  return rotationFromQuaternion(q);
}

Vec3 randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  return Vec3(g(rng), g(rng), g(rng)).normalized();
}

// The axis-angle rotation written out (Rodrigues), independent of Eigen's AngleAxis.
Mat3 rodrigues(const Vec3& axis, double angle) {
  Mat3 K;
  K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
  return Mat3::Identity() + std::sin(angle) * K + (1.0 - std::cos(angle)) * K * K;
}

double geodesicAngle(const Mat3& Rd, const Mat3& R) {
  return std::acos(std::clamp(((Rd * R.transpose()).trace() - 1.0) / 2.0, -1.0, 1.0));
}

TEST(Rotation, QuaternionAndRpyRoundTrips) {
  std::mt19937 rng(1);
  for (int s = 0; s < 50; ++s) {
    const Mat3 R = randomRotation(rng);
    EXPECT_LT((R * R.transpose() - Mat3::Identity()).norm(), 1e-14);
    const Quat q = quaternionFromRotation(R);
    EXPECT_GE(q[0], 0.0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
    EXPECT_LT((rotationFromQuaternion(q) - R).norm(), 1e-14);
    EXPECT_LT((rotationFromQuaternion(-q) - R).norm(), 1e-14);  // q and −q: the same rotation
    EXPECT_LT((rotationFromQuaternion(3.0 * q) - R).norm(), 1e-14);  // normalised
    const Vec3 rpy = rpyFromRotation(R);
    EXPECT_LE(std::abs(rpy[1]), kPi / 2);
    EXPECT_LT((rotationFromRpy(rpy) - R).norm(), 1e-13);
  }
  // gimbal lock: pitch = ±π/2, any roll and yaw
  for (double pitch : {kPi / 2, -kPi / 2}) {
    const Mat3 R = rotationFromRpy(Vec3(0.7, pitch, -0.4));
    const Vec3 rpy = rpyFromRotation(R);
    EXPECT_NEAR(rpy[1], pitch, 1e-7);
    EXPECT_LT((rotationFromRpy(rpy) - R).norm(), 1e-12);
  }
}

TEST(Rotation, RpyIsAboutFixedAxesXThenYThenZ) {
  const double r = 0.3, p = -0.5, y = 1.2;
  const Mat3 expected = rodrigues(Vec3::UnitZ(), y) * rodrigues(Vec3::UnitY(), p) *
                        rodrigues(Vec3::UnitX(), r);
  EXPECT_LT((rotationFromRpy(Vec3(r, p, y)) - expected).norm(), 1e-14);
  // a quarter turn about x takes y to z
  EXPECT_LT((rotationFromRpy(Vec3(kPi / 2, 0, 0)) * Vec3::UnitY() - Vec3::UnitZ()).norm(), 1e-15);
  // the quaternion of a half turn about z is [0, 0, 0, ±1]
  const Quat q = quaternionFromRotation(rotationFromRpy(Vec3(0, 0, kPi)));
  EXPECT_NEAR(std::abs(q[3]), 1.0, 1e-15);
}

void expectErrorIsItsDefinition(const Mat3& Rd, const Mat3& R, const char* what, int s) {
  const Vec3 e = orientationError(Rd, R);
  const double theta = e.norm();
  EXPECT_LE(theta, kPi + 1e-12) << what << " " << s;
  EXPECT_NEAR(theta, geodesicAngle(Rd, R), 1e-7) << what << " " << s;  // acos is ill-conditioned near 0, π
  EXPECT_NEAR(rotationAngle(Rd, R), theta, 1e-12) << what << " " << s;
  const Mat3 turned = theta > 0 ? rodrigues(e / theta, theta) * R : R;
  EXPECT_LT((turned - Rd).norm(), 1e-12) << what << " " << s;  // exp([e]×) R = R_d
  EXPECT_LT((rotationExp(e) * R - Rd).norm(), 1e-12) << what << " " << s;
  EXPECT_LT((rotationExp(rotationLog(Rd * R.transpose())) - Rd * R.transpose()).norm(), 1e-12);
}

TEST(Rotation, OrientationErrorIsTheShorterRotationFromRToRd) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int s = 0; s < 100; ++s) {
    const Mat3 R = randomRotation(rng);
    expectErrorIsItsDefinition(randomRotation(rng), R, "random pair", s);
    // a pair at a chosen angle about a chosen axis: the error is that rotation (the shorter way)
    const Vec3 axis = randomUnit(rng);
    const double angle = kPi * u(rng);
    const Mat3 Rd = rodrigues(axis, angle) * R;
    const Vec3 e = orientationError(Rd, R);
    EXPECT_LT((e - angle * axis).norm(), 1e-9 * (1.0 + 1.0 / (kPi - angle))) << s;
    // turning further than π: the error goes the other way round, by 2π − angle
    const Mat3 Rlong = rodrigues(axis, 2.0 * kPi - angle) * R;
    EXPECT_LT((orientationError(Rlong, R) + angle * axis).norm(), 1e-9 * (1.0 + 1.0 / (kPi - angle)));
  }
}

TEST(Rotation, OrientationErrorAtAndNearAHalfTurnAndNearZero) {
  std::mt19937 rng(3);
  for (int s = 0; s < 30; ++s) {
    const Mat3 R = randomRotation(rng);
    const Vec3 axis = randomUnit(rng);
    // exactly π (as exactly as a matrix can be): either sense, |e| = π, along ±axis
    const Mat3 Rd = rodrigues(axis, kPi) * R;
    const Vec3 e = orientationError(Rd, R);
    EXPECT_NEAR(e.norm(), kPi, 1e-7) << s;
    EXPECT_NEAR(std::abs(e.normalized().dot(axis)), 1.0, 1e-7) << s;
    expectErrorIsItsDefinition(Rd, R, "half turn", s);
    // just below π: the sense of the shorter way
    for (double gap : {1e-3, 1e-6}) {
      const Vec3 en = orientationError(rodrigues(axis, kPi - gap) * R, R);
      EXPECT_LT((en - (kPi - gap) * axis).norm(), 1e-8) << s << " gap " << gap;
      const Vec3 ep = orientationError(rodrigues(axis, kPi + gap) * R, R);  // = −(π − gap) about axis
      EXPECT_LT((ep + (kPi - gap) * axis).norm(), 1e-8) << s << " gap " << gap;
    }
    // tiny angles: first order e = angle · axis, no cancellation
    for (double small : {1e-5, 1e-9, 1e-13}) {
      const Vec3 es = orientationError(rodrigues(axis, small) * R, R);
      EXPECT_LT((es - small * axis).norm(), 1e-3 * small + 1e-14) << s << " angle " << small;
    }
    EXPECT_EQ(orientationError(R, R).norm() < 1e-15, true);
  }
}

}  // namespace
}  // namespace impnav
