// Shapes: posing a link shape, moving obstacles, and the checks of degenerate shapes.
#include <gtest/gtest.h>

#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/geometry/shapes.hpp"

namespace impnav::geometry {
namespace {

RigidTransform someTransform() {
  RigidTransform x;
  x.rotation = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  x.translation = Vec3(0.1, -0.2, 0.3);
  return x;
}

TEST(Shapes, PosedMovesEveryPointOfTheShape) {
  const RigidTransform x = someTransform();
  const Capsule c{Vec3(0, 0, -0.1), Vec3(0, 0, 0.1), 0.05};
  const Shape sc = posed(LinkShape(c), x);
  const auto& w = std::get<Capsule>(sc);
  EXPECT_TRUE(w.a.isApprox(x.rotation * c.a + x.translation, 1e-15));
  EXPECT_TRUE(w.b.isApprox(x.rotation * c.b + x.translation, 1e-15));
  EXPECT_EQ(w.radius, 0.05);
  const Box b{Vec3(0.1, 0, 0), Vec3(0.1, 0.2, 0.3), Mat3::Identity()};
  const Shape sb = posed(LinkShape(b), x);
  const auto& wb = std::get<Box>(sb);
  EXPECT_TRUE(wb.rotation.isApprox(x.rotation, 1e-15));
  EXPECT_TRUE(wb.center.isApprox(x.apply(b.center), 1e-15));
  const Cylinder y{Vec3::Zero(), Vec3::UnitX(), 0.2, 0.03};
  const Shape sy = posed(LinkShape(y), x);
  const auto& wy = std::get<Cylinder>(sy);
  EXPECT_TRUE(wy.axis.isApprox(x.rotation.col(0), 1e-15));
  // A distance is invariant under moving both shapes rigidly.
  const Shape s = Sphere{Vec3(0.3, 0.1, 0.0), 0.02};
  const double d0 = signedDistance(Shape(b), s).distance;
  const double d1 = signedDistance(transformed(Shape(b), x), transformed(s, x)).distance;
  EXPECT_NEAR(d0, d1, 1e-14);
}

TEST(Shapes, MovingObstacleIsTranslatedByVelocityTimesTime) {
  // A sphere crossing at 0.5 m/s toward a capsule along x: the gap closes at 0.5 m/s.
  const MovingShape o{Sphere{Vec3(1.0, 0, 0), 0.1}, Vec3(-0.5, 0, 0)};
  const Shape link = Capsule{Vec3(0, 0, -0.2), Vec3(0, 0, 0.2), 0.05};
  for (double t : {0.0, 0.4, 1.0, 1.7}) {
    const Shape s = shapeAt(o, t);
    EXPECT_TRUE(std::get<Sphere>(s).center.isApprox(Vec3(1.0 - 0.5 * t, 0, 0), 1e-15));
    EXPECT_NEAR(signedDistance(link, s).distance, 1.0 - 0.5 * t - 0.15, 1e-14) << t;
  }
  // Every kind moves: a plane rising at 0.1 m/s under a sphere.
  const MovingShape floor{HalfSpace{Vec3::Zero(), Vec3::UnitZ()}, Vec3(0, 0, 0.1)};
  const Shape ball = Sphere{Vec3(0, 0, 0.5), 0.1};
  EXPECT_NEAR(signedDistance(ball, shapeAt(floor, 2.0)).distance, 0.2, 1e-15);
  const MovingShape box{Box{Vec3(0, 0, 0), Vec3(0.2, 0.2, 0.2), Mat3::Identity()}, Vec3(0, 1, 0)};
  const Shape box_t = shapeAt(box, 0.5);
  EXPECT_TRUE(std::get<Box>(box_t).center.isApprox(Vec3(0, 0.5, 0), 1e-15));
  const MovingShape cap{Capsule{Vec3(0, 0, 0), Vec3(1, 0, 0), 0.1}, Vec3(0, 0, 2)};
  const Shape cap_t = shapeAt(cap, 0.25);
  EXPECT_TRUE(std::get<Capsule>(cap_t).b.isApprox(Vec3(1, 0, 0.5), 1e-15));
}

void expectError(const Shape& s, const std::string& text) {
  try {
    validate(s, "obstacle 3");
    ADD_FAILURE() << "no error for " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("obstacle 3: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(Shapes, ValidateRejectsDegenerateShapesNamingTheReason) {
  expectError(Sphere{Vec3::Zero(), 0.0}, "radius must be > 0");
  expectError(Box{Vec3::Zero(), Vec3(0.1, 0.0, 0.1), Mat3::Identity()}, "size must be > 0");
  expectError(Box{Vec3::Zero(), Vec3(0.1, 0.1, 0.1), 2.0 * Mat3::Identity()},
              "orientation must be a rotation");
  expectError(Capsule{Vec3(1, 1, 1), Vec3(1, 1, 1), 0.1}, "zero-length capsule");
  expectError(Cylinder{Vec3::Zero(), Vec3(0, 0, 2), 0.1, 0.1}, "axis must be a unit vector");
  expectError(Cylinder{Vec3::Zero(), Vec3::UnitZ(), 0.0, 0.1}, "height must be > 0");
  expectError(HalfSpace{Vec3::Zero(), Vec3::Zero()}, "normal must be a unit vector");
  expectError(Sphere{Vec3(NAN, 0, 0), 0.1}, "center must be finite");
  EXPECT_NO_THROW(validate(Shape(Cylinder{Vec3::Zero(), Vec3::UnitY(), 0.1, 0.1}), "ok"));
  EXPECT_STREQ(shapeName(ShapeKind::halfspace), "plane");
}

}  // namespace
}  // namespace impnav::geometry
