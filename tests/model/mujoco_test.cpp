// impnav's dynamics against an independent engine: MuJoCo 2.2 on the same arm, written as MJCF
// from the same ArmParameters (tests/support/mujoco_arm.hpp says how, and why planar2's point
// masses get a 1e-12 kg m^2 inertia floor in MuJoCo).
//
// Norms. For each state, with a = impnav, b = MuJoCo:
//   M:    ||a - b||_F / ||b||_F
//   bias: ||a - b||_2 / max(||b||_2, ||M||_F ||q̇||_2^2, 1e-6): the second term is the natural
//         size of the Coriolis terms, which cancel to exactly zero at the singular poses (planar2
//         at q2 = 0: C q̇ ~ sin q2); there both engines keep a rounding residue ~1e-16 of that
//         size, which is no disagreement about the physics
//   q̈, x, J̇ q̇:  ||a - b||_2 / max(||b||_2, 1e-6)  (the floor, in the quantity's units, only
//         matters where both are exactly zero: q̈ at rest, x at the base)
//   J:    ||a - b||_F / ||b||_F
//   energy: |a - b| / max(|b|, kinetic energy, 1e-6)
// and the test asks the largest over all states to be below 1e-9 (the tolerance; the two
// engines agree to ~1e-14 in practice, rounding amplified by cond(M)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "impnav/model/arm_terms.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"
#include "support/mujoco_arm.hpp"
#include "support/random_states.hpp"

