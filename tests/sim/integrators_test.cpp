// The fixed-step integrators of src/sim/integrators.cpp checked against physics: energy
// conservation with zero torque and no friction, the ranking Euler > semi-implicit > RK4 of the
// energy drift, the order of convergence as dt shrinks, the single-step formulas, dissipation
// with friction, and actuator clipping.
//
// Energy drift is measured as max_t |E(t) − E(0)| / max_t T(t): the largest kinetic energy along
// the run is the energy actually exchanged between kinetic and potential, and does not depend on
// where the potential's zero is (E(0) alone would). The secular drift (mean energy over the last
// second against the first, same scale) separates a systematic drift from a bounded oscillation.
#include "impnav/sim/integrators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "impnav/model/dynamics.hpp"

namespace impnav {
namespace {

template <int N>
struct Start {
  const char* name;
  ArmParameters<N> params;
  Vec<N> q, qd;
};

std::vector<Start<3>> elbow3Starts() {
  const auto p = elbow3Parameters();  // gravity (0, 0, -9.81)
  return {{"elbow3 swinging", p, Vec<3>(0.3, 0.5, -1.0), Vec<3>(1.0, -0.5, 2.0)},
          {"elbow3 falling from rest", p, Vec<3>(0.0, 1.2, -2.0), Vec<3>::Zero()},
          {"elbow3 fast", p, Vec<3>(-1.0, 0.1, -0.3), Vec<3>(2.0, 1.0, -3.0)}};
}

std::vector<Start<2>> planar2Starts() {
  auto vertical = planar2Parameters();
  vertical.gravity = Vec3(0.0, -9.81, 0.0);
  return {{"planar2 horizontal", planar2Parameters(), Vec<2>(0.0, 1.0), Vec<2>(1.0, -2.0)},
          {"planar2 through q2 = 0", planar2Parameters(), Vec<2>(0.5, -2.5), Vec<2>(3.0, 0.5)},
          {"planar2 vertical", vertical, Vec<2>(-1.2, 0.4), Vec<2>::Zero()}};
}

struct Drift {
  double relative = 0.0;  // max |E - E0| / max T: the largest energy error
  double secular = 0.0;   // |mean E over the last second - mean E over the first| / max T
  double max_kinetic = 0.0;
};

template <int N>
Drift energyDrift(const Start<N>& start, Integrator integrator, double dt, double duration) {
  const Model<N> arm = buildModel(start.params);
  PlantState<N> s;
  s.q = start.q;
  s.qd = start.qd;
  const Vec<N> zero = Vec<N>::Zero();
  const double e0 = totalEnergy(arm, s.q, s.qd);
  double worst = 0.0, tmax = 0.0, first = 0.0, last = 0.0;
  const long steps = std::lround(duration / dt), window = std::lround(1.0 / dt);
  for (long k = 0; k < steps; ++k) {
    integrate(arm, s, zero, dt, integrator);
    const double e = totalEnergy(arm, s.q, s.qd);
    if (!std::isfinite(e)) {
      const double inf = std::numeric_limits<double>::infinity();
      return {inf, inf, tmax};
    }
    worst = std::max(worst, std::abs(e - e0));
    tmax = std::max(tmax, 0.5 * s.qd.dot(massMatrix(arm, s.q) * s.qd));
    if (k < window) first += e / static_cast<double>(window);
    if (k >= steps - window) last += e / static_cast<double>(window);
  }
  return {worst / tmax, std::abs(last - first) / tmax, tmax};
}

TEST(Integrators, Rk4ConservesEnergyOver10s) {
  // The criterion: RK4, dt = 1e-3, 10 s, zero torque, no friction: drift < 1e-6.
  auto check = [](const auto& start) {
    const Drift d = energyDrift(start, Integrator::rk4, 1e-3, 10.0);
    std::printf("[ energy   ] %-24s rk4 dt=1e-3 10 s: drift %.2e (max kinetic %.3g J)\n",
                start.name, d.relative, d.max_kinetic);
    EXPECT_GT(d.max_kinetic, 0.1) << start.name << ": the arm must actually move";
    EXPECT_LT(d.relative, 1e-6) << start.name;
  };
  for (const auto& s : elbow3Starts()) check(s);
  for (const auto& s : planar2Starts()) check(s);
}

TEST(Integrators, EnergyDriftRanksEulerSemiImplicitRk4) {
  // Same runs at dt = 1e-3 over 10 s. Where gravity drives the motion (elbow3, vertical planar2)
  // the thesis' Euler (A.1.6.2–3) drifts most, semi-implicit Euler less, RK4 least, by the
  // largest energy error and by the secular drift (mean E over the last second against the
  // first) alike.
  //
  // Not so on the horizontal planar2, whose energy is all kinetic, ½ q̇ᵀ M(q) q̇: semi-implicit
  // Euler in (q, q̇) is symplectic only for a constant mass matrix, and here it drifts
  // secularly, about twice as fast as the thesis' Euler (measured: 5.5e-3 against 2.6e-3 in
  // 10 s, both linear in t). Those starts are printed, and only RK4's lead is asserted for them.
  auto check = [](const auto& start, bool gravity_driven) {
    const Drift euler = energyDrift(start, Integrator::euler, 1e-3, 10.0);
    const Drift semi = energyDrift(start, Integrator::semi_implicit, 1e-3, 10.0);
    const Drift rk4 = energyDrift(start, Integrator::rk4, 1e-3, 10.0);
    std::printf(
        "[ energy   ] %-24s max error euler %.2e, semi-implicit %.2e, rk4 %.2e;"
        " secular %.2e, %.2e, %.2e\n",
        start.name, euler.relative, semi.relative, rk4.relative, euler.secular, semi.secular,
        rk4.secular);
    if (gravity_driven) {
      EXPECT_GT(euler.relative, semi.relative) << start.name;
      EXPECT_GT(euler.secular, semi.secular) << start.name;
    }
    // RK4's error is orders of magnitude below either first-order scheme's
    EXPECT_GT(std::min(euler.relative, semi.relative), 1e4 * rk4.relative) << start.name;
    EXPECT_GT(std::min(euler.secular, semi.secular), 1e4 * rk4.secular) << start.name;
  };
  for (const auto& s : elbow3Starts()) check(s, true);
  const auto p2 = planar2Starts();
  check(p2[0], false);
  check(p2[1], false);
  check(p2[2], true);
}

// ------------------------------------------------------------------------------------------
// Per integrator: order of convergence and the size of its energy error.

struct IntegratorCase {
  Integrator integrator;
  double order;             // expected global order of accuracy
  std::vector<double> dts;  // three step sizes, halving
  double energy_bound;      // bound on the largest relative energy error at dt = 1e-3 over 10 s:
                            // the 1e-6 for RK4; for the first-order schemes a sanity bound
                            // ~3x above the largest measured (Euler 0.11, semi-implicit 0.028)
};

std::string caseName(const ::testing::TestParamInfo<IntegratorCase>& info) {
  return std::string(toString(info.param.integrator));
}

class IntegratorTest : public ::testing::TestWithParam<IntegratorCase> {};

template <int N>
PlantState<N> run(const Start<N>& start, Integrator integrator, double dt, double duration) {
  const Model<N> arm = buildModel(start.params);
  PlantState<N> s;
  s.q = start.q;
  s.qd = start.qd;
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) integrate(arm, s, Vec<N>(Vec<N>::Zero()), dt, integrator);
  return s;
}

template <int N>
double stateError(const PlantState<N>& a, const PlantState<N>& b) {
  return std::max((a.q - b.q).cwiseAbs().maxCoeff(), (a.qd - b.qd).cwiseAbs().maxCoeff());
}

TEST_P(IntegratorTest, ConvergesWithItsOrder) {
  // Error of (q, q̇) at T = 1 s against RK4 at dt = 1e-4 (error ~1e-14, far below the errors
  // measured), for three halving steps: the observed order log2(e(dt) / e(dt/2)) must be within
  // 0.25 of the expected one on both halvings.
  const IntegratorCase& c = GetParam();
  auto check = [&](const auto& start) {
    const auto ref = run(start, Integrator::rk4, 1e-4, 1.0);
    double e[3];
    for (int i = 0; i < 3; ++i) e[i] = stateError(run(start, c.integrator, c.dts[i], 1.0), ref);
    const double p1 = std::log2(e[0] / e[1]), p2 = std::log2(e[1] / e[2]);
    std::printf("[ order    ] %-24s %-13s errors %.2e %.2e %.2e: order %.3f, %.3f\n", start.name,
                std::string(toString(c.integrator)).c_str(), e[0], e[1], e[2], p1, p2);
    EXPECT_NEAR(p1, c.order, 0.25) << start.name;
    EXPECT_NEAR(p2, c.order, 0.25) << start.name;
  };
  check(elbow3Starts()[0]);
  check(planar2Starts()[2]);
}

TEST_P(IntegratorTest, EnergyErrorIsBounded) {
  const IntegratorCase& c = GetParam();
  for (const auto& s : elbow3Starts())
    EXPECT_LT(energyDrift(s, c.integrator, 1e-3, 10.0).relative, c.energy_bound) << s.name;
  for (const auto& s : planar2Starts())
    EXPECT_LT(energyDrift(s, c.integrator, 1e-3, 10.0).relative, c.energy_bound) << s.name;
}

TEST_P(IntegratorTest, FrictionDissipatesEnergy) {
  // With viscous + Coulomb friction and zero torque the total energy never rises (beyond the
  // integrator's own error, which RK4 keeps ~1e-9 here; the others get 1e-3 of the energy).
  const IntegratorCase& c = GetParam();
  auto p = elbow3Parameters();
  p.viscous = Vec<3>(0.3, 0.3, 0.3);
  p.coulomb = Vec<3>(0.05, 0.05, 0.05);
  const Model<3> arm = buildModel(p);
  PlantState<3> s;
  s.q = Vec<3>(0.3, 0.5, -1.0);
  s.qd = Vec<3>(1.0, -0.5, 2.0);
  const double e0 = totalEnergy(arm, s.q, s.qd);
  double previous = e0, rise = 0.0;
  for (int k = 0; k < 3000; ++k) {
    integrate(arm, s, Vec<3>(Vec<3>::Zero()), 1e-3, c.integrator);
    const double e = totalEnergy(arm, s.q, s.qd);
    rise = std::max(rise, e - previous);
    previous = e;
  }
  EXPECT_LT(previous, e0 - 0.1) << "3 s of friction must take energy out";
  const double slack = c.integrator == Integrator::rk4 ? 1e-9 : 1e-3;
  EXPECT_LT(rise, slack * std::abs(e0));
}

INSTANTIATE_TEST_SUITE_P(
    AllIntegrators, IntegratorTest,
    ::testing::Values(IntegratorCase{Integrator::euler, 1.0, {2e-3, 1e-3, 5e-4}, 0.5},
                      IntegratorCase{Integrator::semi_implicit, 1.0, {2e-3, 1e-3, 5e-4}, 0.1},
                      IntegratorCase{Integrator::rk4, 4.0, {2e-2, 1e-2, 5e-3}, 1e-6}),
    caseName);

// ------------------------------------------------------------------------------------------
// The single steps, exactly as written down (thesis A.1.6.2–3 for Euler).

TEST(Integrators, SingleStepFormulas) {
  const Model<3> arm = elbow3Model();
  const Vec<3> q(0.3, -0.7, 1.1), qd(0.5, -1.2, 2.0), tau(1, -2, 0.5);
  const Vec<3> a = forwardDynamics(arm, q, qd, tau);
  const double dt = 1e-2;
  // integrate() may use closed forms of the same dynamics: equal to ~1e-15 relative.
  const double tol = 1e-13;
  {
    PlantState<3> s{q, qd, 2.0};
    const Vec<3> a_ret = integrate(arm, s, tau, dt, Integrator::euler);
    EXPECT_LT((a_ret - a).norm(), tol * a.norm());
    EXPECT_LT((s.qd - (qd + a * dt)).norm(), tol);
    EXPECT_LT((s.q - (q + qd * dt + 0.5 * a * dt * dt)).norm(), tol);
    EXPECT_DOUBLE_EQ(s.t, 2.0 + dt);
  }
  {
    PlantState<3> s{q, qd, 0.0};
    integrate(arm, s, tau, dt, Integrator::semi_implicit);
    EXPECT_LT((s.qd - (qd + a * dt)).norm(), tol);
    EXPECT_LT((s.q - (q + (qd + a * dt) * dt)).norm(), tol);
  }
  {
    // RK4 against the textbook tableau on (q, q̇) with the reference forward dynamics.
    auto f = [&](const Vec<3>& x, const Vec<3>& v) { return forwardDynamics(arm, x, v, tau); };
    const Vec<3> k1v = qd, k1a = f(q, qd);
    const Vec<3> k2v = qd + 0.5 * dt * k1a, k2a = f(q + 0.5 * dt * k1v, k2v);
    const Vec<3> k3v = qd + 0.5 * dt * k2a, k3a = f(q + 0.5 * dt * k2v, k3v);
    const Vec<3> k4v = qd + dt * k3a, k4a = f(q + dt * k3v, k4v);
    PlantState<3> s{q, qd, 0.0};
    integrate(arm, s, tau, dt, Integrator::rk4);
    EXPECT_LT((s.q - (q + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v))).norm(), tol);
    EXPECT_LT((s.qd - (qd + dt / 6 * (k1a + 2 * k2a + 2 * k3a + k4a))).norm(), tol);
  }
}

