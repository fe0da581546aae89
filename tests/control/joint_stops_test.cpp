// The constrained model of control/joint_stops.hpp on the bundled Panda, against an independent
// solve of the held arm's dynamics: the forward dynamics with the locked joints' q̈ constrained to
// 0 by Lagrange multipliers (the KKT system [M Eᵀ; E 0] [q̈; μ] = [τ − C q̇ − G; 0], solved densely,
// not through M_c):
//   - with a joint locked, the impedance's torque gives the held arm the commanded tool
//     acceleration (3-D and 6-D tasks), its null-space torque moves the held arm's tool not at
//     all; the free model's torque does not (the test would fail without the lock);
//   - each repulsion pair's mass is that of the held arm along its g (g computed here from the
//     contact's point Jacobian), and the locked joints get no repulsion torque;
//   - lockJointStops finds the one set of stops that push (checked against every subset of the
//     stop joints with the KKT solve);
//   - nothing allocates.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/control/joint_stops.hpp"
#include "impnav/core/rotation.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "support/alloc_counter.hpp"
#include "support/chain_states.hpp"

namespace impnav {
namespace {

using testsupport::pandaReady;

// q̈ of the arm whose joints `locked` are held (q̈_L = 0), under τ, with the plant's terms at
// (q, q̇) in `plant` (chainForwardDynamics ran); μ the multipliers: the stops' torques are −μ.
struct Held {
  Eigen::VectorXd qdd, mu;
};
Held heldDynamics(const Chain& chain, const ChainData& plant, const ChainVec& qd,
                  const ChainVec& tau, const std::vector<int>& locked, bool with_bias = true) {
  const int n = chain.dof, m = static_cast<int>(locked.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
  K.topLeftCorner(n, n) = plant.M;
  for (int a = 0; a < m; ++a) {
    K(n + a, locked[static_cast<std::size_t>(a)]) = 1.0;
    K(locked[static_cast<std::size_t>(a)], n + a) = 1.0;
  }
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + m);
  ChainVec friction(n);
  chainFriction(chain, qd, friction);
  rhs.head(n) = with_bias ? Eigen::VectorXd(tau - plant.bias - friction) : Eigen::VectorXd(tau);
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  return {x.head(n), x.tail(m)};
}

// A Panda state near the ready posture with the joints `locked` put on a stop (upper or lower at
// random) and at rest.
void stateOnStops(const Chain& arm, std::mt19937& rng, const std::vector<int>& locked, ChainVec& q,
                  ChainVec& qd) {
  testsupport::stateNear(pandaReady(), 0.4, 1.0, rng, q, qd);
  std::bernoulli_distribution upper(0.5);
  for (int i : locked) {
    const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
    q[i] = upper(rng) ? j.q_max : j.q_min;
    qd[i] = 0.0;
  }
}

TEST(JointStops, TheLockedImpedanceGivesTheHeldArmTheCommandedToolAcceleration) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceParams p = testsupport::pandaDecouplingGains();
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  JointLock lock = makeJointLock(arm.dof);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> joint(0, arm.dof - 1);
  double worst_free = 0.0;
  int samples = 0;
  for (int s = 0; s < 200; ++s) {
    std::vector<int> locked{joint(rng)};
    if (s % 3 == 0) {
      const int other = joint(rng);
      if (other != locked[0]) locked.push_back(other);
    }
    ChainVec q, qd;
    stateOnStops(arm, rng, locked, q, qd);
    ChainTarget target;
    target.position = testsupport::pandaToolPointNear(rng);
    target.velocity = Vec3(u(rng), u(rng), u(rng)) * 0.1;
    chainImpedanceModel(arm, c, q, qd);
    lockJoints(c.model, locked, lock);
    chainImpedanceTask(arm, p, c, q, qd, target, &lock);
    if (c.lambda2 > 0.0) continue;  // the held arm near a singularity: Λ damped, ẍ ≠ F there
    ++samples;
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    chainJacobians(arm, plant);
    chainJdotQd(arm, plant, qd);
    const Held h = heldDynamics(arm, plant, qd, c.tau, locked);
    const Vec3 xdd = plant.J * h.qdd + plant.Jdot_qd;
    EXPECT_LT((xdd - c.F).norm(), 1e-8 * (1.0 + c.F.norm())) << "sample " << s;
    for (int i : locked) EXPECT_EQ(c.tau_task[i], 0.0) << "a locked joint gets no task torque";
    // the null-space torque alone moves the held arm's tool not at all
    const Held hn = heldDynamics(arm, plant, qd, c.tau_null, locked, false);
    EXPECT_LT((plant.J * hn.qdd).norm(), 1e-9 * (1.0 + c.tau_null.norm())) << "sample " << s;
    // the free model's torque on the held arm: not the command
    chainImpedanceTerms(arm, p, c, q, qd, target);
    const Held hf = heldDynamics(arm, plant, qd, c.tau, locked);
    worst_free = std::max(worst_free, (plant.J * hf.qdd + plant.Jdot_qd - c.F).norm() /
                                          (1.0 + c.F.norm()));
  }
  EXPECT_GT(samples, 150);
  EXPECT_GT(worst_free, 0.1) << "the free model's command is not the held arm's (else no test)";
}

TEST(JointStops, TheLockedPoseTaskGivesTheHeldArmTheCommandedPoseAcceleration) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceParams p;
  p.clip = false;
  p.joint_limit_damping = 0.0;
  ChainImpedanceData c = makeChainImpedanceData(arm);
  ChainData plant = makeChainData(arm);
  JointLock lock = makeJointLock(arm.dof);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> joint(0, arm.dof - 1);
  int samples = 0;
  double worst_free = 0.0;
  for (int s = 0; s < 200; ++s) {
    const std::vector<int> locked{joint(rng)};
    ChainVec q, qd;
    stateOnStops(arm, rng, locked, q, qd);
    ChainTarget target;
    target.position = testsupport::pandaToolPointNear(rng);
    target.orientation = ChainOrientationTarget{
        Eigen::AngleAxisd(0.5 * u(rng), Vec3(u(rng), u(rng), 1.0).normalized()).toRotationMatrix() *
            Eigen::AngleAxisd(3.14159, Vec3::UnitX()).toRotationMatrix(),
        Vec3::Zero(), Vec3::Zero()};
    chainImpedanceModel(arm, c, q, qd);
    lockJoints(c.model, locked, lock);
    chainImpedanceTask(arm, p, c, q, qd, target, &lock);
    if (c.lambda2 > 0.0) continue;  // 6 free joints for a 6-D task: regular away from singularities
    ++samples;
    chainForwardDynamics(arm, plant, q, qd, c.tau);
    chainJacobians(arm, plant);
    chainJdotQd(arm, plant, qd);
    const Held h = heldDynamics(arm, plant, qd, c.tau, locked);
    Vec6 acc;
    acc.head<3>() = plant.J * h.qdd + plant.Jdot_qd;
    acc.tail<3>() = plant.Jr * h.qdd + plant.Jrdot_qd;
    EXPECT_LT((acc - c.pose.F).norm(), 1e-7 * (1.0 + c.pose.F.norm())) << "sample " << s;
    chainImpedanceTerms(arm, p, c, q, qd, target);
    const Held hf = heldDynamics(arm, plant, qd, c.tau, locked);
    Vec6 accf;
    accf.head<3>() = plant.J * hf.qdd + plant.Jdot_qd;
    accf.tail<3>() = plant.Jr * hf.qdd + plant.Jrdot_qd;
    worst_free = std::max(worst_free, (accf - c.pose.F).norm() / (1.0 + c.pose.F.norm()));
  }
  EXPECT_GT(samples, 100);
  EXPECT_GT(worst_free, 0.1);
}

