// chainImpedanceTorque (src/control/chain_impedance.cpp) on the bundled Panda (7 joints: 4
// redundant) and UR5e: the plant's tool acceleration equals the commanded F (full decoupling),
// the null-space torque leaves the tool alone, a closed loop reaches a target along a straight
// line with the null space at rest (no drift), the posture pulls the joints, joint-limit dampers
// and torque clipping act, a singular pose gives bounded torques, nothing allocates; Cartesian
// Rescaling (saturation: rescale) keeps the direction of the whole 3-D or 6-D command within
// reduced effort limits where per-joint clipping turns it, and reports a bias that alone is too
// heavy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <vector>
#include <string>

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

TEST(ChainImpedance, ToolAccelerationIsTheCommandAndTheNullSpaceLeavesItAlone) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceParams p = testsupport::pandaDecouplingGains();
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int s = 0; s < 20; ++s) {
    ChainVec q, qd;
    testsupport::stateNear(pandaReady(), 0.4, 1.0, rng, q, qd);
    ChainTarget target;
    target.position = testsupport::pandaToolPointNear(rng);
    target.velocity = Vec3(u(rng), u(rng), u(rng)) * 0.1;
    chainImpedanceTorque(arm, p, c, q, qd, target);
    ASSERT_EQ(c.lambda2, 0.0) << "not near a singularity";
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    chainJacobians(arm, plant);
    chainJdotQd(arm, plant, qd);
    const Vec3 xdd = plant.J * plant.qdd + plant.Jdot_qd;
    EXPECT_LT((xdd - c.F).norm(), 1e-9 * (1.0 + c.F.norm())) << "sample " << s;
    // the null-space torque alone accelerates no tool point: J M⁻¹ τ_null = 0
    ChainVec a = c.tau_null;
    plant.llt.solveInPlace(a);
    EXPECT_LT((plant.J * a).norm(), 1e-10 * (1.0 + c.tau_null.norm()));
    EXPECT_GT(c.tau_null.norm(), 1e-3) << "the null-space term must be doing something";
  }
}

// Semi-implicit Euler closed loop, plant = model.
struct LoopResult {
  Vec3 final_x;
  double final_speed = 0.0, max_deviation = 0.0, max_tau_ratio = 0.0;
  ChainVec q;
};

LoopResult closedLoop(const Chain& arm, ChainImpedanceParams p, ChainVec q, const Vec3& target, double T) {
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  ChainVec qd = ChainVec::Zero(arm.dof);
  chainKinematics(arm, plant, q);
  const Vec3 x0 = plant.tool_p, dir = (target - x0).normalized();
  ChainTarget t;
  t.position = target;
  LoopResult r;
  const double dt = 1e-3;
  for (int k = 0; k < static_cast<int>(T / dt); ++k) {
    chainImpedanceTorque(arm, p, c, q, qd, t);
    for (int i = 0; i < arm.dof; ++i)
      r.max_tau_ratio = std::max(r.max_tau_ratio, std::abs(c.tau[i]) / arm.joints[i].effort_limit);
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    qd += dt * plant.qdd;
    q += dt * qd;
    const Vec3 off = c.x - x0;
    r.max_deviation = std::max(r.max_deviation, (off - off.dot(dir) * dir).norm());
  }
  chainKinematics(arm, plant, q);
  r.final_x = plant.tool_p;
  r.final_speed = qd.norm();
  r.q = q;
  return r;
}

