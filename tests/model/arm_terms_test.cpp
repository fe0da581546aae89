// The closed forms of src/model/arm_terms.cpp against the generic reference algorithms, and the
// fast plant step (forwardDynamicsFast, integrate) against the generic one.
//
// Tolerance: 1e-12 relative, norm-wise, for each term: ||a - b|| <= 1e-12 max(||b||, scale),
// where a is the closed form, b the generic algorithm and `scale` the term's natural size at
// that state, so that a term that vanishes at this state (G with gravity along an axis, C q̇ at
// q̇ = 0, ...) is compared relative to what it would be nearby rather than to zero:
//   x, J:      L = sum of the link lengths and the base height [m]
//   J̇ q̇:      L |q̇|² [m/s²]
//   M:         ||M||
//   C q̇:      ||M|| |q̇|² [N m]
//   G:         m_total |g| L [N m]
// The parameters are random (tests/support/random_states.hpp: lengths, masses, COMs — including
// elbow3's base link off the z0 axis —, inertias, base height, payload, gravity of any direction)
// and a third of the states are near a singular pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "impnav/model/arm_terms.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/sim/integrators.hpp"
#include "support/random_states.hpp"

namespace impnav {
namespace {

using testsupport::StateSampler;

constexpr double kRelTol = 1e-12;
constexpr int kModels = 40;           // random parameter sets per arm
constexpr int kStatesPerModel = 250;  // 10 000 states per arm

template <int N>
double lengthScale(const Model<N>& m) {
  double L = m.tool.norm();
  for (const Vec3& o : m.joint_origin) L += o.norm();
  return L;
}

template <int N>
double massScale(const Model<N>& m) {
  double s = 0.0;
  for (double mass : m.body_mass) s += mass;
  return s;
}

template <int N>
std::string stateText(const Vec<N>& q, const Vec<N>& qd) {
  const Eigen::IOFormat f(17, Eigen::DontAlignCols, ", ", ", ", "", "", "(", ")");
  std::ostringstream s;
  s << "q = " << q.format(f) << ", qd = " << qd.format(f) << ", " << testsupport::seedText();
  return s.str();
}

// ||a - b|| / max(||b||, scale); 0 when a == b (also where both vanish, e.g. C q̇ at q̇ = 0)
template <typename A, typename B>
double relErr(const A& a, const B& b, double scale) {
  const double d = (a - b).norm();
  return d == 0.0 ? 0.0 : d / std::max(b.norm(), scale);
}

struct Worst {
  double value = 0.0;
  std::string where;
  void update(double v, const std::string& w) {
    if (v > value || std::isnan(v)) {
      value = v;
      where = w;
    }
  }
};

template <int N>
struct TermErrors {
  Worst x, J, jdot, M, coriolis, gravity;

  void compare(const Model<N>& m, const Vec<N>& q, const Vec<N>& qd) {
    ArmTerms<N> fast, ref;
    computeArmTerms(m, q, qd, fast);
    computeArmTermsGeneric(m, q, qd, ref);
    const double L = lengthScale(m);
    const double w2 = qd.squaredNorm();
    const double Mn = ref.M.norm();
    const std::string w = stateText<N>(q, qd);
    x.update(relErr(fast.x, ref.x, L), w);
    J.update(relErr(fast.J, ref.J, L), w);
    jdot.update(relErr(fast.Jdot_qd, ref.Jdot_qd, L * w2), w);
    M.update(relErr(fast.M, ref.M, Mn), w);
    coriolis.update(relErr(fast.coriolis, ref.coriolis, Mn * w2), w);
    gravity.update(relErr(fast.gravity, ref.gravity, massScale(m) * m.gravity.norm() * L), w);
  }

  // The worst relative errors, in the test's XML output (--gtest_output=xml).
  void record() const {
    const auto put = [](const char* key, double v) {
      std::ostringstream s;
      s << std::scientific << std::setprecision(2) << v;
      ::testing::Test::RecordProperty(key, s.str());
    };
    put("worst_x", x.value);
    put("worst_J", J.value);
    put("worst_Jdot_qd", jdot.value);
    put("worst_M", M.value);
    put("worst_coriolis", coriolis.value);
    put("worst_gravity", gravity.value);
  }

