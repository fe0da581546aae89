// The rigid-body dynamics of src/model/dynamics.cpp checked against physics, not against itself:
// M symmetric positive definite, RNEA == CRBA, the Coriolis vector equal to the Christoffel form
// of M's derivatives (hence q̇ᵀ(Ṁ − 2C)q̇ = 0), power balance dE/dt = q̇ᵀ(τ − F), G = ∂V/∂q,
// friction that dissipates, and a payload that is exactly a point mass at the tool point.
// Random states with a fixed seed (IMPNAV_TEST_SEED overrides), near-singular poses included.
#include "impnav/model/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "impnav/model/kinematics.hpp"
#include "support/random_states.hpp"

namespace impnav {
namespace {

using testsupport::StateSampler;

// Central differences in q with step h = 1e-6 rad: truncation h^2/6 |M'''| ~ 1e-13 |M|, rounding
// ~ eps |M| / h ~ 1e-10 |M|: derivative checks use 1e-8 relative to the natural scale.
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-8;

template <int N>
Mat<N> dMassDq(const Model<N>& arm, const Vec<N>& q, int k) {
  Vec<N> qp = q, qm = q;
  qp[k] += kFdStep;
  qm[k] -= kFdStep;
  return (massMatrix(arm, qp) - massMatrix(arm, qm)) / (2 * kFdStep);
}

template <int N>
double potential(const Model<N>& arm, const Vec<N>& q) {
  return totalEnergy(arm, q, Vec<N>(Vec<N>::Zero()));
}

template <int N>
std::string where(const ArmParameters<N>& p, const Vec<N>& q, const Vec<N>& qd) {
  std::ostringstream s;
  s.precision(17);
  s << p.name << " q = (" << q.transpose() << "), qd = (" << qd.transpose() << "); "
    << testsupport::seedText();
  return s.str();
}

// -------------------------------------------------------------------------------------------
// M symmetric positive definite, 5000 states per arm, a third of them near a singular pose.

template <int N>
double minEigenvalueOverStates(const ArmParameters<N>& p, StateSampler& s, int count) {
  const Model<N> arm = buildModel(p);
  double lowest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < count; ++k) {
    const Vec<N> q = s.angles<N>(p);
    const Mat<N> M = massMatrix(arm, q);
    EXPECT_TRUE(M.allFinite()) << where(p, q, Vec<N>(Vec<N>::Zero()));
    EXPECT_EQ(M, M.transpose()) << where(p, q, Vec<N>(Vec<N>::Zero()));
    const Eigen::SelfAdjointEigenSolver<Mat<N>> eig(M);
    const double lambda = eig.eigenvalues().minCoeff();
    EXPECT_GT(lambda, 0.0) << where(p, q, Vec<N>(Vec<N>::Zero())) << "\nM =\n" << M;
    EXPECT_EQ(M.llt().info(), Eigen::Success);
    lowest = std::min(lowest, lambda);
    // q1 is a cyclic coordinate: M does not depend on it.
    Vec<N> q_turned = q;
    q_turned[0] = s.uniform(-kPi, kPi);
    EXPECT_LT((massMatrix(arm, q_turned) - M).norm(), 1e-14 * M.norm()) << where(p, q, q);
  }
  return lowest;
}

TEST(Dynamics, MassMatrixSymmetricPositiveDefinite) {
  StateSampler s(21);
  const double e3 = minEigenvalueOverStates(elbow3Parameters(), s, 5000);
  const double e2 = minEigenvalueOverStates(planar2Parameters(), s, 5000);
  std::printf("[ dynamics ] smallest eigenvalue of M: elbow3 %.4g, planar2 %.4g kg m^2\n", e3, e2);
  // The exact minimum over q, reached at the singular poses the sampler visits (so this also
  // shows they were visited). elbow3: M = diag(M11, B(q3)) with M11 >= Izz1 = 0.1 and the block
  // B = [0.47 + 0.18 c3, 0.145 + 0.09 c3; ., 0.145], whose smallest eigenvalue is least at q3 = 0
  // (det B = 0.047125 - 0.0081 c3^2 is least and its trace largest there). planar2:
  // det M = m1 m2 L1² L2² + m2² L1² L2² sin² q2 and the trace are worst at q2 = 0, where
  // M = [0.9 0.36; 0.36 0.18].
  auto smallest = [](double a, double b, double c) {  // of the symmetric [a b; b c]
    return 0.5 * (a + c - std::sqrt((a - c) * (a - c) + 4 * b * b));
  };
  const double bound3 = smallest(0.65, 0.235, 0.145), bound2 = smallest(0.9, 0.36, 0.18);
  EXPECT_GT(e3, bound3 * (1 - 1e-12));
  EXPECT_LT(e3, bound3 + 1e-6);
  EXPECT_GT(e2, bound2 * (1 - 1e-12));
  EXPECT_LT(e2, bound2 + 1e-6);
  for (int k = 0; k < 50; ++k) {
    EXPECT_GT(minEigenvalueOverStates(s.perturbed(elbow3Parameters()), s, 40), 0.0);
    EXPECT_GT(minEigenvalueOverStates(s.perturbed(planar2Parameters()), s, 40), 0.0);
  }
}

TEST(Dynamics, Planar2MassMatrixIsTheSpecsClosedForm) {
  // robots.md: M11 = m2 L2² + 2 m2 L1 L2 cos q2 + (m1 + m2) L1², M12 = m2 L2² + m2 L1 L2 cos q2,
  // M22 = m2 L2² (point masses at the distal ends).
  StateSampler s(22);
  const Model<2> arm = planar2Model();
  const double m1 = 2, m2 = 2, L1 = 0.3, L2 = 0.3;
  for (int k = 0; k < 2000; ++k) {
    const Vec<2> q = s.angles<2>(arm.params);
    const double c2 = std::cos(q[1]);
    Mat<2> M;
    M << m2 * L2 * L2 + 2 * m2 * L1 * L2 * c2 + (m1 + m2) * L1 * L1,
        m2 * L2 * L2 + m2 * L1 * L2 * c2, m2 * L2 * L2 + m2 * L1 * L2 * c2, m2 * L2 * L2;
    ASSERT_LT((massMatrix(arm, q) - M).norm(), 1e-15 * M.norm() * 4) << q.transpose();
  }
}

// -------------------------------------------------------------------------------------------
// RNEA vs CRBA.

template <int N>
void checkRneaCrba(const ArmParameters<N>& p, StateSampler& s, int count) {
  const Model<N> arm = buildModel(p);
  for (int k = 0; k < count; ++k) {
    const Vec<N> q = s.angles<N>(p), qd = s.rates<N>(), qdd = s.uniformVec<N>(-20, 20);
    const Mat<N> M = massMatrix(arm, q);
    const Vec<N> b = bias(arm, q, qd);
    const Vec<N> G = gravityTorque(arm, q);
    const Vec<N> tau = inverseDynamics(arm, q, qd, qdd);
    // 1e-12 relative to the size of the terms (rounding ~ 1e-15 of it)
    const double scale = M.norm() * (qdd.norm() + qd.squaredNorm()) + G.norm() + 1e-12;
    ASSERT_LT((tau - (M * qdd + b)).norm(), 1e-12 * scale) << where(p, q, qd);
    ASSERT_LT((inverseDynamicsNoGravity(arm, q, qd, qdd) - (M * qdd + b - G)).norm(), 1e-12 * scale)
        << where(p, q, qd);
    // column j of M is the torque for q̈ = e_j at rest without gravity (how CRBA must agree)
    for (int j = 0; j < N; ++j) {
      const Vec<N> column =
          inverseDynamicsNoGravity(arm, q, Vec<N>(Vec<N>::Zero()), Vec<N>(Vec<N>::Unit(j)));
      ASSERT_LT((column - M.col(j)).norm(), 1e-14 * M.norm()) << where(p, q, qd);
    }
    // forward dynamics inverts inverse dynamics (no friction)
    const Vec<N> qdd_back = forwardDynamics(arm, q, qd, tau);
    ASSERT_LT((qdd_back - qdd).norm(), 1e-10 * (1 + qdd.norm())) << where(p, q, qd);
  }
}

TEST(Dynamics, InverseDynamicsEqualsMassMatrixTimesQddPlusBias) {
  StateSampler s(23);
  checkRneaCrba(elbow3Parameters(), s, 2000);
  checkRneaCrba(planar2Parameters(), s, 2000);
  auto payload = elbow3Parameters();
  payload.payload = 1.2;
  checkRneaCrba(payload, s, 500);
  for (int k = 0; k < 50; ++k) {
    checkRneaCrba(s.perturbed(elbow3Parameters()), s, 20);
    checkRneaCrba(s.perturbed(planar2Parameters()), s, 20);
  }
}

// -------------------------------------------------------------------------------------------
// Coriolis: C q̇ (from RNEA) equals the Christoffel form of ∂M/∂q (from CRBA), and the power
// identity q̇ᵀ Ṁ q̇ = 2 q̇ᵀ C q̇ with Ṁ = Σ_k ∂M/∂q_k q̇_k. The Christoffel C is the one for which
// Ṁ − 2C is skew; checking RNEA's C q̇ against it component by component is the strong form
// (a wrong C q̇ can still satisfy the scalar identity, e.g. any error orthogonal to q̇).

template <int N>
void checkCoriolis(const ArmParameters<N>& p, StateSampler& s, int count, double& worst) {
  const Model<N> arm = buildModel(p);
  for (int n = 0; n < count; ++n) {
    const Vec<N> q = s.angles<N>(p), qd = s.uniformVec<N>(-5, 5);
    std::array<Mat<N>, N> dM;  // ∂M/∂q_k
    for (int k = 0; k < N; ++k) dM[k] = dMassDq(arm, q, k);
    Mat<N> Mdot = Mat<N>::Zero(), C = Mat<N>::Zero();
    for (int k = 0; k < N; ++k) Mdot += dM[k] * qd[k];
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j)
        for (int k = 0; k < N; ++k)
          C(i, j) += 0.5 * (dM[k](i, j) + dM[j](i, k) - dM[i](j, k)) * qd[k];
    const Vec<N> c = bias(arm, q, qd) - gravityTorque(arm, q);  // RNEA's C(q, q̇) q̇
    const double scale = massMatrix(arm, q).norm() * qd.squaredNorm();
    const double err = (c - C * qd).norm() / scale;
    worst = std::max(worst, err);
    ASSERT_LT(err, kFdTol) << where(p, q, qd) << "\nC qd (RNEA) = " << c.transpose()
                           << "\nChristoffel   = " << (C * qd).transpose();
    // The power identity with RNEA's vector: q̇ᵀ Ṁ q̇ = 2 q̇ᵀ C q̇.
    ASSERT_LT(std::abs(qd.dot(Mdot * qd) - 2.0 * qd.dot(c)), kFdTol * scale * qd.squaredNorm())
        << where(p, q, qd);
    // Ṁ − 2C is skew for the Christoffel C (an identity of the construction, given M symmetric;
    // it pins the convention of C used above).
    const Mat<N> S = Mdot - 2.0 * C;
    ASSERT_LT((S + S.transpose()).norm(), 1e-12 * (1 + Mdot.norm())) << where(p, q, qd);
  }
}