TEST(ChainImpedance, PandaReachesATargetStraightAndTheNullSpaceComesToRest) {
  const Chain arm = loadBundledArm("panda");
  ChainData d = makeChainData(arm);
  chainKinematics(arm, d, pandaReady());
  const Vec3 target = d.tool_p + Vec3(0.1, -0.15, 0.08);
  const LoopResult r = closedLoop(arm, ChainImpedanceParams{}, pandaReady(), target, 8.0);
  EXPECT_LT((r.final_x - target).norm(), 1e-4);
  EXPECT_LT(r.max_deviation, 1e-3);        // K, B the same on every axis: a straight line
  EXPECT_LT(r.final_speed, 1e-3);          // every joint at rest: no null-space drift
  EXPECT_LT(r.max_tau_ratio, 1.0);         // within the torque limits all along
  // Without null-space damping the redundant joints keep moving (the test would catch a no-op).
  ChainImpedanceParams undamped;
  undamped.nullspace_damping = 0.0;
  const LoopResult drift = closedLoop(arm, undamped, pandaReady(), target, 8.0);
  EXPECT_LT((drift.final_x - target).norm(), 1e-3);
  EXPECT_GT(drift.final_speed, 10.0 * r.final_speed);
}

TEST(ChainImpedance, PosturePullsTheRedundantJoints) {
  const Chain arm = loadBundledArm("panda");
  ChainData d = makeChainData(arm);
  const ChainVec q0 = pandaReady();
  chainKinematics(arm, d, q0);
  const Vec3 target = d.tool_p;  // hold the tool where it is
  ChainVec posture = q0;
  posture[2] += 0.4;
  posture[0] -= 0.2;
  ChainImpedanceParams p;
  p.nullspace_stiffness = 4.0;
  p.posture = posture;
  // The null-space part of the posture error, P M Kn (q_posture − q), at a state at rest.
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainTarget t;
  t.position = target;
  auto projectedError = [&](const ChainVec& q) {
    chainImpedanceTorque(arm, p, c, q, ChainVec::Zero(7), t);
    return c.tau_null.norm();
  };
  const LoopResult with = closedLoop(arm, p, q0, target, 10.0);
  EXPECT_LT((with.final_x - target).norm(), 1e-4);
  EXPECT_LT((with.q - posture).norm(), (q0 - posture).norm());  // closer to the posture
  EXPECT_LT(projectedError(with.q), 0.01 * projectedError(q0));  // as close as the task allows
  const LoopResult without = closedLoop(arm, ChainImpedanceParams{}, q0, target, 10.0);
  EXPECT_LT((without.q - q0).norm(), 1e-6);  // no posture, nothing to do: the arm stays
}

TEST(ChainImpedance, Ur5eReachesATarget) {
  const Chain arm = loadBundledArm("ur5e");
  ChainVec q(6);
  q << 0.3, -1.2, 1.4, -1.7, -1.57, 0.2;
  ChainData d = makeChainData(arm);
  chainKinematics(arm, d, q);
  const Vec3 target = d.tool_p + Vec3(-0.1, 0.1, 0.1);
  const LoopResult r = closedLoop(arm, ChainImpedanceParams{}, q, target, 8.0);
  EXPECT_LT((r.final_x - target).norm(), 1e-4);
  EXPECT_LT(r.max_deviation, 1e-3);
  EXPECT_LT(r.final_speed, 1e-2);
}

TEST(ChainImpedance, LimitsDampersClippingAndSingularity) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainImpedanceParams p;
  ChainVec q = pandaReady(), qd = ChainVec::Zero(7);
  q[3] = 0.1;  // joint 4 beyond its upper limit (-0.0698)
  qd[3] = 0.5;
  ChainTarget t;
  t.position = Vec3(0.5, 0.0, 0.4);
  chainImpedanceTorque(arm, p, c, q, qd, t);
  EXPECT_TRUE(c.limits_active);
  EXPECT_DOUBLE_EQ(c.tau_limits[3], -p.joint_limit_damping * 0.5);
  EXPECT_EQ(c.tau_limits[0], 0.0);
  // clipping to the effort limits
  t.position = Vec3(5.0, 5.0, 5.0);
  p.stiffness = 1000.0;
  chainImpedanceTorque(arm, p, c, pandaReady(), ChainVec::Zero(7), t);
  EXPECT_TRUE(c.clipped);
  for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(c.tau[i]), arm.joints[i].effort_limit);
}