  void expectBelow(double tol) const {
    EXPECT_LE(x.value, tol) << "x at " << x.where;
    EXPECT_LE(J.value, tol) << "J at " << J.where;
    EXPECT_LE(jdot.value, tol) << "Jdot qd at " << jdot.where;
    EXPECT_LE(M.value, tol) << "M at " << M.where;
    EXPECT_LE(coriolis.value, tol) << "C qd at " << coriolis.where;
    EXPECT_LE(gravity.value, tol) << "G at " << gravity.where;
  }
};

template <int N>
void closedFormMatchesGeneric(const ArmParameters<N>& defaults, std::uint64_t salt) {
  StateSampler rng(salt);
  TermErrors<N> err;
  int states = 0;
  for (int k = 0; k < kModels; ++k) {
    // model 0: the spec's arm; model 1: the spec's arm in a tilted gravity; then random arms
    ArmParameters<N> p = k == 0 ? defaults : rng.perturbed(defaults);
    if (k == 1) {
      p = defaults;
      p.gravity = rng.gravity<N>();
    }
    const Model<N> m = buildModel(p);
    ASSERT_TRUE(m.closed_form) << "model " << k;
    for (int s = 0; s < kStatesPerModel; ++s, ++states)
      err.compare(m, rng.angles<N>(p), rng.rates<N>());
  }
  EXPECT_GE(states, 10000);
  err.expectBelow(kRelTol);
  err.record();
}

TEST(ArmTermsClosedForm, Elbow3MatchesGenericAtRandomStatesAndParameters) {
  closedFormMatchesGeneric(elbow3Parameters(), 101);
}

TEST(ArmTermsClosedForm, Planar2MatchesGenericAtRandomStatesAndParameters) {
  closedFormMatchesGeneric(planar2Parameters(), 102);
}

// Exactly singular poses and their close neighbours, with large rates.
TEST(ArmTermsClosedForm, Elbow3AtSingularPoses) {
  StateSampler rng(103);
  TermErrors<3> err;
  const auto p = rng.perturbed(elbow3Parameters());
  for (const auto& params : {elbow3Parameters(), p}) {
    const Model<3> m = buildModel(params);
    const double L2 = params.links[1].length, L3 = params.links[2].length;
    for (double q2 : {-kPi / 2, -0.47, 0.0, 0.3, kPi / 2, 1.484}) {
      for (double d : {0.0, 1e-12, -1e-9, 1e-6}) {
        const Vec<3> qd = rng.uniformVec<3>(-10.0, 10.0);
        err.compare(m, Vec<3>(0.7, q2, d), qd);        // stretched
        err.compare(m, Vec<3>(-1.2, q2, kPi + d), qd);  // folded back
        // tool on the z0 axis: L2 c2 + L3 c23 = 0
        const double c = -L2 * std::cos(q2) / L3;
        if (std::abs(c) <= 1.0) err.compare(m, Vec<3>(0.4, q2, std::acos(c) - q2 + d), qd);
      }
    }
  }
  err.expectBelow(kRelTol);
}

TEST(ArmTermsClosedForm, Planar2AtSingularPoses) {
  StateSampler rng(104);
  TermErrors<2> err;
  const auto p = rng.perturbed(planar2Parameters());
  for (const auto& params : {planar2Parameters(), p}) {
    const Model<2> m = buildModel(params);
    for (double q1 : {-2.0, 0.0, 1.0}) {
      for (double d : {0.0, 1e-12, -1e-9, 1e-6}) {
        const Vec<2> qd = rng.uniformVec<2>(-10.0, 10.0);
        err.compare(m, Vec<2>(q1, d), qd);
        err.compare(m, Vec<2>(q1, kPi - d), qd);
        err.compare(m, Vec<2>(q1, -kPi + d), qd);
      }
    }
  }
  err.expectBelow(kRelTol);
}

// The spec's printed values (shared/spec/robots.md) through the closed forms.
TEST(ArmTermsClosedForm, ReproducesTheSpecValues) {
  constexpr double kTol = 5e-9;
  {
    const auto arm = elbow3Model();
    ArmTerms<3> t;
    computeArmTerms(arm, Vec<3>(0.3, -0.7, 1.1), Vec<3>(0.5, -1.2, 2.0), t);
    EXPECT_NEAR(t.x[0], 0.483181448, kTol);
    EXPECT_NEAR(t.x[1], 0.149465537, kTol);
    EXPECT_NEAR(t.x[2], 0.113560197, kTol);
    EXPECT_NEAR(t.M(0, 0), 0.540501495, kTol);
    EXPECT_NEAR(t.M(1, 1), 0.551647302, kTol);
    EXPECT_NEAR(t.M(1, 2), 0.185823651, kTol);
    EXPECT_NEAR(t.M(2, 2), 0.145, kTol);
    const Vec<3> b = t.coriolis + t.gravity;
    EXPECT_NEAR(b[0], -0.318419164, kTol);
    EXPECT_NEAR(b[1], 9.49399360, 5e-8);
    EXPECT_NEAR(b[2], 2.84579687, 5e-8);
    const Vec<3> qdd = forwardDynamicsFast(arm, Vec<3>(0.3, -0.7, 1.1), Vec<3>(0.5, -1.2, 2.0),
                                           Vec<3>(1, -2, 0.5));
    EXPECT_NEAR(qdd[0], 2.43925165, 5e-8);
    EXPECT_NEAR(qdd[1], -27.0736263, 5e-7);
    EXPECT_NEAR(qdd[2], 18.5180911, 5e-7);
  }
  {
    auto params = planar2Parameters();
    params.gravity = Vec3(0.0, -9.81, 0.0);
    const auto arm = buildModel(params);
    ArmTerms<2> t;
    computeArmTerms(arm, Vec<2>(0.3, 1.0), Vec<2>(0.5, -0.7), t);
    EXPECT_NEAR(t.M(0, 0), 0.734508830, kTol);
    EXPECT_NEAR(t.M(0, 1), 0.277254415, kTol);
    EXPECT_NEAR(t.M(1, 1), 0.18, kTol);
    EXPECT_NEAR(t.coriolis[0], 0.0318076032, 5e-10);
    EXPECT_NEAR(t.coriolis[1], 0.0378661943, 5e-10);
    EXPECT_NEAR(t.coriolis[0] + t.gravity[0], 12.8525269, 5e-7);
    EXPECT_NEAR(t.coriolis[1] + t.gravity[1], 1.61236430, 5e-8);
    const Vec<2> qdd =
        forwardDynamicsFast(arm, Vec<2>(0.3, 1.0), Vec<2>(0.5, -0.7), Vec<2>(Vec<2>::Zero()));
    EXPECT_NEAR(qdd[0], -33.7254512, 5e-7);
    EXPECT_NEAR(qdd[1], 42.9898108, 5e-7);
  }
}

// elbow3's mass matrix is block diagonal (M12 = M13 = 0 exactly in the closed form) for every
// parameter set of its structure: the generic CRBA agrees to rounding.
TEST(ArmTermsClosedForm, Elbow3MassMatrixIsBlockDiagonalForGeneralParameters) {
  StateSampler rng(105);
  for (int k = 0; k < 200; ++k) {
    const auto p = rng.perturbed(elbow3Parameters());
    const Model<3> m = buildModel(p);
    const Vec<3> q = rng.angles<3>(p);
    const Mat<3> M = massMatrix(m, q);
    EXPECT_LE(std::abs(M(0, 1)) + std::abs(M(0, 2)), 1e-14 * M.norm()) << stateText<3>(q, q);
  }
}

// A chain without the structure is computed by the generic algorithms (bit for bit), and the
// closed forms would indeed be wrong for it.
TEST(ArmTermsFallback, NonConformingModelsUseTheGenericAlgorithms) {
  StateSampler rng(106);
  auto expectFallback = [&](Model<3> m, const char* what) {
    m.closed_form = hasClosedForm(m);
    EXPECT_FALSE(m.closed_form) << what;
    Model<3> forced = m;
    forced.closed_form = true;  // what the closed forms would give
    double wrong = 0.0;
    for (int s = 0; s < 50; ++s) {
      const Vec<3> q = rng.angles<3>(m.params), qd = rng.rates<3>();
      ArmTerms<3> t, ref, bad;
      computeArmTerms(m, q, qd, t);
      computeArmTermsGeneric(m, q, qd, ref);
      computeArmTerms(forced, q, qd, bad);
      EXPECT_TRUE(t.x == ref.x && t.J == ref.J && t.Jdot_qd == ref.Jdot_qd && t.M == ref.M &&
                  t.coriolis == ref.coriolis && t.gravity == ref.gravity)
          << what << " at " << stateText<3>(q, qd);
      const Vec<3> tau = rng.torques<3>();
      EXPECT_TRUE(forwardDynamicsFast(m, q, qd, tau) == forwardDynamics(m, q, qd, tau)) << what;
      wrong = std::max({wrong, (bad.M - ref.M).norm(), (bad.coriolis - ref.coriolis).norm(),
                        (bad.gravity - ref.gravity).norm(), (bad.x - ref.x).norm()});
    }
    EXPECT_GT(wrong, 1e-6) << what << ": the change should matter";
  };
  const Model<3> base = buildModel(rng.perturbed(elbow3Parameters()));
  ASSERT_TRUE(base.closed_form);
  {
    Model<3> m = base;
    m.body_inertia[1](0, 1) = m.body_inertia[1](1, 0) = 0.02;  // product of inertia Ixy
    expectFallback(m, "non-diagonal inertia");
  }
  {
    Model<3> m = base;
    m.body_inertia[2](0, 2) = m.body_inertia[2](2, 0) = -0.03;  // Ixz couples q1 with q2, q3
    expectFallback(m, "non-diagonal inertia (Ixz)");
  }
  {
    Model<3> m = base;
    m.body_com[2].y() = 0.05;  // COM off the link axis
    expectFallback(m, "COM off the link axis");
  }
  {
    Model<3> m = base;
    m.joint_origin[2].z() = 0.04;  // elbow offset along the joint axis
    expectFallback(m, "elbow offset");
  }
  {
    auto p = planar2Parameters();
    Model<2> m = buildModel(p);
    m.body_com[1].y() = 0.05;
    m.closed_form = hasClosedForm(m);
    EXPECT_FALSE(m.closed_form);
    const Vec<2> q(0.3, 1.0), qd(0.5, -0.7);
    ArmTerms<2> t, ref;
    computeArmTerms(m, q, qd, t);
    computeArmTermsGeneric(m, q, qd, ref);
    EXPECT_TRUE(t.M == ref.M && t.coriolis == ref.coriolis && t.x == ref.x);
  }
}

TEST(ArmTermsFallback, BuiltInArmsHaveTheClosedFormStructure) {
  EXPECT_TRUE(elbow3Model().closed_form);
  EXPECT_TRUE(planar2Model().closed_form);
  auto p = elbow3Parameters();
  p.payload = 1.5;  // folded into body 3: COM stays on the axis, inertia diagonal
  EXPECT_TRUE(buildModel(p).closed_form);
  auto p2 = planar2Parameters();
  p2.payload = 0.7;
  EXPECT_TRUE(buildModel(p2).closed_form);
}

// forwardDynamicsFast and integrate (closed forms, structured solve) against forwardDynamics and
// integrateGeneric (CRBA + RNEA + Cholesky), friction on. q̈ is compared relative to
// max(|q̈|, |M⁻¹| |τ − bias − F|) (the solve's natural size), the states after one step to 1e-12
// relative; the plant tolerance is cond(M)-limited, so it is 1e-11 for q̈.
template <int N>
void fastPlantMatchesGeneric(const ArmParameters<N>& defaults, std::uint64_t salt) {
  StateSampler rng(salt);
  Worst qdd_err, q_err, qd_err;
  for (int k = 0; k < kModels; ++k) {
    ArmParameters<N> p = k == 0 ? defaults : rng.perturbed(defaults);
    p.viscous = rng.uniformVec<N>(0.0, 0.5);
    p.coulomb = rng.uniformVec<N>(0.0, 0.3);
    const Model<N> m = buildModel(p);
    ASSERT_TRUE(m.closed_form);
    for (int s = 0; s < kStatesPerModel / 5; ++s) {
      const Vec<N> q = rng.angles<N>(p), qd = rng.rates<N>(), tau = rng.torques<N>();
      const std::string w = stateText<N>(q, qd);
      const Vec<N> a = forwardDynamicsFast(m, q, qd, tau);
      const Vec<N> b = forwardDynamics(m, q, qd, tau);
      const Mat<N> M = massMatrix(m, q);
      const Vec<N> rhs = tau - bias(m, q, qd) - frictionTorque(p, qd);
      const double scale = M.inverse().norm() * rhs.norm();
      qdd_err.update(relErr(a, b, scale), w);
      // The same acceleration from the arm terms of the state (simulate()'s path).
      ArmTerms<N> terms;
      computeArmTerms(m, q, qd, terms);
      qdd_err.update(relErr(accelerationFromTerms(m, terms, qd, tau), b, scale), w + " (terms)");
      for (Integrator integrator :
           {Integrator::euler, Integrator::semi_implicit, Integrator::rk4}) {
        PlantState<N> s1{q, qd, 0.0}, s2{q, qd, 0.0};
        const double dt = 1e-3;
        integrate(m, s1, tau, dt, integrator);
        integrateGeneric(m, s2, tau, dt, integrator);
        q_err.update(relErr(s1.q, s2.q, 1.0), w + " " + std::string(toString(integrator)));
        qd_err.update(relErr(s1.qd, s2.qd, std::max(1.0, scale * dt)),
                      w + " " + std::string(toString(integrator)));
        EXPECT_EQ(s1.t, s2.t);
      }
    }
  }
  EXPECT_LE(qdd_err.value, 1e-11) << "qdd at " << qdd_err.where;
  EXPECT_LE(q_err.value, kRelTol) << "q after one step at " << q_err.where;
  EXPECT_LE(qd_err.value, kRelTol) << "qd after one step at " << qd_err.where;
}

TEST(FastPlant, Elbow3MatchesGeneric) { fastPlantMatchesGeneric(elbow3Parameters(), 107); }
TEST(FastPlant, Planar2MatchesGeneric) { fastPlantMatchesGeneric(planar2Parameters(), 108); }

// A trajectory of 2000 steps stays on the generic one (the difference only grows with chaos).
TEST(FastPlant, Elbow3TrajectoryFollowsGeneric) {
  auto p = elbow3Parameters();
  p.gravity = Vec3(1.5, -2.0, -9.0);
  const Model<3> m = buildModel(p);
  for (Integrator integrator : {Integrator::euler, Integrator::rk4}) {
    PlantState<3> a{Vec<3>(0.3, -0.2, -1.0), Vec<3>(0.5, 0.0, -0.3), 0.0}, b = a;
    for (int k = 0; k < 2000; ++k) {
      const Vec<3> tau(0.5 * std::sin(0.01 * k), 1.0, -0.2);
      integrate(m, a, tau, 1e-3, integrator);
      integrateGeneric(m, b, tau, 1e-3, integrator);
    }
    EXPECT_LE((a.q - b.q).norm(), 1e-10) << toString(integrator);
    EXPECT_LE((a.qd - b.qd).norm(), 1e-9) << toString(integrator);
  }
}

}  // namespace
}  // namespace impnav
