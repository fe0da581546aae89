// chainPoseTask (src/control/chain_pose_impedance.cpp) through chainImpedanceTorque with a pose
// target, on the bundled Panda (7 joints: one redundant) and UR5e (6: none):
// - decoupling: the plant's [ẍ; ω̇] is the commanded F at random states, with a posture acting;
// - the projector: J6 N = 0 with N = Pᵀ, dynamically consistent N M⁻¹ J6ᵀ = 0, P² = P, rank n − 6;
// - closed loop, RK4 on the chain forward dynamics (plant = a separate model of the same arm):
//   from rest to seeded random reachable poses, K = B = 4 on both parts: the position error
//   follows e0 (1 + 2t) e^−2t, the rotation angle θ0 (1 + 2t) e^−2t (each within 1 % of its start
//   value), the tool path is straight and the rotation axis fixed; an almost-half-turn move;
//   a null-space posture leaves the curves alone and moves the joints; underdamped gains follow
//   their closed form;
// - a near-wrist-singular pose: the damped Λ keeps torques bounded and raises `singular`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "impnav/control/chain_impedance.hpp"
#include "impnav/core/rotation.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "support/alloc_counter.hpp"
#include "support/chain_states.hpp"

namespace impnav {
namespace {

using testsupport::pandaReady;

ChainVec ur5eHome() {
  ChainVec q(6);
  q << 0.3, -1.2, 1.4, -1.7, -1.57, 0.2;
  return q;
}

// e'' + B e' + K e = 0 from e(0) = 1, e'(0) = 0.
double closedForm(double K, double B, double t) {
  const double disc = B * B - 4.0 * K;
  const double a = 0.5 * B;
  if (std::abs(disc) < 1e-12) return (1.0 + a * t) * std::exp(-a * t);
  if (disc < 0.0) {
    const double w = 0.5 * std::sqrt(-disc);
    return std::exp(-a * t) * (std::cos(w * t) + a / w * std::sin(w * t));
  }
  const double r1 = -a + 0.5 * std::sqrt(disc), r2 = -a - 0.5 * std::sqrt(disc);
  return (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1);
}

struct PoseMove {
  ChainVec q0;   // start, at rest
  Vec3 x_d;      // target tool point [m]
  Mat3 R_d;      // target tool rotation
};

struct PoseRun {
  double e0 = 0.0, theta0 = 0.0;
  double position_dev = 0.0;  // max |(x_d − x)·u − e0 f(t)| / e0
  double line_dev = 0.0;      // max distance of x from the start-target line / e0
  double rotation_dev = 0.0;  // max |e_R·u_R − θ0 f_o(t)| / θ0
  double axis_dev = 0.0;      // max |e_R − (e_R·u_R) u_R| / θ0
  double final_position = 0.0, final_angle = 0.0;
  double max_tau_ratio = 0.0;  // max |τ_i| / effort limit
  double joint_travel = 0.0;   // Σ_k |q_k+1 − q_k| over the run [rad]
  bool singular = false, clipped = false, limits = false, finite = true;
  ChainVec q;
};

// RK4 of the closed loop (controller evaluated at every stage) for T seconds.
PoseRun runPose(const Chain& arm, const ChainImpedanceParams& p, const PoseMove& m, double T,
                double dt = 2e-3) {
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  ChainTarget target;
  target.position = m.x_d;
  target.orientation = ChainOrientationTarget{m.R_d, Vec3::Zero(), Vec3::Zero()};
  const int n = arm.dof;
  PoseRun r;
  auto accel = [&](const ChainVec& q, const ChainVec& qd, ChainVec& qdd) {
    chainImpedanceTorque(arm, p, c, q, qd, target);
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    qdd = plant.qdd;
  };
  ChainVec q = m.q0, qd = ChainVec::Zero(n);
  chainKinematics(arm, plant, q);
  const Vec3 x0 = plant.tool_p;
  r.e0 = (m.x_d - x0).norm();
  const Vec3 u = r.e0 > 0.0 ? Vec3((m.x_d - x0) / r.e0) : Vec3::Zero();
  const Vec3 eR0 = orientationError(m.R_d, plant.tool_R);
  r.theta0 = eR0.norm();
  const Vec3 uR = eR0 / r.theta0;
  ChainVec k1q(n), k1v(n), k2q(n), k2v(n), k3q(n), k3v(n), k4q(n), k4v(n);
  const int steps = static_cast<int>(std::lround(T / dt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    k1q = qd;
    accel(q, qd, k1v);  // c now holds the controller's view of (q, q̇)
    const Vec3 ep = m.x_d - c.x;
    const Vec3 off = c.x - x0;
    if (r.e0 > 0.0) {
      r.position_dev = std::max(r.position_dev,
                                std::abs(ep.dot(u) - r.e0 * closedForm(p.stiffness, p.damping, t)) / r.e0);
      r.line_dev = std::max(r.line_dev, (off - off.dot(u) * u).norm() / r.e0);
    } else {
      r.position_dev = std::max(r.position_dev, ep.norm());  // absolute [m]: must stay put
    }
    const Vec3& eR = c.pose.rotation_error;
    r.rotation_dev = std::max(
        r.rotation_dev,
        std::abs(eR.dot(uR) - r.theta0 * closedForm(p.orientation.stiffness, p.orientation.damping, t)) /
            r.theta0);
    r.axis_dev = std::max(r.axis_dev, (eR - eR.dot(uR) * uR).norm() / r.theta0);
    for (int i = 0; i < n; ++i)
      r.max_tau_ratio = std::max(r.max_tau_ratio, std::abs(c.tau[i]) / arm.joints[i].effort_limit);
    r.singular = r.singular || c.singular;
    r.clipped = r.clipped || c.clipped;
    r.limits = r.limits || c.limits_active;
    r.finite = r.finite && c.tau.allFinite();
    r.final_position = ep.norm();
    r.final_angle = c.pose.rotation_angle;
    if (k == steps || !r.finite) break;
    k2q = qd + 0.5 * dt * k1v;
    accel(q + 0.5 * dt * k1q, k2q, k2v);
    k3q = qd + 0.5 * dt * k2v;
    accel(q + 0.5 * dt * k2q, k3q, k3v);
    k4q = qd + dt * k3v;
    accel(q + dt * k3q, k4q, k4v);
    const ChainVec dq = dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    q += dq;
    qd += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    r.joint_travel += dq.norm();
  }
  r.q = q;
  return r;
}

// Seeded random moves: start near `base`, target = the pose of another posture near the start
// (so that it is reachable), both inside the joint limits with a margin.
std::vector<PoseMove> randomMoves(const Chain& arm, const ChainVec& base, int count, unsigned seed,
                                  double spread, double reach) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ChainData d = makeChainData(arm);
  auto inside = [&](ChainVec& q) {
    for (int i = 0; i < arm.dof; ++i)
      q[i] = std::clamp(q[i], arm.joints[i].q_min + 0.2, arm.joints[i].q_max - 0.2);
  };
  std::vector<PoseMove> moves(static_cast<std::size_t>(count));
  int made = 0;
  while (made < count) {
    ChainVec q0 = base, q1(arm.dof);
    for (int i = 0; i < arm.dof; ++i) q0[i] += spread * u(rng);
    inside(q0);
    for (int i = 0; i < arm.dof; ++i) q1[i] = q0[i] + reach * u(rng);
    inside(q1);
    chainKinematics(arm, d, q0);
    const Vec3 x0 = d.tool_p;
    const Mat3 R0 = d.tool_R;
    chainKinematics(arm, d, q1);
    if ((d.tool_p - x0).norm() < 0.1 || rotationAngle(d.tool_R, R0) < 0.3) continue;  // real moves
    PoseMove& m = moves[static_cast<std::size_t>(made++)];
    m.q0 = q0;
    m.x_d = d.tool_p;
    m.R_d = d.tool_R;
  }
  return moves;
}

ChainImpedanceParams gains(double K, double B) {
  ChainImpedanceParams p;
  p.stiffness = K;
  p.damping = B;
  p.orientation.stiffness = K;
  p.orientation.damping = B;
  return p;
}

void expectCriticalCurves(const PoseRun& r, const char* what, int s) {
  EXPECT_TRUE(r.finite) << what << " " << s;
  EXPECT_FALSE(r.singular || r.clipped || r.limits) << what << " " << s;
  EXPECT_LT(r.position_dev, 0.01) << what << " " << s << ": e0 " << r.e0;
  EXPECT_LT(r.line_dev, 0.01) << what << " " << s;
  EXPECT_LT(r.rotation_dev, 0.01) << what << " " << s << ": θ0 " << r.theta0;
  EXPECT_LT(r.axis_dev, 0.01) << what << " " << s;
  EXPECT_LT(r.max_tau_ratio, 1.0) << what << " " << s;
  // The plant is the controller's model: what is left is RK4's error (dt⁴ ~ 1e-11).
  EXPECT_LT(std::max({r.position_dev, r.line_dev, r.rotation_dev, r.axis_dev}), 1e-6) << what << " " << s;
}

TEST(ChainPoseImpedance, PandaToolAccelerationIsTheCommandAndTheProjectorIsConsistent) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceParams p = testsupport::pandaDecouplingGains();
  p.orientation = {6.0, 5.0};
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < 10; ++s) {
    ChainVec q, qd;
    testsupport::stateNear(pandaReady(), 0.4, 1.0, rng, q, qd);
    ChainTarget target;
    target.position = testsupport::pandaToolPointNear(rng);
    target.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(3.0 * u(rng), u(rng), 3.0 * u(rng))),
                                                Vec3(u(rng), u(rng), u(rng)) * 0.2,
                                                Vec3(u(rng), u(rng), u(rng)) * 0.5};
    chainImpedanceTorque(arm, p, c, q, qd, target);
    ASSERT_TRUE(c.pose_task);
    ASSERT_FALSE(c.singular) << "not near a singularity";
    // F's parts are the laws of the header
    const ChainOrientationTarget& o = *target.orientation;
    const Vec3 w = c.model.Jr * qd;
    const Vec3 Fo = 6.0 * orientationError(o.rotation, c.model.tool_R) + 5.0 * (o.angular_velocity - w) +
                    o.angular_acceleration;
    EXPECT_LT((c.pose.F.tail<3>() - Fo).norm(), 1e-12 * (1.0 + Fo.norm()));
    EXPECT_EQ(c.pose.F.head<3>(), c.F);
    // the plant's [ẍ; ω̇] = F (full 6-D decoupling, null space acting)
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    chainJacobians(arm, plant);
    chainJdotQd(arm, plant, qd);
    const Vec3 xdd = plant.J * plant.qdd + plant.Jdot_qd;
    const Vec3 wd = plant.Jr * plant.qdd + plant.Jrdot_qd;
    EXPECT_LT((xdd - c.pose.F.head<3>()).norm(), 1e-9 * (1.0 + c.pose.F.norm())) << s;
    EXPECT_LT((wd - c.pose.F.tail<3>()).norm(), 1e-9 * (1.0 + c.pose.F.norm())) << s;
    EXPECT_GT(c.tau_null.norm(), 1e-3) << "the null-space term must be doing something";
    // the projector: N = Pᵀ, J6 N = 0, N M⁻¹ J6ᵀ = 0, P² = P, rank (= trace) n − 6 = 1
    const ChainMat N = c.P.transpose();
    const ChainPoseJacobian& J6 = c.pose.J6;
    EXPECT_LT((J6 * N).norm(), 1e-10 * J6.norm()) << s;
    ChainPoseTaskMatrix MinvJt = J6.transpose();
    plant.llt.solveInPlace(MinvJt);
    EXPECT_LT((N * MinvJt).norm(), 1e-10 * MinvJt.norm()) << s;
    EXPECT_LT((c.P * c.P - c.P).norm(), 1e-10) << s;
    EXPECT_NEAR(c.P.trace(), 1.0, 1e-10) << s;
  }
}

