// The closed loop of an arm from a file (src/sim/chain_simulate.cpp): it reaches, it reports a
// blow-up as status 3 without a non-finite row, its step allocates nothing, and with the plant's
// own model the tool follows the decoupled law.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "impnav/control/flags.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/alloc_counter.hpp"
#include "support/elbow3_urdf.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

ChainScenario pandaScene() {
  ChainScenario s;
  s.name = "panda_test";
  s.robot = "panda";
  s.chain = std::make_shared<const Chain>(loadBundledArm("panda"));
  s.start_q = ChainVec(7);
  s.start_q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  ChainData d = makeChainData(*s.chain);
  chainKinematics(*s.chain, d, s.start_q);
  s.start_x = d.tool_p;
  s.target.position = Vec3(0.45, 0.15, 0.40);
  s.controller.stiffness = 9.0;
  s.controller.damping = 6.0;
  s.dt = 0.002;
  s.duration = 4.0;
  return s;
}

bool finiteRow(const ChainStepRecord& r) {
  return std::isfinite(r.t) && r.x.allFinite() && r.target.allFinite() && r.q.allFinite() &&
         r.qd.allFinite() && r.tau.allFinite();
}

TEST(ChainSimulate, PandaReachesAStaticTarget) {
  for (Integrator in : {Integrator::euler, Integrator::semi_implicit, Integrator::rk4}) {
    ChainScenario s = pandaScene();
    s.integrator = in;
    const ChainSimResult r = simulate(s);
    SCOPED_TRACE(std::string(toString(in)));
    EXPECT_EQ(r.metrics.status, 0);
    EXPECT_TRUE(r.metrics.reached);
    EXPECT_LT(r.metrics.final_error, s.tolerance);
    ASSERT_EQ(static_cast<long>(r.records.size()), recordedRows(s));
    for (const ChainStepRecord& row : r.records) ASSERT_TRUE(finiteRow(row));
    // Critically damped (B^2 = 4K) with the exact model: no overshoot beyond a millimetre.
    EXPECT_LT(*r.metrics.overshoot, 1e-3);
    EXPECT_EQ(r.metrics.max_abs_torque.size(), 7u);
  }
}

// With the plant's own model and no limits active, the tool obeys x'' = K (x_d - x) - B x' per
// axis: from rest, after t the error of an axis is e0 (1 + w t) exp(-w t) for B = 2w, K = w^2.
// The torque is held over each step (sample and hold), so the loop follows the law to O(dt).
double deviationFromTheLaw(double dt) {
  ChainScenario s = pandaScene();
  s.integrator = Integrator::rk4;
  s.dt = dt;
  s.duration = 1.0;
  const ChainSimResult r = simulate(s);
  EXPECT_EQ(r.metrics.flag_steps[4], 0) << "a joint-limit damper acted";
  EXPECT_FALSE(r.metrics.torque_limit_exceeded);
  const double w = 3.0;
  const Vec3 e0 = s.target.position - s.start_x;
  double worst = 0.0;
  for (const ChainStepRecord& row : r.records) {
    const Vec3 expected = s.target.position - e0 * (1.0 + w * row.t) * std::exp(-w * row.t);
    worst = std::max(worst, (row.x - expected).norm());
  }
  return worst;
}

TEST(ChainSimulate, ToolFollowsTheDecoupledLaw) {
  const double coarse = deviationFromTheLaw(0.002), fine = deviationFromTheLaw(0.001);
  // A wrong law would leave a deviation that does not vanish with dt; the hold's does, linearly
  // (measured: 1.05 mm at 2 ms, 0.52 mm at 1 ms, of a 0.26 m move).
  EXPECT_LT(coarse, 0.01 * (pandaScene().target.position - pandaScene().start_x).norm());
  EXPECT_NEAR(coarse / fine, 2.0, 0.2);  // first order in dt
}

// The peak of max_i |q̇_i| / v_max,i over the recorded rows (every step recorded), its joint, and
// the rows above 1: what RunMetrics::max_joint_speed_ratio, max_joint_speed_joint and
// joint_speed_limit_steps must be, computed here from the trajectory alone.
struct SpeedsOfRows {
  double peak = -1.0;
  int joint = -1;
  long above = 0;
};
SpeedsOfRows speedsOfRows(const ChainSimResult& r, const Chain& chain) {
  SpeedsOfRows out;
  for (const ChainStepRecord& row : r.records) {
    double row_peak = -1.0;
    for (int i = 0; i < chain.dof; ++i) {
      const double ratio = std::abs(row.qd[i]) / chain.joints[i].velocity_limit;
      if (ratio > row_peak) row_peak = ratio;
      if (ratio > out.peak) {
        out.peak = ratio;
        out.joint = i;
      }
    }
    out.above += row_peak > 1.0;
  }
  return out;
}