TEST(Integrators, NamesRoundTrip) {
  for (Integrator i : {Integrator::euler, Integrator::semi_implicit, Integrator::rk4})
    EXPECT_EQ(parseIntegrator(toString(i)), i);
  EXPECT_FALSE(parseIntegrator("RK4").has_value());
  EXPECT_FALSE(parseIntegrator("").has_value());
}

// ------------------------------------------------------------------------------------------
// Actuator saturation.

TEST(Integrators, ClipTorqueClips) {
  auto p = elbow3Parameters();
  p.tau_max = Vec<3>(2.0, 3.0, 4.0);
  EXPECT_EQ(clipTorque(p, Vec<3>(5.0, -5.0, 1.0)), Vec<3>(2.0, -3.0, 1.0));
  EXPECT_EQ(clipTorque(p, Vec<3>(-2.0, 3.0, -4.0)), Vec<3>(-2.0, 3.0, -4.0));  // on the limit
  EXPECT_EQ(clipTorque(p, Vec<3>(1e300, -1e300, 0.0)), Vec<3>(2.0, -3.0, 0.0));
  // the default is no limit
  const auto free = elbow3Parameters();
  EXPECT_EQ(clipTorque(free, Vec<3>(1e6, -1e6, 3.0)), Vec<3>(1e6, -1e6, 3.0));
  // clipping keeps the sign and never increases a magnitude
  auto p2 = planar2Parameters();
  p2.tau_max = Vec<2>(0.5, 10.0);
  for (double t : {-7.0, -0.5, -0.1, 0.0, 0.2, 0.5, 9.0}) {
    const Vec<2> c = clipTorque(p2, Vec<2>(t, t));
    EXPECT_LE(std::abs(c[0]), std::min(std::abs(t), 0.5));
    EXPECT_GE(c[0] * t, 0.0);
    EXPECT_EQ(c[1], t);
  }
}

