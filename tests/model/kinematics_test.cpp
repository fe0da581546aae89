// Forward kinematics, the position Jacobian and J̇ q̇ of src/model/kinematics.cpp: the closed forms
// printed in shared/spec/robots.md, and every derivative against central finite differences.
// Random states with a fixed seed (IMPNAV_TEST_SEED overrides), near-singular poses included.
#include "impnav/model/kinematics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/random_states.hpp"

namespace impnav {
namespace {

using testsupport::StateSampler;

constexpr int kStates = 2000;

// The spec's closed forms (robots.md), written out independently of the chain.
Vec<3> elbow3Closed(const ArmParameters<3>& p, const Vec<3>& q) {
  const double L1 = p.base_height, L2 = p.links[1].length, L3 = p.links[2].length;
  const double r = L2 * std::cos(q[1]) + L3 * std::cos(q[1] + q[2]);
  return Vec<3>(std::cos(q[0]) * r, std::sin(q[0]) * r,
                L1 + L2 * std::sin(q[1]) + L3 * std::sin(q[1] + q[2]));
}

Vec<2> planar2Closed(const ArmParameters<2>& p, const Vec<2>& q) {
  const double L1 = p.links[0].length, L2 = p.links[1].length;
  return Vec<2>(L1 * std::cos(q[0]) + L2 * std::cos(q[0] + q[1]),
                L1 * std::sin(q[0]) + L2 * std::sin(q[0] + q[1]));
}

double reach(const ArmParameters<3>& p) {
  return p.base_height + p.links[1].length + p.links[2].length;
}
double reach(const ArmParameters<2>& p) { return p.links[0].length + p.links[1].length; }

TEST(Kinematics, Elbow3MatchesSpecClosedForm) {
  // Rounding only: a few ulps of the reach (0.79 m).
  StateSampler s(11);
  for (const auto& p : {elbow3Parameters(), s.perturbed(elbow3Parameters())}) {
    const Model<3> arm = buildModel(p);
    for (int k = 0; k < kStates; ++k) {
      const Vec<3> q = s.angles<3>(p);
      const Vec<3> x = toolPosition(arm, q);
      ASSERT_LT((x - elbow3Closed(p, q)).norm(), 1e-15 * 4 * reach(p)) << "q = " << q.transpose();
      ASSERT_EQ(forwardKinematics(arm, q).tool.head<3>(), x);
    }
  }
}

TEST(Kinematics, Planar2MatchesSpecClosedForm) {
  StateSampler s(12);
  for (const auto& p : {planar2Parameters(), s.perturbed(planar2Parameters())}) {
    const Model<2> arm = buildModel(p);
    for (int k = 0; k < kStates; ++k) {
      const Vec<2> q = s.angles<2>(p);
      ASSERT_LT((toolPosition(arm, q) - planar2Closed(p, q)).norm(), 1e-15 * 4 * reach(p))
          << "q = " << q.transpose();
      ASSERT_EQ(forwardKinematics(arm, q).tool.z(), 0.0);  // the planar arm stays in its plane
    }
  }
}

TEST(Kinematics, SignConventionOfTheSpec) {
  // At q = 0 elbow3 is stretched along +x0; a positive q2 or q3 raises the part beyond the joint;
  // a positive q1 turns towards +y0.
  const Model<3> arm = elbow3Model();
  const Vec<3> x0 = toolPosition(arm, Vec<3>(Vec<3>::Zero()));
  EXPECT_NEAR(x0[0], 0.6, 1e-16);
  EXPECT_EQ(x0[1], 0.0);
  EXPECT_NEAR(x0[2], 0.19, 1e-16);
  EXPECT_GT(toolPosition(arm, Vec<3>(0, 0.1, 0))[2], x0[2]);
  EXPECT_GT(toolPosition(arm, Vec<3>(0, 0, 0.1))[2], x0[2]);
  EXPECT_GT(toolPosition(arm, Vec<3>(0.1, 0, 0))[1], 0.0);
  const Model<2> p2 = planar2Model();
  EXPECT_GT(toolPosition(p2, Vec<2>(0.1, 0))[1], 0.0);
  EXPECT_GT(toolPosition(p2, Vec<2>(0, 0.1))[1], 0.0);
}

// Central differences of toolPosition with step h = 1e-5 rad: truncation h^2/6 |x'''| <= 2e-11 m
// (|x'''| <= reach), rounding ~ eps reach / h ~ 1e-11 m; the tolerance 1e-9 m/rad leaves room.
template <int N>
void checkJacobian(const ArmParameters<N>& p, StateSampler& s) {
  const Model<N> arm = buildModel(p);
  const double h = 1e-5;
  double worst = 0.0;
  for (int k = 0; k < kStates; ++k) {
    const Vec<N> q = s.angles<N>(p);
    Mat<N> fd;
    for (int j = 0; j < N; ++j) {
      Vec<N> qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      fd.col(j) = (toolPosition(arm, qp) - toolPosition(arm, qm)) / (2 * h);
    }
    const double err = (toolJacobian(arm, q) - fd).cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    ASSERT_LT(err, 1e-9 * reach(p)) << p.name << " q = " << q.transpose() << "\nJ =\n"
                                    << toolJacobian(arm, q) << "\nfinite differences =\n"
                                    << fd << "\n"
                                    << testsupport::seedText();
  }
  ::testing::Test::RecordProperty(p.name + "_jacobian_fd_max_abs", std::to_string(worst));
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  StateSampler s(13);
  checkJacobian(elbow3Parameters(), s);
  checkJacobian(planar2Parameters(), s);
  for (int k = 0; k < 5; ++k) {
    checkJacobian(s.perturbed(elbow3Parameters()), s);
    checkJacobian(s.perturbed(planar2Parameters()), s);
  }
}

// J̇ q̇ two ways along the path q(t) = q + q̇ t (on which q̈ = 0):
//  (a) d/dt [J(q(t))] q̇ by central differences in t, step chosen so the angle step is 1e-5 rad;
//      error <= ~1e-10 reach |q̇|^2, tolerance 1e-8 reach (1 + |q̇|^2);
//  (b) d²/dt² x(q(t)) by the second central difference, angle step 1e-4 rad; rounding
//      ~ eps reach / 1e-8 ~ 1e-8 reach |q̇|^2, tolerance 1e-6 reach (1 + |q̇|^2).
template <int N>
void checkJdotQd(const ArmParameters<N>& p, StateSampler& s) {
  const Model<N> arm = buildModel(p);
  for (int k = 0; k < kStates; ++k) {
    const Vec<N> q = s.angles<N>(p);
    const Vec<N> qd = k % 50 == 0 ? Vec<N>::Zero() : s.uniformVec<N>(-10.0, 10.0);
    const double speed = std::max(1.0, qd.norm());
    const Vec<N> a = toolJdotQd(arm, q, qd);
    const double scale = reach(p) * (1.0 + qd.squaredNorm());
    {
      const double h = 1e-5 / speed;
      const Vec<N> fd = (toolJacobian(arm, Vec<N>(q + qd * h)) * qd -
                         toolJacobian(arm, Vec<N>(q - qd * h)) * qd) /
                        (2 * h);
      ASSERT_LT((a - fd).norm(), 1e-8 * scale)
          << p.name << " q = " << q.transpose() << " qd = " << qd.transpose()
          << "\nJdot_qd = " << a.transpose() << "\nd/dt J qd = " << fd.transpose() << "\n"
          << testsupport::seedText();
    }
    {
      const double h = 1e-4 / speed;
      const Vec<N> fd = (toolPosition(arm, Vec<N>(q + qd * h)) - 2.0 * toolPosition(arm, q) +
                         toolPosition(arm, Vec<N>(q - qd * h))) /
                        (h * h);
      ASSERT_LT((a - fd).norm(), 1e-6 * scale)
          << p.name << " q = " << q.transpose() << " qd = " << qd.transpose()
          << "\nJdot_qd = " << a.transpose() << "\nd2x/dt2 = " << fd.transpose() << "\n"
          << testsupport::seedText();
    }
  }
}

TEST(Kinematics, JdotQdMatchesFiniteDifferences) {
  StateSampler s(14);
  checkJdotQd(elbow3Parameters(), s);
  checkJdotQd(planar2Parameters(), s);
  for (int k = 0; k < 5; ++k) {
    checkJdotQd(s.perturbed(elbow3Parameters()), s);
    checkJdotQd(s.perturbed(planar2Parameters()), s);
  }
}

TEST(Kinematics, JdotQdIsQuadraticInQd) {
  // J̇(q, q̇) q̇ is a quadratic form in q̇: scaling q̇ by s scales it by s^2, and it vanishes at rest.
  StateSampler s(15);
  const Model<3> arm = elbow3Model();
  for (int k = 0; k < 200; ++k) {
    const Vec<3> q = s.angles<3>(arm.params), qd = s.uniformVec<3>(-3, 3);
    const Vec<3> a = toolJdotQd(arm, q, qd);
    EXPECT_LT((toolJdotQd(arm, q, Vec<3>(-2.5 * qd)) - 6.25 * a).norm(), 1e-13 * (1 + a.norm()));
    EXPECT_EQ(toolJdotQd(arm, q, Vec<3>(Vec<3>::Zero())), Vec<3>::Zero());
  }
}

TEST(Kinematics, FramesAreRotations) {
  StateSampler s(16);
  const Model<3> arm = elbow3Model();
  for (int k = 0; k < 200; ++k) {
    const Frames<3> f = forwardKinematics(arm, s.angles<3>(arm.params));
    for (const Mat3& R : f.R) {
      EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
    }
    EXPECT_NEAR(f.R[1].col(2).z(), 0.0, 1e-15);                // joints 2 and 3 are horizontal
    EXPECT_LT((f.R[1].col(2) - f.R[2].col(2)).norm(), 1e-15);  // and parallel
    EXPECT_NEAR(f.o[0].z(), 0.19, 1e-16);                      // the shoulder at L1 on the z0 axis
  }
}

}  // namespace
}  // namespace impnav
