// The impedance controller against closed-form closed-loop responses, and each scheme's law.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "impnav/control/controller.hpp"
#include "impnav/control/flags.hpp"
#include "impnav/control/repulsion.hpp"
#include "impnav/control/rescaling.hpp"
#include "impnav/control/singularity.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {
namespace {

template <int N>
Scenario<N> makeScenario(const ArmParameters<N>& arm, const Vec<N>& start, const Vec<N>& goal) {
  Scenario<N> sc;
  sc.name = "test";
  sc.arm = arm;
  const Model<N> model = buildModel(arm);
  sc.start_q = inverseKinematics(model, start);
  sc.start_x = start;
  sc.target.position = goal;
  sc.controller.stiffness = 4.0;
  sc.controller.damping = 4.0;
  sc.dt = 0.004;
  sc.duration = 6.0;
  return sc;
}

// With full compensation and the exact model the tool obeys ë = −K e − B ė: for K = B = 4 the
// critically damped e(t) = e0 (1 + 2t) e^(−2t), along the straight line.
TEST(Impedance, CriticallyDampedResponseElbow3) {
  const Vec<3> start(0.25, 0.25, 0.30), goal(0.45, -0.05, 0.25);
  const Scenario<3> sc = makeScenario<3>(elbow3Parameters(), start, goal);
  const SimResult<3> r = simulate(sc);
  ASSERT_EQ(r.metrics.status, 0);
  const double e0 = (goal - start).norm();
  double worst = 0.0;
  for (const auto& rec : r.records) {
    const double analytic = e0 * (1.0 + 2.0 * rec.t) * std::exp(-2.0 * rec.t);
    worst = std::max(worst, std::abs((rec.x - goal).norm() - analytic));
  }
  EXPECT_LT(worst, 0.01 * e0) << "largest departure from e0 (1+2t) e^-2t: " << worst;
  EXPECT_LT(*r.metrics.max_path_deviation, 1e-3);
  EXPECT_LT(*r.metrics.overshoot, 1e-6);  // critically damped: no overshoot
}

TEST(Impedance, CriticallyDampedResponsePlanar2) {
  const Vec<2> start(0.45, 0.15), goal(0.15, 0.40);
  const Scenario<2> sc = makeScenario<2>(planar2Parameters(), start, goal);
  const SimResult<2> r = simulate(sc);
  ASSERT_EQ(r.metrics.status, 0);
  const double e0 = (goal - start).norm();
  double worst = 0.0;
  for (const auto& rec : r.records) {
    const double analytic = e0 * (1.0 + 2.0 * rec.t) * std::exp(-2.0 * rec.t);
    worst = std::max(worst, std::abs((rec.x - goal).norm() - analytic));
  }
  EXPECT_LT(worst, 0.01 * e0);
  EXPECT_LT(*r.metrics.max_path_deviation, 1e-3);
}

// Stiffer and softer gains follow their own second-order response too (not a tuned constant).
TEST(Impedance, UnderdampedResponseMatchesLinearSystem) {
  const Vec<3> start(0.30, 0.20, 0.35), goal(0.40, -0.10, 0.25);
  Scenario<3> sc = makeScenario<3>(elbow3Parameters(), start, goal);
  sc.controller.stiffness = 9.0;
  sc.controller.damping = 2.0;  // ζ = 1/3
  sc.dt = 0.001;
  sc.duration = 5.0;
  const SimResult<3> r = simulate(sc);
  ASSERT_EQ(r.metrics.status, 0);
  const double e0 = (goal - start).norm();
  const double wn = 3.0, zeta = 1.0 / 3.0, wd = wn * std::sqrt(1 - zeta * zeta);
  double worst = 0.0;
  for (const auto& rec : r.records) {
    // signed progress along the line: e(t) = e0 e^(−ζωn t)(cos ωd t + ζωn/ωd sin ωd t)
    const double analytic = e0 * std::exp(-zeta * wn * rec.t) *
                            (std::cos(wd * rec.t) + zeta * wn / wd * std::sin(wd * rec.t));
    const double signed_err = (goal - rec.x).dot((goal - start) / e0);
    worst = std::max(worst, std::abs(signed_err - analytic));
  }
  EXPECT_LT(worst, 0.01 * e0);
  EXPECT_GT(*r.metrics.overshoot, 0.2 * e0);  // e^(−ζπ/√(1−ζ²)) = 0.33 overshoot
}

// The steady tracking error on a circle matches |E/Xd| = ω² / |K − ω² + i B ω| times the radius.
double circleAmplitude(double r, double w, double K, double B) {
  return r * w * w / std::abs(std::complex<double>(K - w * w, B * w));
}

TEST(Impedance, CircleTrackingAmplitude) {
  for (double omega : {0.3, 1.0, 3.0}) {
    const Vec<3> centre(0.40, 0.05, 0.30);
    Scenario<3> sc = makeScenario<3>(elbow3Parameters(), Vec<3>(0.42, 0.04, 0.30), centre);
    sc.target.motion = TargetMotion::circle;
    sc.target.radius = 0.04;
    sc.target.omega = omega;
    sc.dt = 0.001;
    sc.duration = 15.0 + 2.0 * kPi / omega;
    const SimResult<3> r = simulate(sc);
    ASSERT_EQ(r.metrics.status, 0);
    const double expected = circleAmplitude(0.04, omega, 4.0, 4.0);
    EXPECT_NEAR(*r.metrics.max_tracking_error_last_period, expected, 0.02 * expected)
        << "omega " << omega;
  }
}

TEST(Repulsion, LawAndRange) {
  RepulsionParams p;
  p.enabled = true;
  p.gain = 500;
  p.range = 0.1;
  p.damping = 20;
  const Obstacle<2> o{Vec<2>(0.0, 0.0), 0.05};
  const std::span<const Obstacle<2>> obs(&o, 1);
  const Vec<2> v(0.1, -0.2);
  // outside the range: nothing, not even damping
  EXPECT_TRUE(repulsiveForce<2>(p, senseClosest<2>(obs, Vec<2>(0.2, 0.0)), v).isZero());
  // inside: Ko (r − R)² along the normal minus Bo Ẋ
  const SensedPoint<2> s = senseClosest<2>(obs, Vec<2>(0.0, 0.09));
  EXPECT_NEAR(s.distance, 0.04, 1e-15);
  const Vec<2> f = repulsiveForce<2>(p, s, v);
  EXPECT_NEAR(f[0], -20 * 0.1, 1e-12);
  EXPECT_NEAR(f[1], 500 * 0.06 * 0.06 + 20 * 0.2, 1e-12);
  // continuous at the edge of the range
  const SensedPoint<2> edge = senseClosest<2>(obs, Vec<2>(0.0, 0.05 + 0.1 - 1e-9));
  EXPECT_LT(repulsiveForce<2>(p, edge, Vec<2>::Zero()).norm(), 1e-12);
  // inside the obstacle it still pushes outward, at the surface value
  const SensedPoint<2> in = senseClosest<2>(obs, Vec<2>(0.0, 0.02));
  EXPECT_LT(in.distance, 0.0);
  const Vec<2> fin = repulsiveForce<2>(p, in, Vec<2>::Zero());
  EXPECT_NEAR(fin[1], 500 * 0.1 * 0.1, 1e-12);
  EXPECT_NEAR(fin[0], 0.0, 1e-15);
}

TEST(Sensor, ClosestObstacleAndTies) {
  const std::vector<Obstacle<3>> obs = {{Vec<3>(1, 0, 0), 0.5}, {Vec<3>(-1, 0, 0), 0.5},
                                        {Vec<3>(0, 3, 0), 0.1}};
  const SensedPoint<3> s = senseClosest<3>(obs, Vec<3>(0, 0, 0));
  EXPECT_EQ(s.index, 0);  // equally close: the first listed
  EXPECT_NEAR(s.distance, 0.5, 1e-15);
  EXPECT_TRUE(s.point.isApprox(Vec<3>(0.5, 0, 0)));
  const SensedPoint<3> s2 = senseClosest<3>(obs, Vec<3>(-0.3, 0, 0));
  EXPECT_EQ(s2.index, 1);
  EXPECT_FALSE(senseClosest<3>(std::span<const Obstacle<3>>(), Vec<3>::Zero()).valid);
}

// The repulsion law is bounded (Ko R² at the surface), so it keeps the tool out only if it can
// balance the attraction. With the target straight behind a sphere, on the line the tool stops
// where K (ρ + s) = Ko (R − ρ)² (ρ: clearance, s: distance from the near surface point to the
// target), which has a root ρ* ≥ 0 iff Ko R² ≥ K s. Checked at three obstacle positions: with
// Ko R² = 3 K s the closest approach is ρ* less a small dynamic overshoot (the approach is damped,
// Bo = 10; measured 2–8 %), never inside; with Ko R² = K s / 2 there is no equilibrium outside and
// the tool goes in. (Off the line the stop is a saddle: the tool later slides round the sphere.)
TEST(Repulsion, StaticBalancePredictsClosestApproach) {
  const Vec<3> start(0.25, 0.25, 0.30), goal(0.50, -0.10, 0.25);
  const double L = (goal - start).norm(), radius = 0.05, R = 0.05, K = 4.0;
  for (double frac : {0.35, 0.5, 0.65}) {
    for (double ratio : {3.0, 0.5}) {
      Scenario<3> sc = makeScenario<3>(elbow3Parameters(), start, goal);
      sc.obstacles = {{start + frac * (goal - start), radius}};
      const double s = (1.0 - frac) * L + radius;
      const double Ko = ratio * K * s / (R * R);
      sc.controller.repulsion = {true, Ko, R, 10.0};
      sc.dt = 0.002;
      sc.duration = 8.0;
      const SimResult<3> r = simulate(sc);
      ASSERT_EQ(r.metrics.status, 0);
      ASSERT_TRUE(r.metrics.min_clearance.has_value());
      const double clearance = *r.metrics.min_clearance;
      if (ratio > 1.0) {
        // Ko ρ² − (2 Ko R + K) ρ + Ko R² − K s = 0, the root below R.
        const double b = 2.0 * Ko * R + K;
        const double rho = (b - std::sqrt(b * b - 4.0 * Ko * (Ko * R * R - K * s))) / (2.0 * Ko);
        EXPECT_GT(clearance, 0.85 * rho) << "frac " << frac;
        EXPECT_LE(clearance, rho * (1.0 + 1e-6)) << "frac " << frac;
      } else {
        EXPECT_LT(clearance, 0.0) << "frac " << frac << ": no equilibrium outside, yet it stayed out";
      }
    }
  }
}

TEST(Rescaling, KeepsDirectionAndLimits) {
  const Vec<3> tau0(1.0, 5.0, -2.0), a(4.0, 20.0, 10.0), lim(3.0, 14.0, 14.0);
  const RescaleResult<3> r = rescaleTorque<3>(tau0, a, lim);
  EXPECT_TRUE(r.rescaled);
  EXPECT_NEAR(r.scale, std::min((3.0 - 1.0) / 4.0, (14.0 - 5.0) / 20.0), 1e-15);
  EXPECT_TRUE(r.tau.isApprox(tau0 + r.scale * a));
  EXPECT_TRUE((r.tau.cwiseAbs().array() <= lim.array() + 1e-12).all());
  // within the limits: untouched
  const RescaleResult<3> ok = rescaleTorque<3>(tau0, 0.1 * a, lim);
  EXPECT_FALSE(ok.rescaled);
  EXPECT_DOUBLE_EQ(ok.scale, 1.0);
  // gravity alone too heavy: clip and say so
  const RescaleResult<3> bad = rescaleTorque<3>(Vec<3>(0.0, 20.0, 0.0), a, lim);
  EXPECT_TRUE(bad.bias_saturated);
  EXPECT_DOUBLE_EQ(bad.scale, 0.0);
  EXPECT_DOUBLE_EQ(bad.tau[1], 14.0);
}

TEST(Rescaling, StraightPathUnderTorqueLimits) {
  auto arm = planar2Parameters();
  arm.tau_max = Vec<2>(3.0, 1.4);
  const Vec<2> start(0.55, 0.05), goal(0.05, 0.45);
  Scenario<2> sc = makeScenario<2>(arm, start, goal);
  sc.controller.stiffness = 16.0;  // enough to saturate
  sc.controller.damping = 8.0;
  sc.duration = 8.0;
  const SimResult<2> clipped = simulate(sc);
  sc.controller.saturation = Saturation::rescale;
  const SimResult<2> rescaled = simulate(sc);
  ASSERT_EQ(clipped.metrics.status, 0);
  ASSERT_EQ(rescaled.metrics.status, 0);
  EXPECT_TRUE(clipped.metrics.torque_limit_exceeded);
  EXPECT_FALSE(rescaled.metrics.torque_limit_exceeded);
  EXPECT_GT(rescaled.metrics.flag_steps[1], 0);  // rescaled
  EXPECT_LT(*rescaled.metrics.max_path_deviation, 1e-3);
  EXPECT_GT(*clipped.metrics.max_path_deviation, 5.0 * *rescaled.metrics.max_path_deviation);
  EXPECT_TRUE(rescaled.metrics.reached);
}

TEST(Singularity, DampedInverseIsExactAwayAndBoundedAt) {
  const Model<3> arm = elbow3Model();
  SingularityParams p;
  const Mat<3> J = toolJacobian(arm, Vec<3>(0.2, 0.3, -1.0));
  const DampedInverse<3> inv(J, p);
  EXPECT_FALSE(inv.damped());
  const Vec<3> v(0.1, -0.2, 0.3);
  EXPECT_TRUE((J * inv.solve(v)).isApprox(v, 1e-12));
  for (double q3 : {-1e-3, -1e-8, 0.0}) {
    const DampedInverse<3> s(toolJacobian(arm, Vec<3>(0.2, 0.3, q3)), p);
    EXPECT_TRUE(s.damped());
    const Vec<3> y = s.solve(v);
    ASSERT_TRUE(y.allFinite());
    EXPECT_LE(y.norm(), v.norm() * std::max(1.0 / p.threshold, 1.0 / (2.0 * p.max_damping)) + 1e-9);
  }
  // tool on the base axis: q1 column of J vanishes
  Vec<3> q_axis;
  ASSERT_TRUE(inverseKinematicsUnchecked(arm, Vec<3>(0.0, 0.0, 0.45), q_axis));
  const DampedInverse<3> ax(toolJacobian(arm, q_axis), p);
  EXPECT_TRUE(ax.damped());
  EXPECT_TRUE(ax.solve(v).allFinite());
}

// Starting exactly at the elbow singularity (stretched, q3 = 0) gives finite, bounded torques and
// a run that still gets to the target.
TEST(Singularity, StartAtStretchedArm) {
  Scenario<3> sc = makeScenario<3>(elbow3Parameters(), Vec<3>(0.45, 0.0, 0.30), Vec<3>(0.35, 0.1, 0.3));
  sc.start_q = Vec<3>(0.0, 0.1, 0.0);
  sc.start_x = toolPosition(buildModel(sc.arm), sc.start_q);
  sc.controller.joint_limit_damping = 10.0;
  sc.duration = 10.0;
  const SimResult<3> r = simulate(sc);
  ASSERT_EQ(r.metrics.status, 0);
  EXPECT_GT(r.metrics.flag_steps[0], 0);  // singular at the start
  for (double t : r.metrics.max_abs_torque) EXPECT_LT(t, 100.0);
  EXPECT_TRUE(r.metrics.reached);
}

// The joint-space PD solves the target's joints once per target point: the goal follows a moved
// target (same ControlState), and equals the inverse kinematics of each.
TEST(JointPd, GoalFollowsTheTargetPoint) {
  const Model<3> model = buildModel(elbow3Parameters());
  ControllerParams p;
  p.type = ControllerType::joint_pd;
  p.stiffness = 4.0;
  p.damping = 4.0;
  ControlState<3> state;
  ArmTerms<3> terms;
  const Vec<3> q = inverseKinematics(model, Vec<3>(0.25, 0.25, 0.30)), qd = Vec<3>::Zero();
  Target<3> target;
  for (const Vec<3>& goal : {Vec<3>(0.50, -0.10, 0.25), Vec<3>(0.50, -0.10, 0.25),
                             Vec<3>(0.30, 0.20, 0.40)}) {
    target.position = goal;
    const ControlOutput<3> out =
        controlStep<3>(model, p, target, {}, q, qd, 0.0, 0.004, state, terms);
    const Vec<3> q_goal = inverseKinematics(model, goal);
    EXPECT_TRUE(state.q_goal.isApprox(q_goal, 1e-14));
    // τ = Kp (q_goal − q) − Kv q̇ + G (gravity compensated by default).
    EXPECT_TRUE(out.tau.isApprox(4.0 * (q_goal - q) + terms.gravity, 1e-12)) << out.tau.transpose();
  }
}

}  // namespace
}  // namespace impnav
