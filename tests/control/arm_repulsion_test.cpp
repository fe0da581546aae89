// armRepulsionTorque (src/control/arm_repulsion.cpp) on the bundled Panda: zero outside the
// range, the field is −m ∇U of the potential U = Ko (R − r)³ / 3 (finite differences of the
// signed distance of the posed shapes), alone it accelerates the pair's distance by exactly f
// (the decoupled form), the damper acts on the approach speed relative to a moving obstacle only,
// self-collision pairs (which are excluded, and why), the clearances, and no allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_rnea.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "support/alloc_counter.hpp"
#include "support/chain_states.hpp"

namespace impnav {
namespace {

using geometry::MovingShape;

using testsupport::pandaReady;

// Kinematics and the factored mass matrix at q, as chainImpedanceTorque leaves them.
void kinematicsAt(const Chain& arm, ChainData& kin, const ChainVec& q) {
  chainKinematics(arm, kin, q);
  chainMassMatrix(arm, kin);
  kin.llt.compute(kin.M);
}

// The Panda with one collision shape only (the forearm capsule of link5, or the one named).
Chain pandaWithOneShape(const char* link, int which = 0) {
  Chain arm = loadBundledArm("panda");
  std::vector<ChainShape> keep;
  for (const ChainShape& s : arm.shapes)
    if (s.link == link) keep.push_back(s);
  arm.shapes = {keep.at(static_cast<std::size_t>(which))};
  return arm;
}

// The Panda with one collision shape (pandaWithOneShape) at the ready posture, with its
// repulsion model for one obstacle and the kinematics and factored M there (kinematicsAt).
struct OneShapePanda {
  Chain arm;
  ChainVec q = pandaReady();
  ArmRepulsionModel model;
  ArmRepulsionData d;
  ChainData kin;
  explicit OneShapePanda(const char* link)
      : arm(pandaWithOneShape(link)),
        model(makeArmRepulsionModel(arm, 1)),
        d(makeArmRepulsionData(arm, model)),
        kin(makeChainData(arm)) {
    kinematicsAt(arm, kin, q);
  }
};

// Signed distance of shape i of `arm` posed at q to an obstacle.
double distanceAt(const Chain& arm, const ChainVec& q, int i, const geometry::Shape& obstacle) {
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, q);
  const ChainShape& s = arm.shapes[static_cast<std::size_t>(i)];
  return geometry::signedDistance(geometry::posed(linkShapeOf(s), bodyPose(kin, s.body)), obstacle)
      .distance;
}

// A sphere of radius rad at distance `gap` from the posed shape i, outward along dir.
MovingShape sphereNear(const Chain& arm, const ChainVec& q, int i, const Vec3& dir, double gap,
                       double rad = 0.04) {
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, q);
  const ChainShape& s = arm.shapes[static_cast<std::size_t>(i)];
  const geometry::Shape posed = geometry::posed(linkShapeOf(s), bodyPose(kin, s.body));
  // march from the shape's centre along dir until the sphere is at `gap`
  const Vec3 c = bodyPose(kin, s.body).apply(s.origin);
  double lo = 0.0, hi = 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double r =
        geometry::signedDistance(posed, geometry::Sphere{c + mid * dir, rad}).distance;
    (r < gap ? lo : hi) = mid;
  }
  return {geometry::Sphere{c + hi * dir, rad}, Vec3::Zero()};
}

// Obstacle k of a mixed set, of kind k % 5 about the point c: a sphere (r = 5 cm, moving at
// 0.1 m/s along x), a box, a capsule, a cylinder, or (kind 4) the floor z = floor_z.
MovingShape obstacleOfKind(int k, const Vec3& c, double floor_z) {
  switch (k % 5) {
    case 0: return {geometry::Sphere{c, 0.05}, Vec3(0.1, 0, 0)};
    case 1: return {geometry::Box{c, Vec3(0.1, 0.2, 0.05), Mat3::Identity()}, Vec3::Zero()};
    case 2: return {geometry::Capsule{c, c + Vec3(0, 0.2, 0), 0.03}, Vec3::Zero()};
    case 3: return {geometry::Cylinder{c, Vec3::UnitZ(), 0.2, 0.04}, Vec3::Zero()};
    default: return {geometry::HalfSpace{Vec3(0, 0, floor_z), Vec3::UnitZ()}, Vec3::Zero()};
  }
}

ArmRepulsionParams obstaclesOnly(double gain, double range, double damping) {
  ArmRepulsionParams p;
  p.obstacles = {true, gain, range, damping};
  p.self.enabled = false;
  return p;
}