TEST(ChainPoseImpedance, Ur5eHasNoNullSpaceAndDecouples) {
  const Chain arm = loadBundledArm("ur5e");
  ChainImpedanceParams p;
  p.clip = false;
  p.nullspace_stiffness = 5.0;
  p.posture = ur5eHome();
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  ChainVec q = ur5eHome(), qd(6);
  qd << 0.3, -0.2, 0.5, 0.1, -0.4, 0.7;
  q[1] += 0.2;
  ChainTarget target;
  target.position = Vec3(0.3, 0.3, 0.4);
  target.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(kPi, 0.0, 0.5)), Vec3::Zero(),
                                              Vec3::Zero()};
  chainImpedanceTorque(arm, p, c, q, qd, target);
  ASSERT_FALSE(c.singular);
  EXPECT_LT(c.P.norm(), 1e-10);  // n = 6: nothing left for a posture
  EXPECT_LT(c.tau_null.norm(), 1e-8);
  chainForwardDynamics(arm, plant, q, qd, c.tau);
  chainJacobians(arm, plant);
  chainJdotQd(arm, plant, qd);
  EXPECT_LT((plant.J * plant.qdd + plant.Jdot_qd - c.pose.F.head<3>()).norm(), 1e-9 * (1 + c.pose.F.norm()));
  EXPECT_LT((plant.Jr * plant.qdd + plant.Jrdot_qd - c.pose.F.tail<3>()).norm(), 1e-9 * (1 + c.pose.F.norm()));
}

