// The reference values of shared/spec/robots.md, reproduced by the generic algorithms.
#include <gtest/gtest.h>

#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

constexpr double kTol = 5e-9;  // the spec prints 9 significant digits

TEST(ReferenceValues, Elbow3AtZero) {
  const auto arm = elbow3Model();
  const Vec<3> q = Vec<3>::Zero();
  Mat<3> M_ref;
  M_ref << 0.75, 0, 0, 0, 0.65, 0.235, 0, 0.235, 0.145;
  EXPECT_TRUE(massMatrix(arm, q).isApprox(M_ref, 1e-12)) << massMatrix(arm, q);
  const Vec<3> b = bias(arm, q, Vec<3>(Vec<3>::Zero()));
  EXPECT_NEAR(b[0], 0.0, 1e-12);
  EXPECT_NEAR(b[1], 11.772, 1e-12);
  EXPECT_NEAR(b[2], 2.943, 1e-12);
}

TEST(ReferenceValues, Elbow3InMotion) {
  const auto arm = elbow3Model();
  const Vec<3> q(0.3, -0.7, 1.1), qd(0.5, -1.2, 2.0), tau(1, -2, 0.5);
  const Vec<3> x = toolPosition(arm, q);
  EXPECT_NEAR(x[0], 0.483181448, kTol);
  EXPECT_NEAR(x[1], 0.149465537, kTol);
  EXPECT_NEAR(x[2], 0.113560197, kTol);
  const Mat<3> M = massMatrix(arm, q);
  EXPECT_NEAR(M(0, 0), 0.540501495, kTol);
  EXPECT_NEAR(M(1, 1), 0.551647302, kTol);
  EXPECT_NEAR(M(1, 2), 0.185823651, kTol);
  EXPECT_NEAR(M(2, 1), 0.185823651, kTol);
  EXPECT_NEAR(M(2, 2), 0.145, kTol);
  EXPECT_NEAR(M(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(M(0, 2), 0.0, 1e-14);
  const Vec<3> b = bias(arm, q, qd);
  EXPECT_NEAR(b[0], -0.318419164, kTol);
  EXPECT_NEAR(b[1], 9.49399360, 5e-8);
  EXPECT_NEAR(b[2], 2.84579687, 5e-8);
  const Vec<3> qdd = forwardDynamics(arm, q, qd, tau);
  EXPECT_NEAR(qdd[0], 2.43925165, 5e-8);
  EXPECT_NEAR(qdd[1], -27.0736263, 5e-7);
  EXPECT_NEAR(qdd[2], 18.5180911, 5e-7);
}

TEST(ReferenceValues, Planar2) {
  auto params = planar2Parameters();
  const Vec<2> q(0.3, 1.0), qd(0.5, -0.7), tau = Vec<2>::Zero();
  {
    const auto arm = buildModel(params);
    const Mat<2> M = massMatrix(arm, q);
    EXPECT_NEAR(M(0, 0), 0.734508830, kTol);
    EXPECT_NEAR(M(0, 1), 0.277254415, kTol);
    EXPECT_NEAR(M(1, 0), 0.277254415, kTol);
    EXPECT_NEAR(M(1, 1), 0.18, kTol);
    const Vec<2> b = bias(arm, q, qd);
    EXPECT_NEAR(b[0], 0.0318076032, 5e-10);
    EXPECT_NEAR(b[1], 0.0378661943, 5e-10);
    const Vec<2> qdd = forwardDynamics(arm, q, qd, tau);
    EXPECT_NEAR(qdd[0], 0.0862498158, 5e-10);
    EXPECT_NEAR(qdd[1], -0.343218536, 5e-9);
  }
  params.gravity = Vec3(0.0, -9.81, 0.0);
  {
    const auto arm = buildModel(params);
    const Vec<2> b = bias(arm, q, qd);
    EXPECT_NEAR(b[0], 12.8525269, 5e-7);
    EXPECT_NEAR(b[1], 1.61236430, 5e-8);
    const Vec<2> qdd = forwardDynamics(arm, q, qd, tau);
    EXPECT_NEAR(qdd[0], -33.7254512, 5e-7);
    EXPECT_NEAR(qdd[1], 42.9898108, 5e-7);
  }
}

}  // namespace
}  // namespace impnav