TEST(ArmRepulsion, ZeroOutsideTheRangeAndAtItsEdge) {
  const Chain arm = loadBundledArm("panda");
  const ChainVec q = pandaReady();
  // below the hand (it points down at this posture: every other shape is farther)
  const int hand = static_cast<int>(arm.shapes.size()) - 1;
  std::vector<MovingShape> obs{sphereNear(arm, q, hand, -Vec3::UnitZ(), 0.06)};
  ArmRepulsionModel model = makeArmRepulsionModel(arm, 4);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  kinematicsAt(arm, kin, q);
  const ArmRepulsionParams p = obstaclesOnly(5000.0, 0.05, 20.0);
  // every shape farther than R: nothing, whatever the joint rates
  const double r_all = [&] {
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Constant(7, 0.3), obs, 0.0);
    armClearance(model, d, obs, 0.0);
    return d.clearance;
  }();
  ASSERT_GT(r_all, 0.05);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Constant(7, 0.3), obs, 0.0);
  EXPECT_EQ(d.contact_count, 0u);
  EXPECT_EQ(d.tau.norm(), 0.0);
  EXPECT_FALSE(d.clearance_exact);
  EXPECT_EQ(d.clearance, 0.05);  // the lower bound R
  // closer than R: a torque
  obs[0] = sphereNear(arm, q, hand, -Vec3::UnitZ(), 0.03);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.0);
  EXPECT_GT(d.contact_count, 0u);
  EXPECT_GT(d.tau.norm(), 0.0);
  EXPECT_TRUE(d.clearance_exact);
  EXPECT_NEAR(d.clearance, 0.03, 1e-6);
  EXPECT_EQ(d.closest_shape, hand);
  EXPECT_EQ(closestLink(arm, d), "panda_hand");
  ArmRepulsionData all = d;  // every pair exactly (a new posing: nothing kept): the same answer
  poseArm(arm, model, all, kin);
  armClearance(model, all, obs, 0.0);
  EXPECT_EQ(all.exact_stamp + 1, all.pose_stamp);
  EXPECT_EQ(all.clearance, d.clearance);
  EXPECT_EQ(all.closest_shape, d.closest_shape);
  // the force at the edge of the range is zero with zero slope: f(R − h) = Ko h²
  obs[0] = sphereNear(arm, q, hand, -Vec3::UnitZ(), 0.05 - 1e-4);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.0);
  ASSERT_EQ(d.contact_count, 1u);
  EXPECT_NEAR(d.contacts[0].force, 5000.0 * 1e-8, 1e-9);
}

TEST(ArmRepulsion, FieldIsMinusMassTimesTheGradientOfThePotential) {
  // One shape, so that one pair acts; several postures and directions.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double Ko = 3000.0, R = 0.08;
  for (const char* link : {"panda_link3", "panda_link5", "panda_hand"}) {
    const Chain arm = pandaWithOneShape(link);
    ArmRepulsionModel model = makeArmRepulsionModel(arm, 1);
    ArmRepulsionData d = makeArmRepulsionData(arm, model);
    ChainData kin = makeChainData(arm);
    for (int s = 0; s < 4; ++s) {
      ChainVec q = pandaReady();
      for (int i = 0; i < 7; ++i) q[i] += 0.3 * u(rng);
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      const std::vector<MovingShape> obs{sphereNear(arm, q, 0, dir, 0.01 + 0.05 * (u(rng) + 1) / 2)};
      kinematicsAt(arm, kin, q);
      armRepulsionTorque(arm, model, obstaclesOnly(Ko, R, 0.0), d, kin, ChainVec::Zero(7), obs, 0.0);
      ASSERT_EQ(d.contact_count, 1u) << link;
      const double m = d.contacts[0].mass;
      const double r0 = d.contacts[0].distance;
      EXPECT_NEAR(r0, distanceAt(arm, q, 0, obs[0].shape), 1e-12);
      EXPECT_NEAR(d.contacts[0].force, Ko * (R - r0) * (R - r0), 1e-9);
      // −∇U by central differences, U = Ko (R − r)³ / 3
      const double h = 1e-6;
      for (int j = 0; j < 7; ++j) {
        ChainVec qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        const double up = std::pow(R - distanceAt(arm, qp, 0, obs[0].shape), 3) * Ko / 3.0;
        const double um = std::pow(R - distanceAt(arm, qm, 0, obs[0].shape), 3) * Ko / 3.0;
        const double grad = (up - um) / (2 * h);
        EXPECT_NEAR(d.tau[j] / m, -grad, 1e-5 * (1.0 + std::abs(grad))) << link << " joint " << j;
      }
      // sign and decoupling: the torque alone accelerates the distance by f (r̈ = gᵀ M⁻¹ τ)
      ChainVec delta = d.tau;
      kin.llt.solveInPlace(delta);
      const double hh = 1e-6;
      const double rdd = (distanceAt(arm, q + hh * delta, 0, obs[0].shape) -
                          distanceAt(arm, q - hh * delta, 0, obs[0].shape)) / (2 * hh);
      EXPECT_GT(rdd, 0.0);
      EXPECT_NEAR(rdd, d.contacts[0].force, 1e-4 * d.contacts[0].force) << link;
    }
  }
}