TEST(Dynamics, CoriolisIsChristoffelFormAndMdotMinus2CIsSkew) {
  StateSampler s(24);
  double worst3 = 0.0, worst2 = 0.0;
  checkCoriolis(elbow3Parameters(), s, 1000, worst3);
  checkCoriolis(planar2Parameters(), s, 1000, worst2);
  for (int k = 0; k < 30; ++k) {
    checkCoriolis(s.perturbed(elbow3Parameters()), s, 10, worst3);
    checkCoriolis(s.perturbed(planar2Parameters()), s, 10, worst2);
  }
  std::printf("[ dynamics ] C qd vs Christoffel(dM/dq): elbow3 %.2e, planar2 %.2e (relative)\n",
              worst3, worst2);
}

// -------------------------------------------------------------------------------------------
// Power balance: along any motion, dE/dt = q̇ᵀ (τ − F(q̇)). dE/dt by central differences along
// (q + q̇ t, q̇ + q̈ t), which has the true trajectory's first derivative at t = 0; q̈ from
// forwardDynamics with τ and friction. Step 1e-6 s; tolerance 1e-7 of the power scale.

template <int N>
void checkPower(ArmParameters<N> p, StateSampler& s, int count, bool friction) {
  if (friction) {
    p.viscous = s.uniformVec<N>(0.0, 0.5);
    p.coulomb = s.uniformVec<N>(0.0, 0.3);
  }
  const Model<N> arm = buildModel(p);
  const double h = 1e-6;
  for (int k = 0; k < count; ++k) {
    const Vec<N> q = s.angles<N>(p), qd = s.uniformVec<N>(-3, 3), tau = s.torques<N>();
    const Vec<N> qdd = forwardDynamics(arm, q, qd, tau);
    const double dE = (totalEnergy(arm, Vec<N>(q + qd * h), Vec<N>(qd + qdd * h)) -
                       totalEnergy(arm, Vec<N>(q - qd * h), Vec<N>(qd - qdd * h))) /
                      (2 * h);
    const Vec<N> F = frictionTorque(p, qd);
    const double power = qd.dot(tau - F);
    const Mat<N> M = massMatrix(arm, q);
    const double scale =
        qd.norm() * (tau.norm() + F.norm() + M.norm() * qdd.norm() + gravityTorque(arm, q).norm()) +
        1e-9;
    ASSERT_NEAR(dE, power, 1e-7 * scale) << where(p, q, qd);
    if (friction) {
      EXPECT_GE(qd.dot(F), 0.0) << "friction must dissipate: " << where(p, q, qd);
    }
  }
}