// Joint velocity limits (the bundled Panda's file: 2.175 rad/s for joints 1-4, 2.61 for 5-7).
// The gentle reach (K = 9, B = 6) stays below every limit; a stiff one (K = 100, B = 20, the same
// target) goes beyond them: the run reports the peak ratio > 1, the joint it was at, and the
// steps above 1, exactly as the recorded trajectory has them. An arm whose file gives joint 6 a
// limit of 1 mrad/s has joint 6 reported.
TEST(ChainSimulate, JointSpeedsAreJudgedAgainstTheFilesVelocityLimits) {
  ChainScenario gentle = pandaScene();
  const ChainSimResult g = simulate(gentle);
  ASSERT_EQ(static_cast<long>(g.records.size()), g.metrics.steps + 1);  // every step recorded
  ASSERT_TRUE(g.metrics.max_joint_speed_ratio);
  const SpeedsOfRows gr = speedsOfRows(g, *gentle.chain);
  EXPECT_EQ(*g.metrics.max_joint_speed_ratio, gr.peak);
  EXPECT_EQ(g.metrics.max_joint_speed_joint, gr.joint);
  EXPECT_GT(gr.peak, 0.05);
  EXPECT_LT(gr.peak, 1.0);
  EXPECT_EQ(g.metrics.joint_speed_limit_steps, 0);

  ChainScenario stiff = pandaScene();
  stiff.controller.stiffness = 100.0;
  stiff.controller.damping = 20.0;
  stiff.duration = 1.0;
  const ChainSimResult r = simulate(stiff);
  ASSERT_EQ(r.metrics.status, 0);
  ASSERT_TRUE(r.metrics.max_joint_speed_ratio);
  const SpeedsOfRows sr = speedsOfRows(r, *stiff.chain);
  std::printf("stiff reach: peak |qd_i|/v_max,i %.3f at joint %d, %ld steps above 1\n", sr.peak,
              sr.joint + 1, sr.above);
  EXPECT_GT(*r.metrics.max_joint_speed_ratio, 1.0);
  EXPECT_EQ(*r.metrics.max_joint_speed_ratio, sr.peak);
  EXPECT_EQ(r.metrics.max_joint_speed_joint, sr.joint);
  EXPECT_EQ(r.metrics.joint_speed_limit_steps, sr.above);
  EXPECT_GT(sr.above, 0);

  Chain slow6 = *gentle.chain;
  slow6.joints[5].velocity_limit = 1e-3;
  ChainScenario s6 = gentle;
  s6.chain = std::make_shared<const Chain>(slow6);
  const ChainSimResult r6 = simulate(s6);
  EXPECT_EQ(r6.metrics.max_joint_speed_joint, 5);
  EXPECT_GT(*r6.metrics.max_joint_speed_ratio, 1.0);
  EXPECT_EQ(*r6.metrics.max_joint_speed_ratio, speedsOfRows(r6, slow6).peak);

  // no velocity limits at all: nothing to judge
  Chain unlimited = *gentle.chain;
  for (ChainJoint& j : unlimited.joints) j.velocity_limit = std::numeric_limits<double>::infinity();
  ChainScenario su = gentle;
  su.chain = std::make_shared<const Chain>(unlimited);
  const ChainSimResult ru = simulate(su);
  EXPECT_FALSE(ru.metrics.max_joint_speed_ratio);
  EXPECT_EQ(ru.metrics.joint_speed_limit_steps, 0);
}

TEST(ChainSimulate, ABlowUpIsStatus3WithAReasonAndNoNonFiniteRow) {
  ChainScenario s = pandaScene();
  s.controller.stiffness = 1e12;
  s.controller.damping = 1e6;
  s.dt = 0.01;
  s.duration = 2.0;
  Chain c = *s.chain;
  for (int i = 0; i < c.dof; ++i) c.joints[i].effort_limit = std::numeric_limits<double>::infinity();
  s.chain = std::make_shared<const Chain>(c);
  s.joint_stops = false;
  const ChainSimResult r = simulate(s);
  EXPECT_EQ(r.metrics.status, 3);
  ASSERT_TRUE(r.metrics.error.has_value());
  EXPECT_FALSE(r.metrics.error->reason.empty());
  for (const ChainStepRecord& row : r.records) ASSERT_TRUE(finiteRow(row));
}

TEST(ChainSimulate, JointStopsHoldTheLimits) {
  ChainScenario s = pandaScene();
  // No gravity compensation and no torque: the arm falls onto its stops.
  s.controller.stiffness = 1e-9;
  s.controller.damping = 0.0;
  s.controller.gravity = false;
  s.controller.nullspace_damping = 0.0;
  s.controller.joint_limit_damping = 0.0;
  s.integrator = Integrator::semi_implicit;  // explicit Euler gains energy on the undamped fall
  s.duration = 3.0;
  const ChainSimResult r = simulate(s);
  EXPECT_EQ(r.metrics.status, 0);
  EXPECT_GT(r.metrics.joint_stop_steps, 0);
  EXPECT_LE(r.metrics.max_joint_limit_excursion, 0.0);
}