TEST(ArmRepulsion, DampingActsOnTheApproachSpeedRelativeToAMovingObstacle) {
  OneShapePanda fixture("panda_link5");
  auto& [arm, q, model, d, kin] = fixture;
  const double Ko = 2000.0, R = 0.06, Bo = 15.0;
  std::vector<MovingShape> obs{sphereNear(arm, q, 0, Vec3(0.3, 1.0, 0.2).normalized(), 0.03)};
  const ArmRepulsionParams p = obstaclesOnly(Ko, R, Bo);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.0);
  ASSERT_EQ(d.contact_count, 1u);
  const ChainVec tau_static = d.tau;
  const Vec3 n = d.contacts[0].normal;  // link toward obstacle
  const double m = d.contacts[0].mass;
  const double field = Ko * (R - 0.03) * (R - 0.03);
  EXPECT_NEAR(d.contacts[0].force, field, 1e-6);
  // The obstacle approaches at 0.2 m/s along −n: damping Bo · 0.2 on top. It is evaluated at
  // t = 0.1 s: the sphere is then where it was, so place it 0.02 m back.
  obs[0].velocity = -0.2 * n;
  obs[0].shape = geometry::translated(obs[0].shape, 0.02 * n);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.1);
  ASSERT_EQ(d.contact_count, 1u);
  EXPECT_NEAR(d.contacts[0].distance, 0.03, 1e-9);
  EXPECT_NEAR(d.contacts[0].force, field + Bo * 0.2, 1e-6);
  EXPECT_LT((d.tau - tau_static * (field + Bo * 0.2) / field).norm(), 1e-9 * d.tau.norm());
  // moving away: no damping (the arm is never braked when leaving)
  obs[0].velocity = 0.2 * n;
  obs[0].shape = geometry::translated(obs[0].shape, -0.04 * n);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.1);
  EXPECT_NEAR(d.contacts[0].force, field, 1e-6);
  // the link itself moving toward a static obstacle: the approach speed is −gᵀ q̇
  obs[0] = sphereNear(arm, q, 0, Vec3(0.3, 1.0, 0.2).normalized(), 0.03);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.0);
  const ChainVec g = d.tau / (m * field);
  const ChainVec qd = -0.5 * g / g.squaredNorm() * 0.1;  // ṙ = gᵀ q̇ = −0.05 m/s
  armRepulsionTorque(arm, model, p, d, kin, qd, obs, 0.0);
  EXPECT_NEAR(d.contacts[0].force, field + Bo * 0.05, 1e-6);
  armRepulsionTorque(arm, model, p, d, kin, ChainVec(-qd), obs, 0.0);
  EXPECT_NEAR(d.contacts[0].force, field, 1e-6);
}

// The faded mass (fade_singular): 1/a at and above ε, a/ε² below — continuous at ε, 0 at 0,
// increasing below ε; the damped mass is largest (1/λmax²) exactly where a → 0.
TEST(ArmRepulsion, FadedMassIsContinuousAtTheThresholdAndVanishesWhereThePointCannotMove) {
  const double eps = 1e-3, lmax2 = 1e-3;
  EXPECT_DOUBLE_EQ(fadedDirectionMass(2e-3, eps), 500.0);
  EXPECT_NEAR(fadedDirectionMass(eps * (1.0 - 1e-12), eps), fadedDirectionMass(eps, eps), 1e-6);
  EXPECT_EQ(fadedDirectionMass(0.0, eps), 0.0);
  EXPECT_NEAR(fadedDirectionMass(1e-5, eps), 10.0, 1e-12);
  for (double a = 1e-6; 1.5 * a < eps; a *= 1.5)
    EXPECT_LT(fadedDirectionMass(a, eps), fadedDirectionMass(1.5 * a, eps));
  EXPECT_NEAR(dampedDirectionMass(1e-9, eps, lmax2), 1.0 / lmax2, 1e-3);
  // On the arm: a sphere beside the Panda's shoulder ball (link2, which joints 1 and 2 only turn
  // about its centre): a = gᵀ M⁻¹ g, from the point Jacobian and M directly, is below ε; the
  // contact's mass is a/ε² with the option and 1/(a + λ²) without, and τ = g m f either way.
  OneShapePanda fixture("panda_link2");
  auto& [arm, q, model, d, kin] = fixture;
  const std::vector<MovingShape> obs{sphereNear(arm, q, 0, Vec3(1.0, 0.2, 0.1).normalized(), 0.02)};
  ArmRepulsionParams p = obstaclesOnly(3000.0, 0.05, 10.0);
  for (bool fade : {false, true}) {
    p.fade_singular = fade;
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.0);
    ASSERT_EQ(d.contact_count, 1u);
    const ArmContact& c = d.contacts[0];
    ChainJacobian J = ChainJacobian::Zero(3, 7);
    chainPointJacobian(arm, kin, arm.shapes[0].body, c.point, J);
    const ChainVec g = -(J.transpose() * c.normal);
    const double a = g.dot(kin.llt.solve(g));
    EXPECT_LT(a, p.singular_threshold) << "the shoulder's point must be nearly immovable";
    const double m = fade ? a / (p.singular_threshold * p.singular_threshold)
                          : dampedDirectionMass(a, p.singular_threshold, p.max_damping2);
    EXPECT_NEAR(c.mass, m, 1e-9 * m);
    EXPECT_LT((d.tau - g * (m * c.force)).norm(), 1e-9 * std::max(1.0, d.tau.norm()));
    std::printf("shoulder pair: a = %.3g 1/kg, mass %.3g kg (%s)\n", a, c.mass,
                fade ? "faded" : "damped");
  }
}