TEST(ChainPoseImpedance, PandaMovesFollowTheCriticallyDampedCurves) {
  const Chain arm = loadBundledArm("panda");
  const std::vector<PoseMove> moves = randomMoves(arm, pandaReady(), 4, 21, 0.4, 0.5);
  for (int s = 0; s < static_cast<int>(moves.size()); ++s) {
    const PoseRun r = runPose(arm, gains(4.0, 4.0), moves[s], 3.0);
    expectCriticalCurves(r, "panda move", s);
    EXPECT_LT(r.final_position, 0.03 * r.e0);  // (1 + 6) e^−6 = 0.017 at 3 s
    EXPECT_LT(r.final_angle, 0.03 * r.theta0);
  }
}

TEST(ChainPoseImpedance, PandaTurnsTheHandAlmostHalfWayRoundTheShorterWay) {
  const Chain arm = loadBundledArm("panda");
  ChainVec q0 = pandaReady(), q1 = pandaReady();
  q0[6] = -1.35;
  q1[6] = 1.55;  // 2.9 rad = 166° about the hand's own axis, the tool point fixed
  ChainData d = makeChainData(arm);
  chainKinematics(arm, d, q1);
  const PoseRun r = runPose(arm, gains(4.0, 4.0), {q0, d.tool_p, d.tool_R}, 3.0);
  EXPECT_NEAR(r.theta0, 2.9, 1e-9);
  EXPECT_TRUE(r.finite);
  EXPECT_FALSE(r.singular || r.clipped || r.limits);
  EXPECT_LT(r.position_dev, 1e-6);  // [m]: the tool point stays where it is
  EXPECT_LT(r.rotation_dev, 0.01);
  EXPECT_LT(r.axis_dev, 0.01);
  EXPECT_LT(std::max(r.rotation_dev, r.axis_dev), 1e-6);
}

