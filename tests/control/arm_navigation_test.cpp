// The shape functions of the whole-arm trap escape (src/control/arm_navigation.cpp) against their
// definitions, on random shapes of every kind and random points:
//   surfacePoint: the point is on the surface (its own distance 0), x − p = d · outward when x is
//     outside, |outward| = 1, and moving x along outward by ε changes d by ε (finite difference);
//   segmentBlocked: true exactly when some point of the segment is inside or on the shape (dense
//     sampling, away from grazing cases);
//   blockingObstacle: the blocking obstacle nearest to a, −1 when none blocks;
//   the navigation tangent Vs/|Vs| on a shape's surface point is perpendicular to its outward
//     normal (it goes round the shape, neither into it nor away);
//   bodySweepFree: false exactly when some translate of the body's shapes along the way meets an
//     obstacle (dense sampling, away from grazing cases), on robots/elbow3.urdf's forearm.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <vector>

#include "impnav/control/arm_navigation.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "support/alloc_counter.hpp"

namespace impnav {
namespace {

using geometry::Shape;

struct Rng {
  std::mt19937 g;
  explicit Rng(unsigned seed) : g(seed) {}
  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(g); }
  Vec3 vec(double r) { return Vec3(uni(-r, r), uni(-r, r), uni(-r, r)); }
  Vec3 unit() {
    Vec3 v;
    do v = vec(1.0);
    while (v.norm() < 0.1 || v.norm() > 1.0);
    return v.normalized();
  }
  Mat3 rotation() { return Eigen::Quaterniond(Eigen::Vector4d(vec(1.0).x(), vec(1.0).y(), vec(1.0).z(), uni(-1, 1)).normalized()).toRotationMatrix(); }
};

Shape randomShape(Rng& r, int kind) {
  switch (kind) {
    case 0: return geometry::Sphere{r.vec(0.3), r.uni(0.05, 0.2)};
    case 1: return geometry::Box{r.vec(0.3), Vec3(r.uni(0.05, 0.4), r.uni(0.05, 0.4), r.uni(0.05, 0.4)), r.rotation()};
    case 2: {
      const Vec3 c = r.vec(0.3), d = r.unit() * r.uni(0.05, 0.3);
      return geometry::Capsule{c - d, c + d, r.uni(0.02, 0.1)};
    }
    case 3: return geometry::Cylinder{r.vec(0.3), r.unit(), r.uni(0.05, 0.4), r.uni(0.03, 0.15)};
    default: return geometry::HalfSpace{r.vec(0.3), r.unit()};
  }
}

double distanceOf(const Shape& s, const Vec3& x) {
  return geometry::signedDistance(geometry::Sphere{x, 0.0}, s).distance;
}

TEST(ArmNavigation, SurfacePointIsTheClosestSurfacePointWithTheOutwardNormal) {
  Rng r(1);
  for (int kind = 0; kind < 5; ++kind) {
    for (int trial = 0; trial < 800; ++trial) {
      const Shape s = randomShape(r, kind);
      const Vec3 x = r.vec(0.8);
      const SurfacePoint sp = surfacePoint(s, x);
      const double tol = kind == 3 ? 1e-8 : 1e-10;  // cylinders: GJK's convergence
      EXPECT_NEAR(sp.distance, distanceOf(s, x), tol);
      EXPECT_NEAR(sp.outward.norm(), 1.0, 1e-12);
      EXPECT_NEAR(distanceOf(s, sp.point), 0.0, 10 * tol) << "kind " << kind;
      if (sp.distance > 1e-3) {
        EXPECT_LT((x - sp.point - sp.distance * sp.outward).norm(), 10 * tol) << "kind " << kind;
        // finite difference along the outward normal: d grows at rate 1
        const double e = 1e-5;
        EXPECT_NEAR((distanceOf(s, x + e * sp.outward) - distanceOf(s, x - e * sp.outward)) / (2 * e),
                    1.0, 1e-4)
            << "kind " << kind;
      } else if (sp.distance < -1e-3) {
        // inside: outward is the shortest way out, the distance rises along it
        const double e = 1e-5;
        EXPECT_GT(distanceOf(s, x + e * sp.outward), sp.distance) << "kind " << kind;
      }
    }
  }
}

TEST(ArmNavigation, ASegmentIsBlockedExactlyWhenOneOfItsPointsIsInside) {
  Rng r(2);
  int blocked = 0, clear = 0;
  for (int kind = 0; kind < 5; ++kind) {
    for (int trial = 0; trial < 800; ++trial) {
      const Shape s = randomShape(r, kind);
      const Vec3 a = r.vec(0.8), b = r.vec(0.8);
      // the definition: the smallest distance of the segment's points (dense samples)
      double least = 1e9;
      for (int k = 0; k <= 2000; ++k) least = std::min(least, distanceOf(s, a + (b - a) * (k / 2000.0)));
      const double step = (b - a).norm() / 2000.0;
      if (std::abs(least) < step + 1e-6) continue;  // grazing: the samples cannot tell
      EXPECT_EQ(segmentBlocked(s, a, b), least < 0.0) << "kind " << kind << " least " << least;
      (least < 0.0 ? blocked : clear)++;
    }
  }
  EXPECT_GT(blocked, 200);
  EXPECT_GT(clear, 200);
}

TEST(ArmNavigation, TheBlockingObstacleIsTheOneNearestTheStart) {
  // three boxes on the x axis between a and b, and one off it
  std::vector<Shape> obs = {
      geometry::Box{Vec3(0.6, 0, 0), Vec3(0.1, 0.1, 0.1), Mat3::Identity()},
      geometry::Box{Vec3(0.3, 0, 0), Vec3(0.1, 0.1, 0.1), Mat3::Identity()},
      geometry::Sphere{Vec3(0.3, 0.5, 0), 0.1},
      geometry::Capsule{Vec3(0.8, -0.2, 0), Vec3(0.8, 0.2, 0), 0.02}};
  const Vec3 a(0, 0, 0), b(1, 0, 0);
  EXPECT_EQ(blockingObstacle(obs, a, b), 1);
  EXPECT_EQ(blockingObstacle(obs, b, a), 3);
  EXPECT_EQ(blockingObstacle(obs, Vec3(0, 0.5, 0.5), Vec3(1, 0.5, 0.5)), -1);
  // a plane below the segment does not block it; one it crosses does
  const std::vector<Shape> planes = {geometry::HalfSpace{Vec3(0, 0, -0.1), Vec3::UnitZ()},
                                     geometry::HalfSpace{Vec3(0.5, 0, 0), -Vec3::UnitX()}};
  EXPECT_EQ(blockingObstacle(std::span<const Shape>(planes.data(), 1), a, b), -1);
  EXPECT_EQ(blockingObstacle(planes, a, b), 1);
}

TEST(ArmNavigation, TheTangentGoesRoundTheShape) {
  Rng r(3);
  for (int kind = 0; kind < 5; ++kind) {
    for (int trial = 0; trial < 200; ++trial) {
      const Shape s = randomShape(r, kind);
      const Vec3 x = r.vec(0.8), xd = r.vec(0.8);
      const SurfacePoint sp = surfacePoint(s, x);
      NavigationState<3> st;
      st.axis = navigationAxis<3>(sp.outward, xd - x);
      const Vec3 t = navigationDirection<3>(sp.outward, st);
      EXPECT_NEAR(t.norm(), 1.0, 1e-12);
      EXPECT_NEAR(t.dot(sp.outward), 0.0, 1e-9);
      // and toward the target's side: Vs = V1 × (V2 × V1) ∝ the part of V2 along the surface
      const Vec3 v2 = xd - x;
      const Vec3 along = v2 - sp.outward * sp.outward.dot(v2);
      if (along.norm() > 0.05 * v2.norm()) {
        EXPECT_GT(t.dot(along), 0.0);
      }
    }
  }
}

// The forearm of robots/elbow3.urdf (a capsule of radius 2 cm, 0.28 m) at a random posture, carried
// along a random way d, against a random box: bodySweepFree against 4001 translates.
TEST(ArmNavigation, ABodySweepIsFreeExactlyWhenNoTranslateOfItsShapesMeetsAnObstacle) {
  const Chain chain = loadChainFile(std::filesystem::path(IMPNAV_SOURCE_DIR) / "robots/elbow3.urdf");
  ChainData kin = makeChainData(chain);
  Rng r(41);
  int blocked = 0, free = 0;
  for (int trial = 0; trial < 800; ++trial) {
    ChainVec q(3);
    q << r.uni(-1.0, 1.0), r.uni(-0.4, 1.4), r.uni(-2.0, -0.2);
    chainKinematics(chain, kin, q);
    std::vector<Shape> posed;
    for (const ChainShape& cs : chain.shapes)
      posed.push_back(geometry::posed(linkShapeOf(cs), bodyPose(kin, cs.body)));
    const Vec3 d = r.vec(0.4);
    const std::vector<Shape> obstacles{
        geometry::Box{kin.tool_p + r.vec(0.3), Vec3(r.uni(0.02, 0.2), r.uni(0.02, 0.2), r.uni(0.02, 0.2)),
                      r.rotation()}};
    double dense = 1e9;  // the smallest distance of a translate of the forearm's shapes
    for (std::size_t i = 0; i < chain.shapes.size(); ++i) {
      if (chain.shapes[i].body != 2) continue;
      for (int k = 0; k <= 4000; ++k)
        dense = std::min(dense, geometry::signedDistance(geometry::translated(posed[i], (k / 4000.0) * d),
                                                         obstacles[0]).distance);
    }
    if (std::abs(dense) < 2e-3) continue;  // grazing: the sampling decides
    bool got = false;
    const std::size_t allocations =
        testsupport::countAllocations([&] { got = bodySweepFree(chain, posed, 2, obstacles, d); });
    EXPECT_EQ(allocations, 0u);
    EXPECT_EQ(got, dense > 0.0) << trial << " dense " << dense;
    (dense > 0.0 ? free : blocked) += 1;
  }
  EXPECT_GT(free, 50);
  EXPECT_GT(blocked, 50);
}

}  // namespace
}  // namespace impnav