TEST(ArmRepulsion, InsideAnObstacleTheFieldSaturatesAndStillSeparates) {
  OneShapePanda fixture("panda_link5");
  auto& [arm, q, model, d, kin] = fixture;
  const std::vector<MovingShape> obs{sphereNear(arm, q, 0, Vec3::UnitY(), -0.01)};
  armRepulsionTorque(arm, model, obstaclesOnly(1000.0, 0.05, 0.0), d, kin, ChainVec::Zero(7), obs,
                     0.0);
  ASSERT_EQ(d.contact_count, 1u);
  EXPECT_NEAR(d.contacts[0].distance, -0.01, 1e-9);
  EXPECT_NEAR(d.contacts[0].force, 1000.0 * 0.05 * 0.05, 1e-9);
  ChainVec delta = d.tau;
  kin.llt.solveInPlace(delta);
  const double h = 1e-6;
  EXPECT_GT(distanceAt(arm, q + h * delta, 0, obs[0].shape),
            distanceAt(arm, q - h * delta, 0, obs[0].shape));
}

TEST(ArmRepulsion, PandaSelfPairsExcludeSameAdjacentAndTouchingBodies) {
  const Chain arm = loadBundledArm("panda");
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 0);
  const int n = static_cast<int>(arm.shapes.size());
  ASSERT_EQ(n, 12);
  std::size_t kept = 0, touching = 0;
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, ChainVec::Zero(7));
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const SelfPairExclusion why = selfPairExclusion(arm, a, b);
      const int ba = arm.shapes[static_cast<std::size_t>(a)].body;
      const int bb = arm.shapes[static_cast<std::size_t>(b)].body;
      const double r = geometry::signedDistance(
                           geometry::posed(model.shapes[static_cast<std::size_t>(a)], bodyPose(kin, ba)),
                           geometry::posed(model.shapes[static_cast<std::size_t>(b)], bodyPose(kin, bb)))
                           .distance;
      const bool listed = std::any_of(model.self_pairs.begin(), model.self_pairs.end(),
                                      [&](const ShapePair& p) { return p.a == a && p.b == b; });
      EXPECT_EQ(listed, why == SelfPairExclusion::none);
      if (ba == bb) EXPECT_EQ(why, SelfPairExclusion::same_body);
      else if (std::abs(ba - bb) == 1) EXPECT_EQ(why, SelfPairExclusion::adjacent_bodies);
      else EXPECT_EQ(why == SelfPairExclusion::touching_at_reference, r <= 0.0);
      kept += listed;
      touching += why == SelfPairExclusion::touching_at_reference;
      std::printf("self pair %-13s %-13s (bodies %d %d): %-32s r(q=0) = %.4f\n",
                  arm.shapes[static_cast<std::size_t>(a)].link.c_str(),
                  arm.shapes[static_cast<std::size_t>(b)].link.c_str(), ba, bb, toString(why), r);
    }
  EXPECT_EQ(kept, model.self_pairs.size());
  EXPECT_GT(kept, 20u);  // most non-adjacent pairs do take part
  EXPECT_GT(touching, 0u);  // and some touch at q = 0 (outside the Panda's limits of joints 4, 6)
  // a home posture where a listed pair touches removes it
  ChainVec folded = ChainVec::Zero(7);
  folded[3] = -3.0;  // elbow folded: the hand comes down to the upper arm
  folded[5] = 3.7;
  const std::vector<ChainVec> ref{folded};
  const ArmRepulsionModel with_home = makeArmRepulsionModel(arm, 0, ref);
  EXPECT_LE(with_home.self_pairs.size(), model.self_pairs.size());
}

