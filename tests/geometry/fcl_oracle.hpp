// Test support for tests/geometry: FCL (the independent oracle), random shapes, and the exact
// signed-distance functions of each shape written from their textbook formulas (for "is this
// witness point on the surface?"). Free of GoogleTest.
#pragma once

#include <fcl/fcl.h>

#include <cmath>
#include <memory>
#include <random>

#include "impnav/geometry/shapes.hpp"
#include "impnav_fcl/arm_checker.hpp"

namespace impnav::geometry::testsupport {

// ---- exact signed distance of a point to one shape (negative inside) ----

inline double pointSdf(const Shape& s, const Vec3& p) {
  switch (kindOf(s)) {
    case ShapeKind::sphere: {
      const auto& v = std::get<Sphere>(s);
      return (p - v.center).norm() - v.radius;
    }
    case ShapeKind::box: {  // Quilez' box SDF
      const auto& v = std::get<Box>(s);
      const Vec3 q = (v.rotation.transpose() * (p - v.center)).cwiseAbs() - 0.5 * v.size;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case ShapeKind::capsule: {
      const auto& v = std::get<Capsule>(s);
      const Vec3 ab = v.b - v.a;
      const double t = std::clamp((p - v.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      return (p - (v.a + t * ab)).norm() - v.radius;
    }
    case ShapeKind::cylinder: {
      const auto& v = std::get<Cylinder>(s);
      const Vec3 rel = p - v.center;
      const double z = rel.dot(v.axis);
      const double r = (rel - z * v.axis).norm();
      const double dx = r - v.radius, dy = std::abs(z) - 0.5 * v.height;
      return std::min(std::max(dx, dy), 0.0) + std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    }
    case ShapeKind::halfspace: {
      const auto& v = std::get<HalfSpace>(s);
      return v.normal.dot(p - v.point);
    }
  }
  return 0.0;
}

// Support value h(n) = max over the shape of n · x (a half-space: +inf unless n = −normal...;
// not used for half-spaces).
inline double supportValue(const Shape& s, const Vec3& n) {
  switch (kindOf(s)) {
    case ShapeKind::sphere: {
      const auto& v = std::get<Sphere>(s);
      return n.dot(v.center) + v.radius * n.norm();
    }
    case ShapeKind::box: {
      const auto& v = std::get<Box>(s);
      return n.dot(v.center) + 0.5 * (v.rotation.transpose() * n).cwiseAbs().dot(v.size);
    }
    case ShapeKind::capsule: {
      const auto& v = std::get<Capsule>(s);
      return std::max(n.dot(v.a), n.dot(v.b)) + v.radius * n.norm();
    }
    case ShapeKind::cylinder: {
      const auto& v = std::get<Cylinder>(s);
      const double axial = n.dot(v.axis);
      return n.dot(v.center) + 0.5 * v.height * std::abs(axial) +
             v.radius * (n - axial * v.axis).norm();
    }
    case ShapeKind::halfspace: break;
  }
  return std::numeric_limits<double>::infinity();
}

// ---- FCL ----

// The shapes for FCL: the one conversion of the project (fcl_check/impnav_fcl/arm_checker.hpp).
using fclcheck::FclObject;
using fclcheck::rotationTakingZTo;
using fclcheck::toFcl;

struct FclDistance {
  double distance = 0.0;
  Vec3 point_a = Vec3::Zero(), point_b = Vec3::Zero();
};

inline FclDistance fclDistance(const Shape& a, const Shape& b, bool signed_distance,
                               double tolerance = 1e-6) {
  const FclObject fa = toFcl(a), fb = toFcl(b);
  fcl::CollisionObjectd oa(fa.geometry, fa.pose), ob(fb.geometry, fb.pose);
  fcl::DistanceRequestd req;
  req.enable_nearest_points = true;
  req.enable_signed_distance = signed_distance;
  req.distance_tolerance = tolerance;
  fcl::DistanceResultd res;
  fcl::distance(&oa, &ob, req, res);
  return {res.min_distance, res.nearest_points[0], res.nearest_points[1]};
}

inline bool fclCollide(const Shape& a, const Shape& b) {
  const FclObject fa = toFcl(a, false), fb = toFcl(b, false);
  fcl::CollisionObjectd oa(fa.geometry, fa.pose), ob(fb.geometry, fb.pose);
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  fcl::collide(&oa, &ob, req, res);
  return res.isCollision();
}

// ---- random shapes ----

class ShapeSampler {
 public:
  explicit ShapeSampler(std::uint64_t seed) : rng_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Vec3 point(double half) { return {uniform(-half, half), uniform(-half, half), uniform(-half, half)}; }
  Vec3 unit() {
    Vec3 v;
    do {
      v = point(1.0);
    } while (v.squaredNorm() > 1.0 || v.squaredNorm() < 1e-6);
    return v.normalized();
  }
  Mat3 rotation() {
    Eigen::Quaterniond q(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    if (q.norm() < 1e-3) q = Eigen::Quaterniond::Identity();
    return q.normalized().toRotationMatrix();
  }
  double size() { return uniform(0.02, 0.3); }

  // A shape of the kind, centred within `half` of the origin.
  Shape shape(ShapeKind kind, double half = 0.25) {
    switch (kind) {
      case ShapeKind::sphere: return Sphere{point(half), 0.5 * size()};
      case ShapeKind::box: return Box{point(half), Vec3(size(), size(), size()), rotation()};
      case ShapeKind::capsule: {
        const Vec3 c = point(half), d = 0.5 * size() * unit();
        return Capsule{c - d, c + d, 0.3 * size()};
      }
      case ShapeKind::cylinder: return Cylinder{point(half), unit(), size(), 0.5 * size()};
      case ShapeKind::halfspace: return HalfSpace{point(0.5 * half), unit()};
    }
    return Sphere{};
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace impnav::geometry::testsupport