TEST(JointStops, EachRepulsionPairHasTheHeldArmsMass) {
  const Chain arm = loadBundledArm("panda");
  ArmRepulsionParams p;
  p.obstacles = {true, 3000.0, 0.30, 10.0};  // a wide range: several pairs in range
  p.self.enabled = false;
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 1);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainImpedanceData c = makeChainImpedanceData(arm);
  JointLock lock = makeJointLock(arm.dof);
  ChainJacobian Jp = ChainJacobian::Zero(3, arm.dof);
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> joint(0, arm.dof - 1);
  int checked = 0;
  double worst_free = 0.0;
  for (int s = 0; s < 100; ++s) {
    const std::vector<int> locked{joint(rng)};
    ChainVec q, qd;
    stateOnStops(arm, rng, locked, q, qd);
    chainImpedanceModel(arm, c, q, qd);
    lockJoints(c.model, locked, lock);
    const Vec3 near = c.model.tool_p + Vec3(u(rng), u(rng), u(rng)) * 0.1;
    const std::vector<geometry::MovingShape> obstacles{
        {geometry::Sphere{near + Vec3(0.0, 0.0, 0.25), 0.1}, Vec3::Zero()}};
    armRepulsionTorque(arm, model, p, d, c.model, qd, obstacles, 0.0, &lock);
    for (int i : locked) EXPECT_EQ(d.tau[i], 0.0) << "a locked joint gets no repulsion torque";
    for (std::size_t k = 0; k < d.contact_count; ++k) {
      const ArmContact& ct = d.contacts[k];
      const int body = model.body[static_cast<std::size_t>(ct.shape)];
      chainPointJacobian(arm, c.model, body, ct.point, Jp);
      const ChainVec g = -Jp.transpose() * ct.normal;
      // the held arm's a along g: gᵀ q̈ for the torque g (no bias), q̈_L = 0
      const double a_held = g.dot(heldDynamics(arm, c.model, qd, g, locked, false).qdd);
      const double a_free = g.dot(c.model.llt.solve(g));
      if (a_held < p.singular_threshold) continue;  // faded there, another law
      EXPECT_NEAR(ct.mass, 1.0 / a_held, 1e-9 / a_held) << "sample " << s << " pair " << k;
      worst_free = std::max(worst_free, std::abs(a_free / a_held - 1.0));
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(worst_free, 0.1) << "locking must change some pair's mass (else no test)";
}

TEST(JointStops, TheLockedSetIsTheOneSetOfStopsThatPush) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceData c = makeChainImpedanceData(arm);
  JointLock lock = makeJointLock(arm.dof);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> joint(0, arm.dof - 1);
  int some_locked = 0, some_released = 0;
  for (int s = 0; s < 300; ++s) {
    std::vector<int> stops;
    for (int k = 0; k < 1 + s % 3; ++k) {
      const int i = joint(rng);
      if (std::find(stops.begin(), stops.end(), i) == stops.end()) stops.push_back(i);
    }
    ChainVec q, qd;
    stateOnStops(arm, rng, stops, q, qd);
    chainImpedanceModel(arm, c, q, qd);
    ChainVec tau = c.model.bias;
    for (int i = 0; i < arm.dof; ++i) tau[i] += 20.0 * u(rng);
    lockJointStops(arm, c.model, q, qd, tau, lock);
    // every subset A of the stop joints: the held arm's q̈ with q̈_A = 0 is consistent when every
    // stop of A pushes inward and no other stop joint accelerates outward
    auto side = [&](int i) { return q[i] >= arm.joints[static_cast<std::size_t>(i)].q_max ? 1 : -1; };
    int consistent = 0;
    std::vector<int> found;
    for (unsigned mask = 0; mask < (1u << stops.size()); ++mask) {
      std::vector<int> A;
      for (std::size_t b = 0; b < stops.size(); ++b)
        if (mask & (1u << b)) A.push_back(stops[b]);
      const Held h = heldDynamics(arm, c.model, qd, tau, A);
      bool ok = true;
      for (std::size_t a = 0; a < A.size(); ++a)  // the stop's torque −μ pushes inward
        ok = ok && side(A[a]) * -h.mu[static_cast<Eigen::Index>(a)] <= 1e-9;
      for (int i : stops)
        if (std::find(A.begin(), A.end(), i) == A.end()) ok = ok && side(i) * h.qdd[i] <= 1e-9;
      if (ok) {
        ++consistent;
        found = A;
      }
    }
    ASSERT_EQ(consistent, 1) << "sample " << s;  // M⁻¹'s blocks are positive definite: unique
    std::vector<int> got;
    for (int i = 0; i < arm.dof; ++i)
      if (lock.locked[static_cast<std::size_t>(i)] && lock.count > 0) got.push_back(i);
    std::sort(found.begin(), found.end());
    EXPECT_EQ(got, found) << "sample " << s;
    some_locked += !found.empty();
    some_released += found.size() < stops.size();
  }
  EXPECT_GT(some_locked, 50);
  EXPECT_GT(some_released, 50);
  // a joint moving off its stop is not locked, whatever the torque
  ChainVec q, qd;
  stateOnStops(arm, rng, {3}, q, qd);
  qd[3] = q[3] >= arm.joints[3].q_max ? -0.1 : 0.1;
  chainImpedanceModel(arm, c, q, qd);
  ChainVec tau = c.model.bias;
  tau[3] += q[3] >= arm.joints[3].q_max ? 50.0 : -50.0;  // pushing outward
  EXPECT_FALSE(lockJointStops(arm, c.model, q, qd, tau, lock));
}

TEST(JointStops, LockingAndTheLockedStepAllocateNothing) {
  const Chain arm = loadBundledArm("panda");
  ChainImpedanceParams p;
  ChainImpedanceData c = makeChainImpedanceData(arm);
  JointLock lock = makeJointLock(arm.dof);
  std::mt19937 rng(18);
  ChainVec q, qd;
  stateOnStops(arm, rng, {5}, q, qd);
  ChainTarget target;
  target.position = Vec3(0.4, 0.0, 0.5);
  chainImpedanceModel(arm, c, q, qd);
  ChainVec tau = c.model.bias;
  tau[5] += q[5] >= arm.joints[5].q_max ? 30.0 : -30.0;  // pushing outward
  const std::size_t n = testsupport::countAllocations([&] {
    chainImpedanceModel(arm, c, q, qd);
    ASSERT_TRUE(lockJointStops(arm, c.model, q, qd, tau, lock));
    chainImpedanceTask(arm, p, c, q, qd, target, &lock);
  });
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(lock.count, 1);
}

}  // namespace
}  // namespace impnav