TEST(ArmRepulsion, SelfCollisionPushesTwoLinksApart) {
  // The hand folded toward link 1 / link 2: a self pair within range, the torque separates it.
  const Chain arm = loadBundledArm("panda");
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 0);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  ArmRepulsionParams p;
  p.obstacles.enabled = false;
  p.self = {true, 2000.0, 0.06, 0.0};
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int tested = 0;
  for (int s = 0; s < 400 && tested < 5; ++s) {
    ChainVec q(7);
    for (int i = 0; i < 7; ++i) {
      const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
      q[i] = j.q_min + (j.q_max - j.q_min) * u(rng);
    }
    kinematicsAt(arm, kin, q);
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), {}, 0.0);
    if (d.contact_count != 1 || d.contacts[0].distance <= 0.0) continue;
    ++tested;
    EXPECT_TRUE(d.contacts[0].self);
    EXPECT_TRUE(d.self_clearance_exact);
    EXPECT_EQ(d.self_clearance, d.contacts[0].distance);
    const ArmContact c = d.contacts[0];
    auto pairDistance = [&](const ChainVec& qq) {
      ChainData k2 = makeChainData(arm);
      chainKinematics(arm, k2, qq);
      const auto ia = static_cast<std::size_t>(c.shape), ib = static_cast<std::size_t>(c.other);
      return geometry::signedDistance(
                 geometry::posed(model.shapes[ia], bodyPose(k2, model.body[ia])),
                 geometry::posed(model.shapes[ib], bodyPose(k2, model.body[ib])))
          .distance;
    };
    ChainVec delta = d.tau;
    kin.llt.solveInPlace(delta);
    const double h = 1e-6;
    const double rdd = (pairDistance(q + h * delta) - pairDistance(q - h * delta)) / (2 * h);
    EXPECT_NEAR(rdd, c.force, 1e-4 * c.force);
    // and the torque is m f times the distance's gradient
    for (int j = 0; j < 7; ++j) {
      ChainVec qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const double grad = (pairDistance(qp) - pairDistance(qm)) / (2 * h);
      EXPECT_NEAR(d.tau[j], c.mass * c.force * grad, 1e-5 * (1.0 + std::abs(d.tau[j])));
    }
  }
  EXPECT_EQ(tested, 5) << "found too few postures with one self pair in range";
}

// armClearance prunes pairs by their bounding spheres: at random postures among obstacles of
// every kind (near and far, some penetrating), its answer is the minimum over every pair computed
// one by one, obstacles and self pairs.
TEST(ArmRepulsion, ClearanceIsTheMinimumOverEveryPair) {
  const Chain arm = loadBundledArm("panda");
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 6);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int kept_obstacles = 0, kept_self = 0;
  for (int trial = 0; trial < 40; ++trial) {
    ChainVec q(7);
    for (int i = 0; i < 7; ++i) {
      const ChainJoint& j = arm.joints[i];
      q[i] = 0.5 * (j.q_min + j.q_max) + 0.5 * u(rng) * (j.q_max - j.q_min);
    }
    kinematicsAt(arm, kin, q);
    std::vector<MovingShape> obs;
    for (int k = 0; k < 6; ++k) {
      const Vec3 c(0.5 * u(rng), 0.5 * u(rng), 0.5 + 0.4 * u(rng));
      const double floor_z = k % 5 == 4 ? -0.3 + 0.2 * u(rng) : 0.0;
      obs.push_back(obstacleOfKind(k, c, floor_z));
    }
    poseArm(arm, model, d, kin);
    armClearance(model, d, obs, 0.2);
    double best = std::numeric_limits<double>::infinity(), self = best;
    int shape = -1;
    for (std::size_t i = 0; i < d.posed.size(); ++i)
      for (const MovingShape& o : obs) {
        const double r = geometry::signedDistance(d.posed[i], geometry::shapeAt(o, 0.2)).distance;
        if (r < best) {
          best = r;
          shape = static_cast<int>(i);
        }
      }
    for (const ShapePair& sp : model.self_pairs)
      self = std::min(self, geometry::signedDistance(d.posed[static_cast<std::size_t>(sp.a)],
                                                     d.posed[static_cast<std::size_t>(sp.b)]).distance);
    EXPECT_EQ(d.clearance, best) << trial;
    EXPECT_EQ(d.closest_shape, shape) << trial;
    EXPECT_EQ(d.self_clearance, self) << trial;
    // After armRepulsionTorque at the same posture and time (R = 0.5 m in even trials, 1 mm in
    // odd ones, so that some find their minimum within R and keep it, others do not): the same
    // answers.
    const double range = trial % 2 == 0 ? 0.5 : 0.001;
    ArmRepulsionParams p;
    p.obstacles = {true, 3000.0, range, 10.0};
    p.self = {true, 3000.0, range, 10.0};
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.2);
    kept_obstacles += d.clearance_exact ? 1 : 0;
    kept_self += d.self_clearance_exact ? 1 : 0;
    armClearance(model, d, obs, 0.2);
    EXPECT_EQ(d.clearance, best) << trial;
    EXPECT_EQ(d.closest_shape, shape) << trial;
    EXPECT_EQ(d.self_clearance, self) << trial;
  }
  // both cases occurred
  EXPECT_GT(kept_obstacles, 0);
  EXPECT_LT(kept_obstacles, 40);
  EXPECT_GT(kept_self, 0);
  EXPECT_LT(kept_self, 40);
}