// Three parallel z axes: the tool cannot move along z, J M⁻¹ Jᵀ is singular everywhere.
TEST(ChainImpedance, SingularTaskIsDampedAndBounded) {
  std::string urdf = "<robot name=\"planar3\"><link name=\"l0\"/>";
  for (int i = 1; i <= 3; ++i)
    urdf += "<link name=\"l" + std::to_string(i) + "\"><inertial><origin xyz=\"0.15 0 0\"/>"
            "<mass value=\"1\"/><inertia ixx=\"0.001\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" "
            "ixz=\"0\" iyz=\"0\"/></inertial></link><joint name=\"j" + std::to_string(i) +
            "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) + "\"/><child link=\"l" +
            std::to_string(i) + "\"/><origin xyz=\"" + (i == 1 ? "0" : "0.3") +
            " 0 0\"/><axis xyz=\"0 0 1\"/></joint>";
  urdf += "<link name=\"tip\"/><joint name=\"t\" type=\"fixed\"><parent link=\"l3\"/><child "
          "link=\"tip\"/><origin xyz=\"0.3 0 0\"/></joint></robot>";
  const Chain arm = loadUrdfString(urdf, "planar3.urdf", {"", Vec3::Zero()});
  ChainImpedanceParams p;
  p.clip = false;
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainVec q(3);
  q << 0.3, 0.5, -0.4;
  ChainTarget t;
  t.position = Vec3(0.4, 0.3, 0.5);  // z out of reach
  chainImpedanceTorque(arm, p, c, q, ChainVec::Zero(3), t);
  EXPECT_NEAR(c.lambda2, p.max_damping2, 1e-12 * p.max_damping2);  // σmin = 0: full damping
  EXPECT_TRUE(c.tau.allFinite());
  EXPECT_LE(c.Lambda.norm(), std::sqrt(3.0) / c.lambda2);  // Λ ≤ 1/λ² in every direction
  EXPECT_GT(c.tau.norm(), 0.0);  // the reachable x, y part still pulls
}

const std::filesystem::path kElbow3Urdf =
    std::filesystem::path(IMPNAV_SOURCE_DIR) / "robots/elbow3.urdf";

// The Panda with every effort limit scaled by `factor`.
Chain weakPanda(double factor) {
  Chain arm = loadBundledArm("panda");
  for (ChainJoint& j : arm.joints) j.effort_limit *= factor;
  return arm;
}

// The plant's task acceleration under c.tau at (q, q̇): [ẍ; ω̇] (6-D task) or ẍ (3-D task).
Eigen::VectorXd taskAcceleration(const Chain& arm, ChainData& plant, const ChainVec& q,
                                 const ChainVec& qd, const ChainVec& tau, bool pose) {
  chainForwardDynamics(arm, plant, q, qd, tau);
  chainJacobians(arm, plant);
  chainJdotQd(arm, plant, qd);
  Eigen::VectorXd a(pose ? 6 : 3);
  a.head<3>() = plant.J * plant.qdd + plant.Jdot_qd;
  if (pose) a.tail<3>() = plant.Jr * plant.qdd + plant.Jrdot_qd;
  return a;
}

// The angle between a and b [rad], from a's part orthogonal to b (well conditioned near 0).
double angleBetween(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::VectorXd u = b.normalized();
  const double along = a.dot(u);
  return std::atan2((a - along * u).norm(), along);
}

