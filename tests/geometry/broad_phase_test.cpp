// The broad phase never skips a pair within range: against brute force (signedDistance of every
// pair) on seeded random scenes of link shapes posed by random transforms and obstacles of every
// kind, half-spaces included.
#include <gtest/gtest.h>

#include <vector>

#include "geometry/fcl_oracle.hpp"
#include "impnav/geometry/broad_phase.hpp"
#include "impnav/geometry/distance.hpp"
#include "support/alloc_counter.hpp"
#include "support/random_states.hpp"

namespace impnav::geometry {
namespace {

using testsupport::ShapeSampler;

LinkShape randomLinkShape(ShapeSampler& rnd) {
  const int k = static_cast<int>(rnd.uniform(0.0, 4.0)) % 4;
  const Shape s = rnd.shape(static_cast<ShapeKind>(k), 0.1);
  return std::visit(
      [](const auto& v) -> LinkShape {
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, HalfSpace>) return Sphere{};
        else return v;
      },
      s);
}

TEST(BroadPhase, BoundIsALowerBoundOfTheDistance) {
  ShapeSampler rnd(impnav::testsupport::testSeed());
  for (int k = 0; k < 20000; ++k) {
    const Shape a = rnd.shape(static_cast<ShapeKind>(k % 4));
    const Shape b = rnd.shape(static_cast<ShapeKind>((k / 4) % 5));
    const double d = signedDistance(a, b).distance;
    EXPECT_LE(boundDistance(boundOf(a), boundOf(b)), d + 1e-12) << "#" << k;
    EXPECT_LE(capsuleBoundDistance(boundOf(a), boundOf(b)), d + 1e-12) << "#" << k;
    EXPECT_LE(capsuleBoundDistance(boundOf(b), boundOf(a)), d + 1e-12) << "#" << k;
    // the slab test of a box against the other's bounding capsule (penetrating pairs included)
    if (kindOf(b) == ShapeKind::box && kindOf(a) != ShapeKind::halfspace) {
      EXPECT_LE(slabBoundDistance(boundOf(a), boundOf(b)), d + 1e-12) << "#" << k;
    }
    if (kindOf(a) == ShapeKind::box && kindOf(b) != ShapeKind::halfspace) {
      EXPECT_LE(slabBoundDistance(boundOf(b), boundOf(a)), d + 1e-12) << "#" << k;
    }
  }
}

// A ball over the middle of a plate's face: the plate's bounding capsule (its long axis, as thick
// as the plate is wide) reaches the ball, its slabs do not; the slab test skips the pair, and
// is exact here (the gap over the face).
TEST(BroadPhase, SlabTestSkipsABallOverAPlateThatTheCapsuleKeeps) {
  const Bound plate = boundOf(Shape(Box{Vec3::Zero(), Vec3(0.2, 0.2, 0.02), Mat3::Identity()}));
  const Bound ball = boundOf(Shape(Sphere{Vec3(0.03, -0.02, 0.06), 0.01}));
  EXPECT_TRUE(plate.box);
  EXPECT_LT(capsuleBoundDistance(ball, plate), 0.0);
  EXPECT_NEAR(slabBoundDistance(ball, plate), 0.04, 1e-15);
  EXPECT_FALSE(mayBeWithin(ball, plate, 0.039));
  EXPECT_FALSE(mayBeWithin(plate, ball, 0.039));
  EXPECT_TRUE(mayBeWithin(ball, plate, 0.041));
  // a capsule lying over the face, parallel to it: its whole segment projects onto the face
  const Bound bar = boundOf(Shape(Capsule{Vec3(-0.05, 0.0, 0.05), Vec3(0.05, 0.03, 0.05), 0.01}));
  EXPECT_NEAR(slabBoundDistance(bar, plate), 0.03, 1e-15);
  EXPECT_FALSE(mayBeWithin(bar, plate, 0.029));
}

// The bounding capsule of a capsule is the capsule: its bound distance to a sphere or another
// capsule is their exact distance (closed forms, distance.cpp), so the capsule test skips every
// such pair beyond range.
TEST(BroadPhase, CapsuleBoundOfACapsuleIsExact) {
  ShapeSampler rnd(impnav::testsupport::testSeed() + 2);
  for (int k = 0; k < 5000; ++k) {
    const Shape a = rnd.shape(ShapeKind::capsule);
    const Shape b = rnd.shape(k % 2 == 0 ? ShapeKind::capsule : ShapeKind::sphere);
    const double d = signedDistance(a, b).distance;
    EXPECT_NEAR(capsuleBoundDistance(boundOf(a), boundOf(b)), d, 1e-12) << "#" << k;
  }
}

TEST(BroadPhase, NeverSkipsAPairWithinRange) {
  ShapeSampler rnd(impnav::testsupport::testSeed() + 1);
  constexpr int kLinks = 10, kObstacles = 100;
  std::size_t skipped = 0, total = 0;
  for (int scene = 0; scene < 50; ++scene) {
    const double range = rnd.uniform(0.0, 0.2);
    std::vector<LinkShape> links;
    std::vector<Bound> local, world_bounds;
    std::vector<Shape> link_world;
    for (int i = 0; i < kLinks; ++i) {
      links.push_back(randomLinkShape(rnd));
      local.push_back(boundOf(links.back()));
      const RigidTransform x{rnd.rotation(), rnd.point(0.5)};
      link_world.push_back(posed(links.back(), x));
      world_bounds.push_back(moved(local.back(), x));
    }
    std::vector<Shape> obstacles;
    std::vector<Bound> ob;
    for (int j = 0; j < kObstacles; ++j) {
      const auto kind = static_cast<ShapeKind>(j % 5);
      obstacles.push_back(rnd.shape(kind, 1.0));
      ob.push_back(boundOf(obstacles.back()));
    }
    std::vector<CandidatePair> out(kLinks * kObstacles);
    const std::size_t n = candidatePairs(world_bounds, ob, range, out);
    ASSERT_LE(n, out.size());
    std::vector<char> listed(kLinks * kObstacles, 0);
    for (std::size_t q = 0; q < n; ++q) listed[out[q].link * kObstacles + out[q].obstacle] = 1;
    for (int i = 0; i < kLinks; ++i) {
      for (int j = 0; j < kObstacles; ++j) {
        ++total;
        const double d = signedDistance(link_world[i], obstacles[j]).distance;
        if (!listed[i * kObstacles + j]) {
          ++skipped;
          EXPECT_GT(d, range) << "scene " << scene << " link " << i << " obstacle " << j;
        }
      }
    }
    // The moved bound equals the bound of the posed shape (same centre, same radius).
    for (int i = 0; i < kLinks; ++i) {
      const Bound direct = boundOf(link_world[i]);
      EXPECT_LE((direct.center - world_bounds[i].center).norm(), 1e-12);
      EXPECT_NEAR(direct.radius, world_bounds[i].radius, 1e-12);
      EXPECT_LE((direct.half - world_bounds[i].half).norm(), 1e-12);
      EXPECT_NEAR(direct.core_radius, world_bounds[i].core_radius, 1e-12);
      EXPECT_EQ(direct.box, world_bounds[i].box);
      EXPECT_LE((direct.axes - world_bounds[i].axes).norm(), 1e-12);
      EXPECT_LE((direct.half_size - world_bounds[i].half_size).norm(), 1e-15);
    }
  }
  // The broad phase does skip: most random pairs are far apart.
  EXPECT_GT(skipped, total / 2);
}

// capsulesMayBeWithin decides some pairs by their centres' distance instead of the capsule
// test's segment–segment distance: on random pairs (close enough that most reach the capsule
// stage, many of them through the centres) its answer is the capsule test's.
TEST(BroadPhase, CentresShortcutGivesTheCapsuleTestsAnswer) {
  ShapeSampler rnd(impnav::testsupport::testSeed() + 2);
  int shortcut = 0, staged = 0;
  for (int k = 0; k < 40000; ++k) {
    const Shape sa = rnd.shape(static_cast<ShapeKind>(k % 4), 0.15);
    const Shape sb = rnd.shape(static_cast<ShapeKind>((k / 4) % 4), 0.15);
    const Bound a = boundOf(sa), b = boundOf(sb);
    const double range = rnd.uniform(0.0, 0.1);
    if (!spheresMayBeWithin(a, b, range)) continue;
    // the stages without the shortcut
    bool expected = true;
    if (b.box || a.box)
      expected = (b.box ? slabBoundDistance(a, b) : slabBoundDistance(b, a)) <= range + kBoundSlack;
    const bool slabs_pass = expected;
    if (expected && (a.segment || b.segment))
      expected = capsuleBoundDistance(a, b) <= range + kBoundSlack;
    EXPECT_EQ(capsulesMayBeWithin(a, b, range), expected) << "#" << k;
    const double reach = range + (a.segment ? a.core_radius : a.radius) +
                         (b.segment ? b.core_radius : b.radius);
    if (slabs_pass && (a.segment || b.segment)) {
      ++staged;
      if ((a.center - b.center).norm() <= reach) ++shortcut;
    }
  }
  EXPECT_GT(shortcut, staged / 5) << shortcut << " of " << staged;
  EXPECT_LT(shortcut, staged) << shortcut << " of " << staged;
}

TEST(BroadPhase, ReportsHowManyPairsWhenTheBufferIsShortAndAllocatesNothing) {
  std::vector<Bound> links(3), obstacles(4);  // all at the origin, radius 0: all within range
  std::vector<CandidatePair> out(5);
  std::size_t n = 0;
  EXPECT_EQ(impnav::testsupport::countAllocations([&] { n = candidatePairs(links, obstacles, 0.1, out); }),
            0u);
  EXPECT_EQ(n, 12u);
  EXPECT_EQ(out[4].link, 1);
  EXPECT_EQ(out[4].obstacle, 0);
}

TEST(BroadPhase, HalfSpaceBoundIsExact) {
  const Bound plane = boundOf(Shape(HalfSpace{Vec3(0, 0, 0.1), Vec3::UnitZ()}));
  const Bound ball = boundOf(Shape(Sphere{Vec3(0.3, 0.2, 0.5), 0.1}));
  EXPECT_NEAR(boundDistance(ball, plane), 0.3, 1e-15);
  EXPECT_TRUE(mayBeWithin(ball, plane, 0.3 + 1e-12));
  EXPECT_FALSE(mayBeWithin(ball, plane, 0.299));
  EXPECT_FALSE(mayBeWithin(plane, ball, 0.299));
}

}  // namespace
}  // namespace impnav::geometry