// Random postures of an arm with k = 2..4 spheres each sunk 0.5–3 mm into a different moving
// link shape (every pair in range inside, so every depth s = 1), the arm at rest: the plant's
// q̈ under the repulsion torque (chainForwardDynamics with gravity compensated) and each pair's
// r̈ = d/dh r(q + h q̈) by central differences of the posed shapes' signed distance (geometry
// alone, not the controller's g). Returns, over the postures whose A = Gᵀ M⁻¹ G has every
// eigenvalue >= ε (no fading), the largest |r̈_i − f_i| / f_i, and how many postures it used.
std::pair<double, int> worstPairAccelerationError(const Chain& arm, PairCoupling coupling,
                                                  std::uint64_t seed, int wanted) {
  const std::size_t no = 4;
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, no);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm), fd = makeChainData(arm);
  ArmRepulsionParams p = obstaclesOnly(3000.0, 0.02, 10.0);
  p.coupling = coupling;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = arm.dof;
  double worst = 0.0;
  int used = 0;
  for (int trial = 0; trial < 4000 && used < wanted; ++trial) {
    ChainVec q(n);
    for (int i = 0; i < n; ++i) {
      const ChainJoint& j = arm.joints[static_cast<std::size_t>(i)];
      q[i] = j.q_min + (j.q_max - j.q_min) * u(rng);
    }
    const int k = 2 + static_cast<int>(u(rng) * 3.0);
    std::vector<int> shapes;
    for (int tries = 0; static_cast<int>(shapes.size()) < k && tries < 100; ++tries) {
      const int i = static_cast<int>(u(rng) * static_cast<double>(arm.shapes.size()));
      if (arm.shapes[static_cast<std::size_t>(i)].body < 2) continue;  // the base, link 1 barely move
      if (std::find(shapes.begin(), shapes.end(), i) == shapes.end()) shapes.push_back(i);
    }
    std::vector<MovingShape> obs;
    for (int i : shapes) {
      const Vec3 dir = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5).normalized();
      obs.push_back(sphereNear(arm, q, i, dir, -0.0005 - 0.0025 * u(rng), 0.03));
    }
    kinematicsAt(arm, kin, q);
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(n), obs, 0.0);
    const std::size_t count = d.contact_count;
    if (count < 2 || count > 4) continue;
    bool inside = true;
    for (std::size_t c = 0; c < count; ++c) inside = inside && d.contacts[c].distance <= 0.0;
    if (!inside) continue;
    Eigen::MatrixXd A(count, count);
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t j = 0; j < count; ++j)
        A(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            d.Y.col(static_cast<Eigen::Index>(i)).dot(d.Y.col(static_cast<Eigen::Index>(j)));
    if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues().minCoeff() <
        p.singular_threshold)
      continue;
    ++used;
    chainKinematics(arm, fd, q);
    chainBias(arm, fd, ChainVec::Zero(n));
    const ChainVec tau = d.tau + fd.bias;
    chainForwardDynamics(arm, fd, q, ChainVec::Zero(n), tau);
    const ChainVec qdd = fd.qdd;
    for (std::size_t c = 0; c < count; ++c) {
      const ArmContact& ct = d.contacts[c];
      const geometry::Shape ob = obs[static_cast<std::size_t>(ct.other)].shape;
      const double h = 1e-6;
      const double rdd = (distanceAt(arm, q + h * qdd, ct.shape, ob) -
                          distanceAt(arm, q - h * qdd, ct.shape, ob)) / (2 * h);
      worst = std::max(worst, std::abs(rdd - ct.force) / ct.force);
    }
  }
  return {worst, used};
}

// Several pairs at once: the stacked law makes every pair's distance accelerate by exactly its
// f (at depth 1, where A_s = Gᵀ M⁻¹ G); the summed law, each pair decoupled for itself, does not.
TEST(ArmRepulsion, StackedPairsAccelerateEveryDistanceByItsForce) {
  for (const char* name : {"panda", "ur5e"}) {
    SCOPED_TRACE(name);
    const Chain arm = loadBundledArm(name);
    const auto [stacked, used] = worstPairAccelerationError(arm, PairCoupling::stacked, 5, 20);
    const auto [summed, used_summed] = worstPairAccelerationError(arm, PairCoupling::summed, 5, 20);
    std::printf("%s: %d postures with 2-4 pairs inside: largest |r̈ - f| / f stacked %.2e, "
                "summed %.2f\n", name, used, stacked, summed);
    EXPECT_EQ(used, 20);
    EXPECT_EQ(used_summed, 20);
    EXPECT_LT(stacked, 1e-4);
    EXPECT_GT(summed, 0.1);
  }
}