// At random states moving at up to 0.5 rad/s per joint, toward a 6-D pose (0.2 m and 0.8 rad
// away) or a 3-D point with K = 100 /s², on an arm whose effort limits are cut to `factor`:
// Cartesian Rescaling gives a torque within every limit whose plant acceleration is α times the
// command (the same direction, to rounding: nothing but the exact model is involved), with the
// null space acting on a redundant arm; per-joint clipping of the same command turns the
// acceleration away from it (by more than 0.05 rad in most states).
void expectRescalingKeepsTheDirection(const Chain& arm, const ChainVec& q0, bool pose,
                                      unsigned seed) {
  const int n = arm.dof;
  ChainImpedanceParams p;
  p.stiffness = 100.0;
  p.damping = 20.0;
  p.orientation = {100.0, 20.0};
  p.joint_limit_damping = 0.0;
  if (n > 6) {
    p.nullspace_stiffness = 2.0;
    p.posture = q0;
  }
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  ChainData k = makeChainData(arm);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int rescaled = 0, judged = 0, damped = 0, heavy = 0;
  double worst_rescaled = 0.0;
  std::vector<double> clip_angles;
  for (int s = 0; s < 60; ++s) {
    ChainVec q, qd;
    testsupport::stateNear(q0, 0.3, 0.5, rng, q, qd);
    chainKinematics(arm, k, q);
    ChainTarget target;
    target.position = k.tool_p + 0.2 * Vec3(u(rng), u(rng), u(rng)).normalized();
    if (pose)
      target.orientation = ChainOrientationTarget{
          Eigen::AngleAxisd(0.8, Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix() *
              k.tool_R,
          Vec3::Zero(), Vec3::Zero()};
    p.saturation = Saturation::rescale;
    chainImpedanceTorque(arm, p, c, q, qd, target);
    ASSERT_EQ(c.pose_task, pose);
    // (a damped Λ or a bias beyond the limits alone are outside the claim; counted below)
    damped += c.lambda2 > 0.0;
    heavy += c.bias_saturated;
    if (c.lambda2 > 0.0 || c.bias_saturated) continue;
    ++judged;
    for (int i = 0; i < n; ++i) ASSERT_LE(std::abs(c.tau[i]), arm.joints[i].effort_limit);
    const Eigen::VectorXd F = pose ? Eigen::VectorXd(c.pose.F) : Eigen::VectorXd(c.F);
    const Eigen::VectorXd acc = taskAcceleration(arm, plant, q, qd, c.tau, pose);
    EXPECT_LT((acc - c.scale * F).norm(), 1e-9 * (1.0 + F.norm())) << "sample " << s;
    if (!c.rescaled) continue;
    ++rescaled;
    EXPECT_GT(c.scale, 0.0);
    EXPECT_LT(c.scale, 1.0);
    worst_rescaled = std::max(worst_rescaled, angleBetween(acc, F));
    // the same command clipped joint by joint
    p.saturation = Saturation::none;
    chainImpedanceTorque(arm, p, c, q, qd, target);
    ASSERT_TRUE(c.clipped);
    clip_angles.push_back(angleBetween(taskAcceleration(arm, plant, q, qd, c.tau, pose), F));
  }
  ASSERT_GE(judged, 45) << "most states are regular (damped Λ: " << damped
                        << "), their bias within the limits (beyond: " << heavy << ")";
  ASSERT_GE(rescaled, 15) << "the limits must bind in a quarter of the states at least";
  EXPECT_LT(worst_rescaled, 1e-8);
  std::sort(clip_angles.begin(), clip_angles.end());
  EXPECT_GT(clip_angles[clip_angles.size() / 2], 0.05);
}

// The Panda at 30 % of its effort limits (7 joints: the null space acts), 6-D and 3-D tasks.
TEST(ChainImpedance, RescalingKeepsTheDirectionOfThe6DCommandClippingTurnsIt) {
  const Chain panda = weakPanda(0.3);
  {
    SCOPED_TRACE("panda pose");
    expectRescalingKeepsTheDirection(panda, pandaReady(), true, 12);
  }
  {
    SCOPED_TRACE("panda point");
    expectRescalingKeepsTheDirection(panda, pandaReady(), false, 13);
  }
}

// The UR5e (6 joints, no null space; 40 % of its effort limits) and the thesis elbow arm from
// robots/elbow3.urdf (3 joints, the 3-D task; limits 8, 15, 6 N m as bench/control_bench.cpp's).
TEST(ChainImpedance, RescalingKeepsTheDirectionOnTheUr5eAndElbow3) {
  Chain ur5e = loadBundledArm("ur5e");
  for (ChainJoint& j : ur5e.joints) j.effort_limit *= 0.4;
  ChainVec home(6);
  home << 0.3, -1.2, 1.4, -1.7, -1.57, 0.2;
  {
    SCOPED_TRACE("ur5e pose");
    expectRescalingKeepsTheDirection(ur5e, home, true, 14);
  }
  {
    SCOPED_TRACE("ur5e point");
    expectRescalingKeepsTheDirection(ur5e, home, false, 15);
  }
  Chain elbow = loadChainFile(kElbow3Urdf);
  const double limits[3] = {8.0, 15.0, 6.0};  // the file has none (as the thesis arm)
  for (int i = 0; i < 3; ++i) elbow.joints[static_cast<std::size_t>(i)].effort_limit = limits[i];
  ChainVec q(3);
  q << 0.5, 0.6, -1.2;
  SCOPED_TRACE("elbow3 point");
  expectRescalingKeepsTheDirection(elbow, q, false, 16);
}

// Within the limits rescaling changes nothing: the torque is the clip mode's (to rounding).
TEST(ChainImpedance, RescalingWithinTheLimitsIsTheUnscaledTorque) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceParams p;
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainTarget t;
  t.position = Vec3(0.4, 0.1, 0.5);
  t.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(kPi, 0.0, 0.3)), Vec3::Zero(),
                                         Vec3::Zero()};
  const ChainVec q = pandaReady(), qd = ChainVec::Constant(7, 0.2);
  chainImpedanceTorque(arm, p, c, q, qd, t);
  ASSERT_FALSE(c.clipped);
  const ChainVec clip = c.tau;
  p.saturation = Saturation::rescale;
  chainImpedanceTorque(arm, p, c, q, qd, t);
  EXPECT_FALSE(c.rescaled);
  EXPECT_FALSE(c.bias_saturated);
  EXPECT_EQ(c.scale, 1.0);
  EXPECT_LT((c.tau - clip).norm(), 1e-12 * clip.norm());
}