namespace impnav {
namespace {

using testsupport::MujocoArm;
using testsupport::StateSampler;

constexpr double kRelTol = 1e-9;  // the tolerance, relative (norms above)
constexpr double kFloor = 1e-6;   // denominator floor for vectors that may be exactly zero
constexpr int kStates = 1000;     // per configuration (the issue asks for >= 1000)

template <typename A, typename B>
double relErr(const A& a, const B& b, double floor = 0.0) {
  return (a - b).norm() / std::max(b.norm(), floor);
}

struct Worst {
  double value = 0.0;
  std::string where;
  void update(double v, const std::string& w) {
    if (v > value || std::isnan(v)) {  // NaN counts as worst
      value = v;
      where = w;
    }
  }
};

struct Discrepancy {
  Worst M, bias, qdd, x, J, jdot, energy, fast;  // fast: computeArmTerms (closed forms)
};

template <int N>
std::string stateText(const Vec<N>& q, const Vec<N>& qd, const Vec<N>& tau) {
  const Eigen::IOFormat f(17, Eigen::DontAlignCols, ", ", ", ", "", "", "(", ")");
  std::ostringstream s;
  s << "q = " << q.transpose().format(f) << ", qd = " << qd.transpose().format(f)
    << ", tau = " << tau.transpose().format(f);
  return s.str();
}

// Compares impnav (built from `impnav_params`) with MuJoCo (from `mujoco_params`) at `count`
// random states.
template <int N>
void compare(const ArmParameters<N>& impnav_params, const ArmParameters<N>& mujoco_params,
             int count, StateSampler& sampler, Discrepancy& d) {
  const Model<N> model = buildModel(impnav_params);
  MujocoArm<N> mj(mujoco_params);
  ArmTerms<N> terms;
  for (int k = 0; k < count; ++k) {
    const Vec<N> q = sampler.angles<N>(impnav_params);
    const Vec<N> qd = sampler.rates<N>();
    const Vec<N> tau = sampler.torques<N>();
    const std::string where = stateText<N>(q, qd, tau);
    mj.forward(q, qd, tau);
    const Mat<N> M = massMatrix(model, q);
    const Vec<N> b = bias(model, q, qd);
    d.M.update(relErr(M, mj.massMatrix()), where);
    const double coriolis_scale = M.norm() * qd.squaredNorm();
    d.bias.update(relErr(b, mj.bias(), std::max(coriolis_scale, kFloor)), where);
    d.qdd.update(relErr(forwardDynamics(model, q, qd, tau), mj.qdd(), kFloor), where);
    d.x.update(relErr(toolPosition(model, q), mj.toolPosition(), kFloor), where);
    d.J.update(relErr(toolJacobian(model, q), mj.toolJacobian()), where);
    const double kinetic = 0.5 * qd.dot(M * qd);
    d.energy.update(std::abs(totalEnergy(model, q, qd) - mj.totalEnergy()) /
                        std::max({std::abs(mj.totalEnergy()), kinetic, kFloor}),
                    where);
    computeArmTerms(model, q, qd, terms);
    d.fast.update(std::max(relErr(terms.M, mj.massMatrix()),
                           relErr(Vec<N>(terms.coriolis + terms.gravity), mj.bias(),
                                  std::max(coriolis_scale, kFloor))),
                  where);
    d.jdot.update(relErr(toolJdotQd(model, q, qd), mj.toolJdotQd(), kFloor), where);  // last:
    // it overwrites MuJoCo's qacc
  }
}

void expectBelow(const Worst& w, const char* what, const std::string& config) {
  EXPECT_LT(w.value, kRelTol) << config << ": " << what << " differs from MuJoCo by " << w.value
                              << " (relative) at " << w.where << "; " << testsupport::seedText();
  std::printf("[ mujoco   ] %-28s %-8s max rel. discrepancy %.2e\n", config.c_str(), what, w.value);
}

void expectAll(const Discrepancy& d, const std::string& config) {
  expectBelow(d.M, "M", config);
  expectBelow(d.bias, "bias", config);
  expectBelow(d.qdd, "qdd", config);
  expectBelow(d.x, "x", config);
  expectBelow(d.J, "J", config);
  expectBelow(d.jdot, "Jdot_qd", config);
  expectBelow(d.energy, "energy", config);
  expectBelow(d.fast, "armTerms", config);
}

template <int N>
void compareConfig(const ArmParameters<N>& p, const std::string& config, std::uint64_t salt) {
  StateSampler sampler(salt);
  Discrepancy d;
  compare<N>(p, testsupport::mujocoEquivalent(p), kStates, sampler, d);
  expectAll(d, config);
}

TEST(MujocoCrossCheck, Elbow3Default) { compareConfig(elbow3Parameters(), "elbow3", 1); }

TEST(MujocoCrossCheck, Elbow3WithPayload) {
  auto p = elbow3Parameters();
  p.payload = 1.5;
  compareConfig(p, "elbow3 payload 1.5", 2);
}

TEST(MujocoCrossCheck, Elbow3OddGravity) {
  auto p = elbow3Parameters();
  p.gravity = Vec3(3.2, -4.1, -7.7);
  compareConfig(p, "elbow3 gravity (3.2,-4.1,-7.7)", 3);
}

TEST(MujocoCrossCheck, Elbow3NoGravity) {
  auto p = elbow3Parameters();
  p.gravity = Vec3::Zero();
  compareConfig(p, "elbow3 no gravity", 4);
}

TEST(MujocoCrossCheck, Planar2Horizontal) {
  // The spec's machine itself (point masses, zero inertia) against MuJoCo's floored one: the
  // floor's effect (<= 2e-12 kg m^2 per entry of M) stays below the tolerance.
  compareConfig(planar2Parameters(), "planar2", 5);
}

TEST(MujocoCrossCheck, Planar2ExactlyMujocosMachine) {
  // Both engines with the same 1e-12 kg m^2 inertias: no modelling difference at all.
  const auto p = testsupport::mujocoEquivalent(planar2Parameters());
  compareConfig(p, "planar2 floored inertia", 6);
}

TEST(MujocoCrossCheck, Planar2VerticalGravity) {
  auto p = planar2Parameters();
  p.gravity = Vec3(0.0, -9.81, 0.0);
  compareConfig(p, "planar2 gravity (0,-9.81)", 7);
}

TEST(MujocoCrossCheck, Planar2PayloadOddGravity) {
  auto p = planar2Parameters();
  p.payload = 0.7;
  p.gravity = Vec3(2.5, -6.0, 0.0);
  compareConfig(p, "planar2 payload, g (2.5,-6)", 8);
}

TEST(MujocoCrossCheck, RandomParameters) {
  // "A later arm is data": 50 perturbed parameter sets per arm (lengths, masses, COMs, inertias,
  // payload, gravity), 20 states each.
  StateSampler sampler(9);
  Discrepancy d3, d2;
  for (int k = 0; k < 50; ++k) {
    const auto p3 = sampler.perturbed(elbow3Parameters());
    compare<3>(p3, testsupport::mujocoEquivalent(p3), 20, sampler, d3);
    const auto p2 = sampler.perturbed(planar2Parameters());
    compare<2>(p2, testsupport::mujocoEquivalent(p2), 20, sampler, d2);
  }
  expectAll(d3, "elbow3 random parameters");
  expectAll(d2, "planar2 random parameters");
}

TEST(MujocoCrossCheck, SpecReferenceStates) {
  // The spec's printed states through MuJoCo too (so the spec, impnav and MuJoCo agree).
  {
    MujocoArm<3> mj(elbow3Parameters());
    mj.forward(Vec<3>(0.3, -0.7, 1.1), Vec<3>(0.5, -1.2, 2.0), Vec<3>(1, -2, 0.5));
    const Vec<3> b = mj.bias(), qdd = mj.qdd();
    EXPECT_NEAR(b[0], -0.318419164, 5e-10);
    EXPECT_NEAR(b[1], 9.49399360, 5e-9);
    EXPECT_NEAR(b[2], 2.84579687, 5e-9);
    EXPECT_NEAR(qdd[0], 2.43925165, 5e-9);
    EXPECT_NEAR(qdd[1], -27.0736263, 5e-8);
    EXPECT_NEAR(qdd[2], 18.5180911, 5e-8);
    EXPECT_NEAR(mj.massMatrix()(1, 2), 0.185823651, 5e-10);
  }
  {
    auto p = planar2Parameters();
    p.gravity = Vec3(0.0, -9.81, 0.0);
    MujocoArm<2> mj(p);
    mj.forward(Vec<2>(0.3, 1.0), Vec<2>(0.5, -0.7));
    EXPECT_NEAR(mj.bias()[0], 12.8525269, 5e-8);
    EXPECT_NEAR(mj.bias()[1], 1.61236430, 5e-9);
    EXPECT_NEAR(mj.qdd()[0], -33.7254512, 5e-8);
    EXPECT_NEAR(mj.qdd()[1], 42.9898108, 5e-8);
  }
}

TEST(MujocoCrossCheck, WriterRejectsNothingTheSpecAllows) {
  // The MJCF compiles for the defaults and carries the tool site at the spec's tool point.
  MujocoArm<3> mj(elbow3Parameters());
  mj.forward(Vec<3>::Zero(), Vec<3>::Zero());
  EXPECT_NEAR(mj.toolPosition()[0], 0.6, 1e-15);
  EXPECT_NEAR(mj.toolPosition()[2], 0.19, 1e-15);
  EXPECT_EQ(mj.model()->nbody, 4);  // world + 3 links, no payload body without a payload
}

}  // namespace
}  // namespace impnav