// The stops are a plastic impact (chain_simulate.hpp): on 2000 random Panda states with one to
// three joints past their limits and random rates, after applyJointStops every joint is within
// its limits, no stopped joint moves outward, the kinetic energy ½ q̇ᵀ M q̇ (M at the stopped
// posture) never grows, and the change of rate is an impulse on the stopped joints only (M Δq̇
// is zero on every other joint). Zeroing the stopped joint's rate alone (the law before) breaks
// the last two on most of these states: it leaves the other joints moving as if it still moved.
TEST(ChainSimulate, JointStopsAreAPlasticImpactThatNeverAddsEnergy) {
  const Chain chain = loadBundledArm("panda");
  const int n = chain.dof;
  ChainData work = makeChainData(chain);
  ChainData ref = makeChainData(chain);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0), v(-3.0, 3.0);
  int grew_if_zeroed = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    ChainVec q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
      q[i] = j.q_min + (0.05 + 0.9 * u(rng)) * (j.q_max - j.q_min);
      qd[i] = v(rng);
    }
    const int stops = 1 + trial % 3;
    for (int k = 0; k < stops; ++k) {
      const int i = static_cast<int>(u(rng) * n) % n;
      const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
      q[i] = u(rng) < 0.5 ? j.q_max + 0.01 * u(rng) : j.q_min - 0.01 * u(rng);
    }
    ChainVec q1 = q, qd1 = qd;
    ASSERT_TRUE(applyJointStops(chain, work, q1, qd1));
    chainKinematics(chain, ref, q1);
    chainMassMatrix(chain, ref);
    const double before = 0.5 * qd.dot(ref.M * qd), after = 0.5 * qd1.dot(ref.M * qd1);
    EXPECT_LE(after, before * (1.0 + 1e-12) + 1e-15) << trial;
    const ChainVec impulse = ref.M * (qd1 - qd);
    ChainVec zeroed = qd;  // the law before, for comparison
    for (int i = 0; i < n; ++i) {
      const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
      ASSERT_LE(q1[i], j.q_max);
      ASSERT_GE(q1[i], j.q_min);
      const bool on_max = q[i] > j.q_max, on_min = q[i] < j.q_min;
      if (on_max) {
        EXPECT_LE(qd1[i], 0.0) << trial;
      }
      if (on_min) {
        EXPECT_GE(qd1[i], 0.0) << trial;
      }
      if (!on_max && !on_min) {
        EXPECT_NEAR(impulse[i], 0.0, 1e-9 * (1.0 + impulse.norm())) << trial;
      }
      if ((on_max && qd[i] > 0.0) || (on_min && qd[i] < 0.0)) zeroed[i] = 0.0;
    }
    grew_if_zeroed += 0.5 * zeroed.dot(ref.M * zeroed) > before * (1.0 + 1e-9);
  }
  // the old law raised the energy on a good part of these states: the test can tell them apart
  EXPECT_GT(grew_if_zeroed, 100);
  ChainVec q(n), qd = ChainVec::Constant(n, 1.0);
  for (int i = 0; i < n; ++i) q[i] = chain.joints[static_cast<std::size_t>(i)].q_max + 0.01;
  EXPECT_EQ(testsupport::countAllocations([&] { applyJointStops(chain, work, q, qd); }), 0u);
}