TEST(ChainPoseImpedance, NullSpacePostureLeavesTheCurvesAndMovesTheJoints) {
  const Chain arm = loadBundledArm("panda");
  const std::vector<PoseMove> moves = randomMoves(arm, pandaReady(), 2, 33, 0.4, 0.5);
  for (int s = 0; s < static_cast<int>(moves.size()); ++s) {
    ChainImpedanceParams with = gains(4.0, 4.0);
    with.posture = moves[s].q0;
    with.posture[0] += 0.4;
    with.posture[2] -= 0.5;
    with.nullspace_stiffness = 4.0;
    with.nullspace_damping = 4.0;
    const PoseRun a = runPose(arm, with, moves[s], 3.0);
    expectCriticalCurves(a, "with posture", s);
    ChainImpedanceParams without = with;
    without.nullspace_stiffness = 0.0;
    const PoseRun b = runPose(arm, without, moves[s], 3.0);
    expectCriticalCurves(b, "without posture", s);
    EXPECT_GT((a.q - b.q).norm(), 0.05) << s;  // the posture moved the joints
    EXPECT_LT((a.q - with.posture).norm(), (b.q - with.posture).norm()) << s;  // toward it
  }
}

TEST(ChainPoseImpedance, UnderdampedGainsFollowTheirClosedForm) {
  const Chain arm = loadBundledArm("panda");
  const std::vector<PoseMove> moves = randomMoves(arm, pandaReady(), 2, 44, 0.3, 0.4);
  ChainImpedanceParams p;
  p.stiffness = 16.0;  // ζ = 0.25
  p.damping = 2.0;
  p.orientation = {25.0, 3.0};  // ζ = 0.3, a different frequency than the position's
  for (int s = 0; s < static_cast<int>(moves.size()); ++s) {
    const PoseRun r = runPose(arm, p, moves[s], 2.5);
    EXPECT_TRUE(r.finite);
    EXPECT_FALSE(r.singular || r.clipped) << s;
    EXPECT_LT(r.position_dev, 0.01) << s;
    EXPECT_LT(r.rotation_dev, 0.01) << s;
    EXPECT_LT(r.line_dev, 0.01) << s;
    EXPECT_LT(r.axis_dev, 0.01) << s;
    EXPECT_LT(std::max({r.position_dev, r.line_dev, r.rotation_dev, r.axis_dev}), 1e-6) << s;
  }
}

