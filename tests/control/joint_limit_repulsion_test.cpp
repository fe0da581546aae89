// jointLimitRepulsionTorque (src/control/joint_limit_repulsion.cpp) on the bundled Panda: alone
// the torque accelerates the joint's distance to its limit by exactly f (the chain's forward
// dynamics, at both limits, with the joint approaching and leaving), the field is −m ∇U of the
// potential U = Kq (Rq − r)³ / 3 (finite differences), zero outside Rq, the field continuous at
// Rq (the damper jumps by Bq |ṙ| there, as the thesis' tool damper does), the stopping argument
// behind the default gains, a locked joint (JointLock) gets nothing and a free one r̈ = f of the
// arm with the lock held, and no allocation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "impnav/control/joint_limit_repulsion.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_rnea.hpp"
#include "support/alloc_counter.hpp"
#include "support/chain_states.hpp"

namespace impnav {
namespace {

using testsupport::pandaReady;

const Chain& panda() {
  static const Chain arm = loadBundledArm("panda");
  return arm;
}

// Kinematics and the factored mass matrix at q, as chainImpedanceModel leaves them.
void modelAt(const Chain& arm, ChainData& kin, const ChainVec& q) {
  chainKinematics(arm, kin, q);
  chainMassMatrix(arm, kin);
  kin.llt.compute(kin.M);
}

// The law written out for one limit at distance r approaching at ṙ (the test's own copy).
double force(const RepulsionParams& p, double r, double rd) {
  if (r >= p.range) return 0.0;
  const double s = std::max(r, 0.0) - p.range;
  return p.gain * s * s + p.damping * std::max(0.0, -rd);
}

RepulsionParams law() {
  RepulsionParams p = defaultJointLimitRepulsion();
  p.enabled = true;
  return p;
}

TEST(JointLimitRepulsion, TheDefaultGainsStopAJointAtThePandasFastestRateWithinTheRange) {
  const RepulsionParams p = defaultJointLimitRepulsion();
  EXPECT_FALSE(p.enabled);  // an option
  EXPECT_DOUBLE_EQ(p.range, 0.2);
  EXPECT_NEAR(p.damping, 2.61 / 0.2, 1e-12);
  EXPECT_NEAR(p.gain, 3.0 * 2.61 * 2.61 / (2.0 * 0.008), 1e-9);
  // the decoupled closed loop r̈ = f (the test below shows the torque gives exactly that),
  // entering the range at 2.61 rad/s, each part alone (RK4 at 10 µs)
  for (int part = 0; part < 2; ++part) {
    RepulsionParams q = p;
    (part == 0 ? q.gain : q.damping) = 0.0;
    double r = p.range, rd = -kJointLimitRepulsionSpeed, r_min = r;
    const double h = 1e-5;
    auto acc = [&](double x, double v) { return force(q, x, v); };
    for (int k = 0; k < 200000 && rd < 0.0; ++k) {
      const double k1v = acc(r, rd), k1x = rd;
      const double k2v = acc(r + 0.5 * h * k1x, rd + 0.5 * h * k1v), k2x = rd + 0.5 * h * k1v;
      const double k3v = acc(r + 0.5 * h * k2x, rd + 0.5 * h * k2v), k3x = rd + 0.5 * h * k2v;
      const double k4v = acc(r + h * k3x, rd + h * k3v), k4x = rd + h * k3v;
      r += h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
      rd += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      r_min = std::min(r_min, r);
    }
    // the field alone comes to rest at the limit (its work over Rq is the kinetic energy); the
    // damper alone approaches it exponentially (after 2 s, e^{-26} of the speed is left)
    EXPECT_NEAR(r_min, 0.0, 2e-4) << (part == 0 ? "damper" : "field");
    EXPECT_GT(r_min, -2e-4);
  }
}

// Alone (with the bias and friction compensated), the torque makes the joint's distance to its
// limit accelerate by exactly f: r̈ = ±q̈_i of the chain's forward dynamics.
TEST(JointLimitRepulsion, AloneItAcceleratesTheJointsDistanceByExactlyF) {
  const Chain& arm = panda();
  const RepulsionParams p = law();
  ChainData kin = makeChainData(arm), fd = makeChainData(arm);
  JointLimitRepulsionData d = makeJointLimitRepulsionData(arm);
  ChainVec friction = ChainVec::Zero(7), tau = ChainVec::Zero(7);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    ChainVec q, qd;
    testsupport::stateNear(pandaReady(), 0.2, 1.5, rng, q, qd);
    const int i = trial % 7;
    const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
    const bool upper = (trial / 7) % 2 == 1;
    // r in [−0.05, Rq): inside, at the limit, and past it (the field saturated)
    const double r = -0.05 + u(rng) * (p.range + 0.05);
    q[i] = upper ? j.q_max - r : j.q_min + r;
    modelAt(arm, kin, q);
    jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
    ASSERT_EQ(d.active, 1);
    for (int k = 0; k < 7; ++k)
      if (k != i) {
        EXPECT_EQ(d.tau[k], 0.0);
      }
    const double rd = upper ? -qd[i] : qd[i];
    const double f = force(p, r, rd);
    ASSERT_GT(f, 0.0);
    chainKinematics(arm, fd, q);
    chainBias(arm, fd, qd);
    chainFriction(arm, qd, friction);
    tau = fd.bias + friction + d.tau;
    chainForwardDynamics(arm, fd, q, qd, tau);
    const double rdd = upper ? -fd.qdd[i] : fd.qdd[i];
    EXPECT_NEAR(rdd, f, 1e-9 * f) << "joint " << i << (upper ? " upper" : " lower") << " r " << r;
    ++checked;
  }
  EXPECT_EQ(checked, 200);
}

TEST(JointLimitRepulsion, TheFieldIsMinusMTimesTheGradientOfItsPotential) {
  const Chain& arm = panda();
  const RepulsionParams p = law();
  ChainData kin = makeChainData(arm);
  JointLimitRepulsionData d = makeJointLimitRepulsionData(arm);
  // U(q) = Σ over the limits within Rq of Kq (Rq − r(q))³ / 3, r(q) from the joint values
  auto potential = [&](const ChainVec& q) {
    double U = 0.0;
    for (int i = 0; i < 7; ++i) {
      const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
      for (const double r : {q[i] - j.q_min, j.q_max - q[i]})
        if (r < p.range) U += p.gain * std::pow(p.range - r, 3) / 3.0;
    }
    return U;
  };
  ChainVec q = pandaReady();
  q[3] = arm.joints[3].q_max - 0.07;  // joint 4 near its upper limit
  q[5] = arm.joints[5].q_min + 0.12;  // joint 6 near its lower one
  const ChainVec qd = ChainVec::Zero(7);
  modelAt(arm, kin, q);
  jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
  EXPECT_EQ(d.active, 2);
  EXPECT_EQ(d.closest_joint, 3);
  EXPECT_NEAR(d.closest, 0.07, 1e-12);
  const ChainMat Minv = kin.llt.solve(ChainMat::Identity(7, 7));
  for (int i = 0; i < 7; ++i) {
    const double h = 1e-6;
    ChainVec qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    const double dU = (potential(qp) - potential(qm)) / (2 * h);
    const double m = 1.0 / Minv(i, i);
    EXPECT_NEAR(d.tau[i], -m * dU, 1e-6 * (1.0 + std::abs(m * dU))) << "joint " << i;
  }
  EXPECT_GT(d.tau[5], 0.0);  // pushed up, off the lower limit
  EXPECT_LT(d.tau[3], 0.0);  // pushed down, off the upper limit
}

TEST(JointLimitRepulsion, ZeroOutsideTheRangeContinuousAtItAndNeverBrakesALeavingJoint) {
  const Chain& arm = panda();
  const RepulsionParams p = law();
  ChainData kin = makeChainData(arm);
  JointLimitRepulsionData d = makeJointLimitRepulsionData(arm);
  const ChainJoint& j = arm.joints[5];
  ChainVec qd = ChainVec::Zero(7);
  // every joint farther than Rq from its limits, moving toward them: nothing
  ChainVec q = pandaReady();
  qd.setConstant(-2.0);
  modelAt(arm, kin, q);
  jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
  EXPECT_EQ(d.active, 0);
  EXPECT_EQ(d.tau.cwiseAbs().maxCoeff(), 0.0);
  // joint 6 just outside and just inside Rq of its lower limit
  const double eps = 1e-9;
  for (const double qdi : {0.0, 1.0, -1.0}) {  // at rest, leaving, approaching
    qd.setZero();
    qd[5] = qdi;
    q[5] = j.q_min + p.range + eps;
    modelAt(arm, kin, q);
    jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
    EXPECT_EQ(d.tau[5], 0.0);
    q[5] = j.q_min + p.range - eps;
    modelAt(arm, kin, q);
    jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
    const ChainMat Minv = kin.llt.solve(ChainMat::Identity(7, 7));
    const double m = 1.0 / Minv(5, 5);
    if (qdi >= 0.0) {  // the field alone: continuous (Kq eps² m)
      EXPECT_LE(std::abs(d.tau[5]), p.gain * 4 * eps * eps * m);
    } else {  // approaching: the damper's jump at Rq, m Bq |ṙ|, as the thesis' damper at R
      EXPECT_NEAR(d.tau[5], m * p.damping * 1.0, 1e-9 * m * p.damping);
    }
  }
  // leaving the limit fast, well inside the range: the field only, never a brake
  q[5] = j.q_min + 0.05;
  qd.setZero();
  qd[5] = 2.0;
  modelAt(arm, kin, q);
  jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
  const double field = d.tau[5];
  qd[5] = 0.0;
  jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
  EXPECT_EQ(d.tau[5], field);
  EXPECT_GT(field, 0.0);
  // disabled: nothing, but the closest limit is still reported
  RepulsionParams off = p;
  off.enabled = false;
  jointLimitRepulsionTorque(arm, off, d, kin, q, qd);
  EXPECT_EQ(d.tau.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(d.closest_joint, 5);
  EXPECT_NEAR(d.closest, 0.05, 1e-12);
}

// With joint 2 locked on its stop (control/joint_stops.hpp): joint 2 gets nothing even within Rq,
// and joint 4's distance accelerates by exactly f in the arm with joint 2 held (its forward
// dynamics: M_FF q̈_F = τ_F − bias_F − friction_F, q̈_2 = 0).
TEST(JointLimitRepulsion, ALockedJointGetsNothingAndAFreeOneItsFOfTheHeldArm) {
  const Chain& arm = panda();
  const RepulsionParams p = law();
  ChainData kin = makeChainData(arm);
  JointLimitRepulsionData d = makeJointLimitRepulsionData(arm);
  JointLock lock = makeJointLock(7);
  ChainVec q = pandaReady();
  q[1] = arm.joints[1].q_max;         // joint 2 on its upper stop
  q[3] = arm.joints[3].q_max - 0.1;   // joint 4 within Rq of its upper limit
  ChainVec qd = ChainVec::Zero(7);
  qd[3] = 0.4;                        // approaching it
  modelAt(arm, kin, q);
  const std::array<int, 1> held{1};
  lockJoints(kin, held, lock);
  jointLimitRepulsionTorque(arm, p, d, kin, q, qd, &lock);
  EXPECT_EQ(d.tau[1], 0.0);
  EXPECT_EQ(d.active, 1);
  // the held arm's dynamics from the free joints' block of M
  std::vector<int> free;
  for (int i = 0; i < 7; ++i)
    if (i != 1) free.push_back(i);
  Eigen::MatrixXd Mff(6, 6);
  Eigen::VectorXd tf(6);
  for (int a = 0; a < 6; ++a) {
    tf[a] = d.tau[free[static_cast<std::size_t>(a)]];
    for (int b = 0; b < 6; ++b)
      Mff(a, b) = kin.M(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
  }
  const Eigen::VectorXd qdd = Mff.ldlt().solve(tf);  // the bias cancels as compensated
  const double f = force(p, 0.1, -0.4);
  EXPECT_NEAR(-qdd[2], f, 1e-9 * f);  // joint 4 is the third free joint
  // without the lock joint 2 (at its limit) is pushed and joint 4's mass is the free arm's,
  // smaller by more than 1 % (the test would fail without the lock)
  const double locked_tau4 = d.tau[3];
  jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
  EXPECT_LT(d.tau[1], 0.0);
  EXPECT_LT(std::abs(d.tau[3]), 0.99 * std::abs(locked_tau4));
}

TEST(JointLimitRepulsion, AStepAllocatesNothing) {
  const Chain& arm = panda();
  const RepulsionParams p = law();
  ChainData kin = makeChainData(arm);
  JointLimitRepulsionData d = makeJointLimitRepulsionData(arm);
  JointLock lock = makeJointLock(7);
  ChainVec q = pandaReady();
  q[3] = arm.joints[3].q_max - 0.05;
  q[5] = arm.joints[5].q_min + 0.1;
  q[1] = arm.joints[1].q_min;
  ChainVec qd = ChainVec::Constant(7, -0.3);
  modelAt(arm, kin, q);
  const std::array<int, 1> held{1};
  lockJoints(kin, held, lock);
  const std::size_t n = testsupport::countAllocations([&] {
    for (int k = 0; k < 100; ++k) {
      jointLimitRepulsionTorque(arm, p, d, kin, q, qd);
      jointLimitRepulsionTorque(arm, p, d, kin, q, qd, &lock);
    }
  });
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(d.active, 2);
}

}  // namespace
}  // namespace impnav