// The thesis elbow arm written as a URDF, run as an arm from a file, against the built-in elbow3
// run by the thesis loop (sim/simulate.cpp): the same law (with a square J, Jᵀ Λ = M J⁻¹), the
// same plant (recursive algorithms against elbow3's closed forms), the same Euler steps.
TEST(ChainSimulate, Elbow3FromAUrdfRunsAsTheBuiltInElbow3) {
  const std::string yaml_tail = "target: [0.50, -0.10, 0.25]\n"
                                "controller: {stiffness: 4, damping: 4, joint_limit_damping: 10}\n"
                                "simulation: {dt: 0.004, duration: 6}\n";
  const Scenario<3> builtin = std::get<Scenario<3>>(parseScenario(
      "robot: {model: elbow3}\nstart: {joints: [0.3, 0.5, -1.0]}\n" + yaml_tail, "e.yaml"));
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "chain_simulate_elbow3";
  fs::create_directories(dir);
  std::ofstream(dir / "elbow3.urdf") << testsupport::elbow3Urdf(builtin.arm);
  std::ofstream(dir / "s.yaml") << "robot: {file: elbow3.urdf, gravity: [0, 0, -9.81]}\n"
                                   "start: {joints: [0.3, 0.5, -1.0]}\n" + yaml_tail;
  const ChainScenario chain = std::get<ChainScenario>(loadScenario(dir / "s.yaml"));
  ASSERT_EQ(chain.dof(), 3);
  EXPECT_LT((chain.start_x - builtin.start_x).norm(), 1e-15);
  const SimResult<3> a = simulate(builtin);
  const ChainSimResult b = simulate(chain);
  ASSERT_EQ(a.records.size(), b.records.size());
  EXPECT_TRUE(a.metrics.reached);
  EXPECT_TRUE(b.metrics.reached);
  double dq = 0.0, dx = 0.0, dtau = 0.0;
  for (std::size_t k = 0; k < a.records.size(); ++k) {
    dq = std::max(dq, (a.records[k].q - b.records[k].q).cwiseAbs().maxCoeff());
    dx = std::max(dx, (a.records[k].x - b.records[k].x).norm());
    dtau = std::max(dtau, (a.records[k].tau - b.records[k].tau).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(dq, 1e-9);
  EXPECT_LT(dx, 1e-9);
  EXPECT_LT(dtau, 1e-9);
  EXPECT_NEAR(*a.metrics.time_to_reach, *b.metrics.time_to_reach, 1e-12);
}

TEST(ChainSimulate, AStepAllocatesNothing) {
  for (Integrator in : {Integrator::euler, Integrator::semi_implicit, Integrator::rk4}) {
    ChainScenario s = pandaScene();
    s.integrator = in;
    s.obstacles = {chainObstacle(geometry::Sphere{Vec3(0.4, 0.1, 0.4), 0.03}, 0),
                   chainObstacle(geometry::Sphere{Vec3(0.2, -0.2, 0.5), 0.05}, 1)};
    s.target.motion = TargetMotion::circle;
    s.target.radius = 0.05;
    s.target.omega = 0.5;
    ChainLoop loop = makeChainLoop(s);
    ChainStepRecord rec;
    rec.q = rec.qd = rec.tau = ChainVec::Zero(7);
    const std::size_t n = testsupport::countAllocations([&] {
      for (int k = 0; k < 50; ++k) {
        chainControl(s, loop, k * s.dt, rec);
        chainAdvance(s, loop);
      }
    });
    EXPECT_EQ(n, 0u) << toString(in);
    EXPECT_TRUE(loop.q.allFinite());
    EXPECT_TRUE(rec.has_obstacles);
  }
}

// The whole-arm step: a Panda among 10 boxes (static and moving) within the range of its links,
// with repulsion and self-collision on: the step still allocates nothing, and the repulsion acts.
TEST(ChainSimulate, AWholeArmStepAmongTenBoxesAllocatesNothing) {
  for (Integrator in : {Integrator::semi_implicit, Integrator::rk4}) {
    ChainScenario s = pandaScene();
    s.integrator = in;
    ChainData kin = makeChainData(*s.chain);
    chainKinematics(*s.chain, kin, s.start_q);
    // Ten thin boxes, each 3 cm beside a link shape's centre (over the links of the arm).
    for (int k = 0; k < 10; ++k) {
      const ChainShape& sh = s.chain->shapes[static_cast<std::size_t>(1 + k % 11)];
      const Vec3 c = bodyPose(kin, sh.body).apply(sh.origin);
      const Vec3 dir = Vec3(std::cos(0.7 * k), std::sin(0.7 * k), 0.3).normalized();
      geometry::Box b{c + dir * (sh.radius + 0.03 + 0.01), Vec3(0.02, 0.08, 0.08),
                      Mat3::Identity()};
      const Vec3 v = k % 3 == 0 ? Vec3(0.0, 0.05, 0.0) : Vec3::Zero();
      s.obstacles.push_back(chainObstacle(b, k, v));
    }
    s.repulsion.obstacles = {true, 3000.0, 0.05, 10.0};
    s.repulsion.self.enabled = true;
    ChainLoop loop = makeChainLoop(s);
    ChainStepRecord rec;
    rec.q = rec.qd = rec.tau = ChainVec::Zero(7);
    std::size_t contacts = 0;
    const std::size_t n = testsupport::countAllocations([&] {
      for (int k = 0; k < 50; ++k) {
        chainControl(s, loop, k * s.dt, rec);
        contacts = std::max(contacts, loop.arm_data.contact_count);
        chainAdvance(s, loop);
      }
    });
    EXPECT_EQ(n, 0u) << toString(in);
    EXPECT_TRUE(loop.q.allFinite());
    EXPECT_TRUE(rec.has_obstacles);
    EXPECT_FALSE(rec.closest_link.empty());
    EXPECT_GE(contacts, 5u);  // the boxes are within the range: the repulsion acted
  }
}

}  // namespace
}  // namespace impnav