TEST(ChainPoseImpedance, Ur5eMovesFollowTheCriticallyDampedCurves) {
  const Chain arm = loadBundledArm("ur5e");
  const std::vector<PoseMove> moves = randomMoves(arm, ur5eHome(), 3, 55, 0.4, 0.5);
  for (int s = 0; s < static_cast<int>(moves.size()); ++s) {
    const PoseRun r = runPose(arm, gains(4.0, 4.0), moves[s], 3.0);
    expectCriticalCurves(r, "ur5e move", s);
  }
}

TEST(ChainPoseImpedance, NearAWristSingularityTorquesStayBoundedAndTheFlagIsRaised) {
  const Chain arm = loadBundledArm("ur5e");
  ChainVec q = ur5eHome();
  q[4] = 1e-3;  // wrist 2 at zero: the axes of wrists 1 and 3 line up
  ChainImpedanceParams p;
  p.clip = false;
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainTarget target;
  ChainData d = makeChainData(arm);
  chainKinematics(arm, d, q);
  target.position = d.tool_p + Vec3(0.05, -0.05, 0.05);
  target.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(0.3, 0.2, 0.1)) * d.tool_R,
                                              Vec3::Zero(), Vec3::Zero()};
  const ChainVec qd = ChainVec::Constant(6, 0.1);
  chainImpedanceTorque(arm, p, c, q, qd, target);
  EXPECT_TRUE(c.singular);
  EXPECT_GT(c.lambda2, 0.0);
  EXPECT_LT(c.pose.sigma_min, p.singular_threshold);
  EXPECT_TRUE(c.tau.allFinite());
  // Λ ≤ 1 / min(ε, λmax²) in every direction
  Eigen::SelfAdjointEigenSolver<Mat6> eig(c.pose.Lambda);
  EXPECT_LE(eig.eigenvalues().maxCoeff(), (1.0 + 1e-9) / std::min(p.singular_threshold, p.max_damping2));
  const double damped = (c.tau - c.model.bias).norm();
  // the exact inverse there: far larger torques for the same command
  ChainImpedanceParams exact = p;
  exact.max_damping2 = 1e-15;
  chainImpedanceTorque(arm, exact, c, q, qd, target);
  EXPECT_GT((c.tau - c.model.bias).norm(), 10.0 * damped);
  // Away from it the flag is down and Λ exact.
  chainImpedanceTorque(arm, p, c, ur5eHome(), qd, target);
  EXPECT_FALSE(c.singular);
  EXPECT_EQ(c.lambda2, 0.0);
}

TEST(ChainPoseImpedance, LeavingAWristSingularityTheTorquesStayWithinTheLimits) {
  const Chain arm = loadBundledArm("ur5e");
  ChainVec q0 = ur5eHome(), q1 = ur5eHome();
  q0[4] = 1e-3;  // start at the wrist singularity
  q1[4] = -0.8;
  q1[3] -= 0.3;
  ChainData d = makeChainData(arm);
  chainKinematics(arm, d, q1);
  ChainImpedanceParams p = gains(4.0, 4.0);
  p.clip = false;
  const PoseRun r = runPose(arm, p, {q0, d.tool_p, d.tool_R}, 4.0);
  EXPECT_TRUE(r.finite);
  EXPECT_TRUE(r.singular);  // the damped inverse acted at the start
  EXPECT_LT(r.max_tau_ratio, 1.0);  // not clipped, and within the effort limits all along
  EXPECT_LT(r.final_position, 1e-3);
  EXPECT_LT(r.final_angle, 1e-2);
}

TEST(ChainPoseImpedance, AllocatesNothing) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainImpedanceParams p;
  p.nullspace_stiffness = 2.0;
  p.posture = pandaReady();
  ChainVec q = pandaReady(), qd = ChainVec::Constant(7, 0.2);
  ChainTarget t;
  t.position = Vec3(0.4, 0.1, 0.5);
  t.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(kPi, 0.0, 0.0)), Vec3::Zero(), Vec3::Zero()};
  const std::size_t n = testsupport::countAllocations([&] {
    for (int k = 0; k < 10; ++k) chainImpedanceTorque(arm, p, c, q, qd, t);
    chainImpedanceTorque(arm, p, c, ChainVec::Zero(7), qd, t);  // the damped branch too
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(c.singular);
  EXPECT_TRUE(c.tau.allFinite());
}

}  // namespace
}  // namespace impnav