TEST(Dynamics, PowerBalance) {
  StateSampler s(25);
  checkPower(elbow3Parameters(), s, 1000, false);
  checkPower(planar2Parameters(), s, 1000, false);
  checkPower(elbow3Parameters(), s, 1000, true);
  checkPower(planar2Parameters(), s, 1000, true);
  for (int k = 0; k < 20; ++k) checkPower(s.perturbed(elbow3Parameters()), s, 20, true);
}

// -------------------------------------------------------------------------------------------
// Gravity torque is the gradient of the potential energy (central differences, 1e-6 rad).

template <int N>
void checkGravity(const ArmParameters<N>& p, StateSampler& s, int count) {
  const Model<N> arm = buildModel(p);
  for (int k = 0; k < count; ++k) {
    const Vec<N> q = s.angles<N>(p);
    Vec<N> grad;
    for (int j = 0; j < N; ++j) {
      Vec<N> qp = q, qm = q;
      qp[j] += kFdStep;
      qm[j] -= kFdStep;
      grad[j] = (potential(arm, qp) - potential(arm, qm)) / (2 * kFdStep);
    }
    double mass = 0.0;
    for (double m : arm.body_mass) mass += m;
    const double scale = mass * p.gravity.norm() * 1.0 + 1e-12;  // |G| <= m g reach (reach < 1 m)
    ASSERT_LT((gravityTorque(arm, q) - grad).norm(), kFdTol * scale)
        << where(p, q, q) << "\nG = " << gravityTorque(arm, q).transpose()
        << "\ndV/dq = " << grad.transpose();
  }
}