// Gravity alone beyond a limit: α = 0, the torque clipped to the limits and `bias_saturated`.
TEST(ChainImpedance, RescalingReportsABiasThatAloneBreaksALimit) {
  const Chain arm = weakPanda(0.1);  // joint 2: 8.7 N m, below the gravity torque here
  ChainImpedanceParams p;
  p.saturation = Saturation::rescale;
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainVec q = pandaReady();
  q[1] = 0.6;  // the upper arm leaning forward
  ChainTarget t;
  t.position = Vec3(0.5, 0.0, 0.4);
  chainImpedanceTorque(arm, p, c, q, ChainVec::Zero(7), t);
  ASSERT_GT(std::abs(c.tau_bias[1]), arm.joints[1].effort_limit);
  EXPECT_TRUE(c.bias_saturated);
  EXPECT_TRUE(c.rescaled);
  EXPECT_EQ(c.scale, 0.0);
  for (int i = 0; i < 7; ++i) EXPECT_LE(std::abs(c.tau[i]), arm.joints[i].effort_limit);
}

// The simulation's path computes the terms once and saturates once: chainImpedanceTerms leaves
// τ as the plain sum of the parts, unsaturated, and chainRescaleTorque with no extra torque then
// gives chainImpedanceTorque's rescaled τ, α and flags bit for bit (the 3-D and the 6-D task, a
// weak Panda whose limits bind, and a bias that alone breaks a limit); with the clip,
// chainImpedanceTorque's τ is the terms' sum clipped to the model's limits.
TEST(ChainImpedance, TheTermsAndOneRescalingAreTheRescaledTorque) {
  ChainImpedanceParams p;
  p.saturation = Saturation::rescale;
  p.stiffness = 100.0;
  const ChainVec zero = ChainVec::Zero(7);
  ChainVec tau = zero;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int rescaled = 0, bias_saturated = 0, clipped = 0;
  for (int s = 0; s < 40; ++s) {
    const Chain weak = weakPanda(s < 20 ? 0.3 : 0.1);  // 0.1: gravity alone breaks a limit
    ChainImpedanceData whole = makeChainImpedanceData(weak), terms = makeChainImpedanceData(weak);
    ChainVec q, qd;
    testsupport::stateNear(pandaReady(), 0.6, 1.0, rng, q, qd);
    ChainTarget t;
    t.position = Vec3(0.4 + 0.2 * u(rng), 0.2 * u(rng), 0.4 + 0.2 * u(rng));
    if (s % 2)
      t.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(kPi, 0.0, u(rng))),
                                             Vec3::Zero(), Vec3::Zero()};
    p.saturation = Saturation::rescale;
    chainImpedanceTorque(weak, p, whole, q, qd, t);
    chainImpedanceTerms(weak, p, terms, q, qd, t);
    const ChainVec sum = terms.tau_task + terms.tau_bias + terms.tau_null + terms.tau_limits;
    ASSERT_EQ(terms.tau, sum) << "sample " << s;
    ASSERT_EQ(terms.scale, 1.0);
    ASSERT_FALSE(terms.rescaled || terms.clipped || terms.bias_saturated);
    ASSERT_EQ(terms.tau_fixed, whole.tau_fixed);
    ASSERT_EQ(terms.tau_force, whole.tau_force);
    chainRescaleTorque(weak, terms, zero, tau);
    ASSERT_EQ(tau, whole.tau) << "sample " << s;
    ASSERT_EQ(terms.scale, whole.scale);
    ASSERT_EQ(terms.rescaled, whole.rescaled);
    ASSERT_EQ(terms.bias_saturated, whole.bias_saturated);
    rescaled += whole.rescaled && !whole.bias_saturated;
    bias_saturated += whole.bias_saturated;

    p.saturation = Saturation::none;
    chainImpedanceTorque(weak, p, whole, q, qd, t);
    chainImpedanceTerms(weak, p, terms, q, qd, t);
    for (int i = 0; i < 7; ++i) {
      const double lim = weak.joints[static_cast<std::size_t>(i)].effort_limit;
      ASSERT_EQ(whole.tau[i], std::clamp(terms.tau[i], -lim, lim));
    }
    clipped += whole.clipped;
  }
  // every case was met
  EXPECT_GT(rescaled, 5);
  EXPECT_GT(bias_saturated, 5);
  EXPECT_GT(clipped, 5);
}