// The mechanical joint stops (issue 18, item 10) are inelastic: a joint past its limit is put
// back on it, its rate into the stop zeroed, its rate away from the stop kept; joints within
// their limits are untouched.
TEST(Integrators, JointStopIsInelastic) {
  const ArmParameters<3> p = elbow3Parameters();  // q3 in [-2.13, 0]
  PlantState<3> s;
  s.q = Vec<3>(0.2, p.q_min[1] - 0.1, 0.05);
  s.qd = Vec<3>(1.5, -2.0, 3.0);
  EXPECT_TRUE(applyJointStops(p, s));
  EXPECT_EQ(s.q, Vec<3>(0.2, p.q_min[1], p.q_max[2]));
  EXPECT_EQ(s.qd, Vec<3>(1.5, 0.0, 0.0));
  // On the stop and moving away from it: the rate is kept.
  s.q[2] = p.q_max[2] + 1e-9;
  s.qd[2] = -0.7;
  EXPECT_TRUE(applyJointStops(p, s));
  EXPECT_EQ(s.q[2], p.q_max[2]);
  EXPECT_EQ(s.qd[2], -0.7);
  PlantState<3> inside;
  inside.q = Vec<3>(0.1, 0.2, -0.3);
  inside.qd = Vec<3>(1, 2, 3);
  const PlantState<3> before = inside;
  EXPECT_FALSE(applyJointStops(p, inside));
  EXPECT_EQ(inside.q, before.q);
  EXPECT_EQ(inside.qd, before.qd);
}

}  // namespace
}  // namespace impnav