TEST(Dynamics, GravityTorqueIsGradientOfPotential) {
  StateSampler s(26);
  checkGravity(elbow3Parameters(), s, 2000);
  auto p2 = planar2Parameters();
  p2.gravity = Vec3(0.0, -9.81, 0.0);
  checkGravity(p2, s, 2000);
  for (int k = 0; k < 50; ++k) {
    checkGravity(s.perturbed(elbow3Parameters()), s, 20);
    checkGravity(s.perturbed(planar2Parameters()), s, 20);
  }
  // Planar2 in its default horizontal plane feels no gravity at all.
  EXPECT_EQ(gravityTorque(planar2Model(), Vec<2>(0.4, -1.0)), Vec<2>::Zero());
}

TEST(Dynamics, GravityHoldsTheElbowArmUp) {
  // Stretched horizontally, the shoulder must push up (positive q2 raises): G2 = g (m2 L2/2 +
  // m3 (L2 + L3/2)) = 9.81 (0.3 + 0.9) = 11.772, G3 = g m3 L3/2 = 2.943 (the spec's values).
  const Vec<3> G = gravityTorque(elbow3Model(), Vec<3>(Vec<3>::Zero()));
  EXPECT_NEAR(G[1], 11.772, 1e-12);
  EXPECT_NEAR(G[2], 2.943, 1e-12);
  // Pointing straight up (q2 = pi/2, q3 = 0) no torque is needed.
  EXPECT_LT(gravityTorque(elbow3Model(), Vec<3>(0.3, kPi / 2, 0.0)).norm(), 1e-14);
}

// -------------------------------------------------------------------------------------------
// Friction: τ_f = v q̇ + c sign(q̇) with sign(0) = 0, and it enters forward dynamics as −τ_f.