// One pair in range (inside, touching, within R, at different directions): the stacked law is
// the summed one, to the bit.
TEST(ArmRepulsion, StackedIsTheSummedLawForOnePair) {
  OneShapePanda s("panda_link5");
  const Vec3 dirs[] = {Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3(0.3, 0.5, 0.8).normalized()};
  int tested = 0;
  for (const Vec3& dir : dirs)
    for (double gap : {-0.004, 0.0, 0.01, 0.04}) {
      const std::vector<MovingShape> obs = {sphereNear(s.arm, s.q, 0, dir, gap)};
      ArmRepulsionParams p = obstaclesOnly(3000.0, 0.05, 10.0);
      armRepulsionTorque(s.arm, s.model, p, s.d, s.kin, ChainVec::Constant(7, -0.3), obs, 0.0);
      const ChainVec summed = s.d.tau;
      ASSERT_EQ(s.d.contact_count, 1u);
      p.coupling = PairCoupling::stacked;
      armRepulsionTorque(s.arm, s.model, p, s.d, s.kin, ChainVec::Constant(7, -0.3), obs, 0.0);
      for (int i = 0; i < 7; ++i) EXPECT_EQ(s.d.tau[i], summed[i]);
      tested += summed.norm() > 0.0;
    }
  EXPECT_EQ(tested, 16);
}

// A pair entering the range at r = R (its field 0 there, the arm at rest) while others are in
// range: the stacked torque just inside equals the torque just outside (the pair is decoupled at
// depth 0), and the jump shrinks in proportion to the step, as for a Lipschitz field. The
// entering pair is coupled to the others (gᵢᵀ M⁻¹ gⱼ ≠ 0), so that this is not the summed
// law's continuity.
TEST(ArmRepulsion, StackedTorqueIsContinuousAsAPairEntersTheRange) {
  const Chain arm = loadBundledArm("panda");
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 2);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  const ChainVec q = pandaReady();
  kinematicsAt(arm, kin, q);
  ArmRepulsionParams p = obstaclesOnly(3000.0, 0.05, 10.0);
  p.coupling = PairCoupling::stacked;
  int link5 = -1, link7 = -1;
  for (std::size_t i = 0; i < arm.shapes.size(); ++i) {
    if (link5 < 0 && arm.shapes[i].link == "panda_link5") link5 = static_cast<int>(i);
    if (link7 < 0 && arm.shapes[i].link == "panda_link7") link7 = static_cast<int>(i);
  }
  ASSERT_GE(link5, 0);
  ASSERT_GE(link7, 0);
  // the first pair deep in range; the second sphere moved along its direction across r = R
  const MovingShape first = sphereNear(arm, q, link5, Vec3::UnitY(), 0.005, 0.03);
  auto torqueWithSecondAt = [&](double gap) {
    const std::vector<MovingShape> obs = {first, sphereNear(arm, q, link7, -Vec3::UnitY(), gap, 0.03)};
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Zero(7), obs, 0.0);
    return std::pair<ChainVec, std::size_t>{d.tau, d.contact_count};
  };
  // the entering pair (link7's shape and the second sphere) and its largest coupling
  torqueWithSecondAt(0.05 - 1e-3);
  double cosine = 0.0;
  for (std::size_t c = 0; c < d.contact_count; ++c)
    if (d.contacts[c].shape == link7 && d.contacts[c].other == 1)
      for (std::size_t j = 0; j < d.contact_count; ++j)
        if (j != c) {
          const auto ci = static_cast<Eigen::Index>(c), cj = static_cast<Eigen::Index>(j);
          const double cij = d.Y.col(ci).dot(d.Y.col(cj)) / (d.Y.col(ci).norm() * d.Y.col(cj).norm());
          if (std::abs(cij) > std::abs(cosine)) cosine = cij;
        }
  std::printf("%zu pairs in range; the entering pair's largest coupling gᵢᵀ M⁻¹ gⱼ / √(aᵢ aⱼ) = "
              "%.3f\n", d.contact_count, cosine);
  EXPECT_GT(std::abs(cosine), 0.1);
  double last = std::numeric_limits<double>::infinity();
  for (double h : {1e-3, 1e-4, 1e-5, 1e-6}) {
    const auto [in, nin] = torqueWithSecondAt(0.05 - h);
    const auto [out, nout] = torqueWithSecondAt(0.05 + h);
    ASSERT_EQ(nin, nout + 1) << "one pair enters";
    ASSERT_GE(nout, 1u);
    const double jump = (in - out).norm();
    std::printf("second pair at R -/+ %.0e m: |torque jump| %.3e N m (torque %.3f N m)\n", h,
                jump, out.norm());
    EXPECT_LT(jump, last);
    EXPECT_LT(jump, 1e3 * h * (1.0 + out.norm()));
    last = jump;
  }
}