TEST(ChainImpedance, AllocatesNothing) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainImpedanceParams p;
  p.nullspace_stiffness = 2.0;
  p.posture = pandaReady();
  ChainVec q = pandaReady(), qd = ChainVec::Constant(7, 0.2);
  ChainTarget t;
  t.position = Vec3(0.4, 0.1, 0.5);
  const std::size_t n = testsupport::countAllocations([&] {
    for (int k = 0; k < 10; ++k) chainImpedanceTorque(arm, p, c, q, qd, t);
    chainImpedanceTorque(arm, p, c, ChainVec::Zero(7), qd, t);  // the damped branch too
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(c.tau.allFinite());
  // Cartesian Rescaling, binding (a weak Panda), on the 3-D and the 6-D task, and with an extra
  // torque (the repulsion's place)
  const Chain weak = weakPanda(0.3);
  ChainImpedanceData w = makeChainImpedanceData(weak);
  p.saturation = Saturation::rescale;
  p.stiffness = 100.0;
  ChainTarget pose = t;
  pose.orientation = ChainOrientationTarget{rotationFromRpy(Vec3(kPi, 0.0, 0.3)), Vec3::Zero(),
                                            Vec3::Zero()};
  const ChainVec extra = ChainVec::Constant(7, 0.5);
  ChainVec tau = ChainVec::Zero(7);
  const std::size_t m = testsupport::countAllocations([&] {
    for (int k = 0; k < 10; ++k) chainImpedanceTorque(weak, p, w, q, qd, k % 2 ? t : pose);
    chainImpedanceTerms(weak, p, w, q, qd, pose);
    chainRescaleTorque(weak, w, extra, tau);
  });
  EXPECT_EQ(m, 0u);
  EXPECT_TRUE(w.rescaled);
  EXPECT_TRUE(tau.allFinite());
}

}  // namespace
}  // namespace impnav