TEST(Dynamics, FrictionSignAndEffect) {
  auto p = elbow3Parameters();
  p.viscous = Vec<3>(0.5, 0.2, 0.1);
  p.coulomb = Vec<3>(0.3, 0.4, 0.05);
  const Vec<3> qd(2.0, -1.0, 0.0);
  const Vec<3> F = frictionTorque(p, qd);
  EXPECT_DOUBLE_EQ(F[0], 0.5 * 2.0 + 0.3);
  EXPECT_DOUBLE_EQ(F[1], -0.2 * 1.0 - 0.4);
  EXPECT_EQ(F[2], 0.0);  // at rest: no Coulomb torque, sign(0) = 0
  EXPECT_EQ(frictionTorque(p, Vec<3>(Vec<3>::Zero())), Vec<3>::Zero());

  const Model<3> with = buildModel(p);
  const Model<3> without = elbow3Model();
  StateSampler s(27);
  for (int k = 0; k < 500; ++k) {
    const Vec<3> q = s.angles<3>(p), v = s.uniformVec<3>(-3, 3), tau = s.torques<3>();
    const Vec<3> a_with = forwardDynamics(with, q, v, tau);
    const Vec<3> a_without = forwardDynamics(without, q, v, tau);
    // M (q̈_without − q̈_with) = τ_f, exactly the friction torque
    const Vec<3> Ff = massMatrix(without, q) * (a_without - a_with);
    ASSERT_LT((Ff - frictionTorque(p, v)).norm(), 1e-12 * (1 + Ff.norm())) << where(p, q, v);
    // and it opposes the motion: the friction power is never positive
    ASSERT_GE(v.dot(frictionTorque(p, v)), 0.0);
  }
}

// -------------------------------------------------------------------------------------------
// Payload: a point mass w at the tool point adds w Jᵀ J to M and w Jᵀ (J̇ q̇ − g) to the bias,
// with J, J̇ q̇ from the kinematics (independent of how buildModel folds it into the last link).

template <int N>
void checkPayload(ArmParameters<N> p, double w, StateSampler& s, int count) {
  const Model<N> bare = buildModel(p);
  p.payload = w;
  const Model<N> loaded = buildModel(p);
  const Vec<N> g = p.gravity.template head<N>();
  for (int k = 0; k < count; ++k) {
    const Vec<N> q = s.angles<N>(p), qd = s.rates<N>();
    const Mat<N> J = toolJacobian(bare, q);
    const Mat<N> dM = massMatrix(loaded, q) - massMatrix(bare, q);
    const Vec<N> db = bias(loaded, q, qd) - bias(bare, q, qd);
    const Vec<N> a = toolJdotQd(bare, q, qd);
    const double Mscale = massMatrix(loaded, q).norm();
    ASSERT_LT((dM - w * J.transpose() * J).norm(), 1e-13 * Mscale) << where(p, q, qd);
    const double bscale = Mscale * qd.squaredNorm() + gravityTorque(loaded, q).norm() + 1e-12;
    ASSERT_LT((db - w * J.transpose() * (a - g)).norm(), 1e-12 * bscale) << where(p, q, qd);
    // the tool point does not move with the payload
    ASSERT_EQ(toolPosition(loaded, q), toolPosition(bare, q));
  }
}

TEST(Dynamics, PayloadIsAPointMassAtTheToolPoint) {
  StateSampler s(28);
  checkPayload(elbow3Parameters(), 1.5, s, 1000);
  auto p2 = planar2Parameters();
  p2.gravity = Vec3(1.0, -9.81, 0.0);
  checkPayload(p2, 0.8, s, 1000);
  checkPayload(planar2Parameters(), 3.0, s, 500);
  for (int k = 0; k < 20; ++k) {
    auto p3 = s.perturbed(elbow3Parameters());
    p3.payload = 0.0;
    checkPayload(p3, s.uniform(0.1, 3.0), s, 20);
  }
  // Payload changes energy by exactly w (½ |v_tool|² − g·x_tool).
  auto p = elbow3Parameters();
  const Model<3> bare = buildModel(p);
  p.payload = 2.0;
  const Model<3> loaded = buildModel(p);
  const Vec<3> q(0.3, -0.2, -1.0), qd(0.4, 1.0, -2.0);
  const Vec<3> v = toolJacobian(bare, q) * qd;
  const double dE = totalEnergy(loaded, q, qd) - totalEnergy(bare, q, qd);
  EXPECT_NEAR(dE, 2.0 * (0.5 * v.squaredNorm() - p.gravity.dot(toolPosition(bare, q))), 1e-13);
}

}  // namespace
}  // namespace impnav