// Static obstacles' bounds are made once and kept while the obstacle is the same (poseObstacles):
// one workspace over steps whose static obstacles move, change kind or trade places (and some
// stay) gives what a fresh workspace gives at each step, bit for bit.
TEST(ArmRepulsion, KeptBoundsOfStaticObstaclesFollowTheirChanges) {
  const Chain arm = loadBundledArm("panda");
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 6);
  ArmRepulsionData kept = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  const ChainVec q = pandaReady();
  kinematicsAt(arm, kin, q);
  ArmRepulsionParams p;
  p.obstacles = {true, 5000.0, 0.3, 10.0};
  p.self = {true, 5000.0, 0.05, 10.0};
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<MovingShape> obs;
  for (int k = 0; k < 6; ++k)
    obs.push_back(obstacleOfKind(k, kin.p[static_cast<std::size_t>(k)] + Vec3(0.1, 0.0, 0.0), 0.0));
  int changed = 0;
  for (int step = 0; step < 60; ++step) {
    if (step > 0) {
      const auto k = static_cast<std::size_t>(step % 6);
      switch (step % 4) {
        case 0: break;  // all stay
        case 1:         // one moves a little
          obs[k].shape = geometry::translated(obs[k].shape, Vec3(0.01 * u(rng), 0.01 * u(rng), 0.0));
          ++changed;
          break;
        case 2:  // one becomes another kind
          obs[k] = obstacleOfKind(step, kin.p[k % 7] + Vec3(0.05 * u(rng), 0.1, 0.0), 0.0);
          ++changed;
          break;
        default:  // two trade places
          std::swap(obs[k], obs[(k + 1) % 6]);
          ++changed;
      }
      for (MovingShape& o : obs) o.velocity.setZero();
    }
    armRepulsionTorque(arm, model, p, kept, kin, ChainVec::Constant(7, 0.2), obs, 0.0);
    ArmRepulsionData fresh = makeArmRepulsionData(arm, model);
    armRepulsionTorque(arm, model, p, fresh, kin, ChainVec::Constant(7, 0.2), obs, 0.0);
    ASSERT_EQ(kept.contact_count, fresh.contact_count) << step;
    for (int i = 0; i < 7; ++i) EXPECT_EQ(kept.tau[i], fresh.tau[i]) << step;
    EXPECT_EQ(kept.clearance, fresh.clearance) << step;
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const geometry::Bound& a = kept.obstacle_bounds[k];
      const geometry::Bound b = geometry::boundOf(obs[k].shape);
      EXPECT_EQ(a.center, b.center) << step << " " << k;
      EXPECT_EQ(a.radius, b.radius) << step << " " << k;
      EXPECT_EQ(a.half, b.half) << step << " " << k;
      EXPECT_EQ(a.box, b.box) << step << " " << k;
      EXPECT_EQ(a.half_space, b.half_space) << step << " " << k;
    }
  }
  EXPECT_GT(changed, 30);
}

TEST(ArmRepulsion, AllocatesNothing) {
  const Chain arm = loadBundledArm("panda");
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, 12);
  ArmRepulsionData d = makeArmRepulsionData(arm, model);
  ChainData kin = makeChainData(arm);
  const ChainVec q = pandaReady();
  kinematicsAt(arm, kin, q);
  std::vector<MovingShape> obs;
  for (int k = 0; k < 12; ++k) {
    const Vec3 c = kin.p[static_cast<std::size_t>(k % 7)] + Vec3(0.05, 0.1, 0.0) * (k % 3);
    obs.push_back(obstacleOfKind(k, c, 0.05));
  }
  ArmRepulsionParams p;
  p.obstacles = {true, 5000.0, 0.1, 10.0};
  p.self = {true, 5000.0, 0.05, 10.0};
  armRepulsionTorque(arm, model, p, d, kin, ChainVec::Constant(7, 0.2), obs, 0.3);
  ASSERT_GT(d.contact_count, 3u);
  {
    testsupport::AllocationCounter counter;
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Constant(7, 0.2), obs, 0.4);
    armClearance(model, d, obs, 0.4);
    EXPECT_EQ(counter.stop(), 0u);
  }
  // the stacked law over the same pairs, and over more than kMaxStackedPairs of them (a wider
  // range: the deepest stacked, the rest summed)
  p.coupling = PairCoupling::stacked;
  for (double range : {0.1, 0.4}) {
    p.obstacles.range = p.self.range = range;
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Constant(7, 0.2), obs, 0.3);
    if (range > 0.2) {
      ASSERT_GT(d.contact_count, static_cast<std::size_t>(kMaxStackedPairs));
    }
    testsupport::AllocationCounter counter;
    armRepulsionTorque(arm, model, p, d, kin, ChainVec::Constant(7, 0.2), obs, 0.4);
    EXPECT_EQ(counter.stop(), 0u) << "range " << range << ", " << d.contact_count << " pairs";
    EXPECT_TRUE(d.tau.allFinite());
  }
}

}  // namespace
}  // namespace impnav
