#include "impnav/geometry/broad_phase.hpp"

#include <algorithm>
#include <cmath>

#include "impnav/geometry/distance.hpp"

namespace impnav::geometry {

Bound boundOf(const Shape& s) {
  Bound b;
  switch (kindOf(s)) {
    case ShapeKind::sphere: {
      const auto& v = std::get<Sphere>(s);
      b.center = v.center;
      b.radius = v.radius;
      break;
    }
    case ShapeKind::box: {
      const auto& v = std::get<Box>(s);
      b.center = v.center;
      b.radius = 0.5 * v.size.norm();
      // the capsule along the longest edge, radius the half diagonal of the cross-section
      int k = 0;
      for (int i = 1; i < 3; ++i)
        if (v.size[i] > v.size[k]) k = i;
      b.half = (0.5 * v.size[k]) * v.rotation.col(k);
      // sqrt of the sum of squares, not std::hypot (no overflow at these sizes, and several
      // times cheaper: obstacles' bounds are made at every step)
      const double u = v.size[(k + 1) % 3], w = v.size[(k + 2) % 3];
      b.core_radius = 0.5 * std::sqrt(u * u + w * w);
      b.segment = true;
      b.box = true;
      b.axes = v.rotation;
      b.half_size = 0.5 * v.size;
      break;
    }
    case ShapeKind::capsule: {
      const auto& v = std::get<Capsule>(s);
      b.center = 0.5 * (v.a + v.b);
      b.radius = 0.5 * (v.b - v.a).norm() + v.radius;
      b.half = 0.5 * (v.b - v.a);
      b.core_radius = v.radius;
      b.segment = true;
      break;
    }
    case ShapeKind::cylinder: {
      const auto& v = std::get<Cylinder>(s);
      b.center = v.center;
      b.radius = std::sqrt(v.radius * v.radius + 0.25 * v.height * v.height);
      b.half = (0.5 * v.height) * v.axis;
      b.core_radius = v.radius;
      b.segment = true;
      break;
    }
    case ShapeKind::halfspace: {
      const auto& v = std::get<HalfSpace>(s);
      b.center = v.point;
      b.normal = v.normal;
      b.half_space = true;
      b.radius = std::numeric_limits<double>::infinity();
      break;
    }
  }
  return b;
}

double capsuleBoundDistance(const Bound& a, const Bound& b) {
  if (a.half_space && b.half_space) return -std::numeric_limits<double>::infinity();
  // A capsule against a plane: its deepest segment end, less its radius (a sphere's bound is its
  // own capsule, half = 0).
  auto againstPlane = [](const Bound& c, const Bound& h) {
    const double r = c.segment ? c.core_radius : c.radius;
    const double reach = c.segment ? std::abs(h.normal.dot(c.half)) : 0.0;
    return h.normal.dot(c.center - h.center) - reach - r;
  };
  if (b.half_space) return againstPlane(a, b);
  if (a.half_space) return againstPlane(b, a);
  const double ra = a.segment ? a.core_radius : a.radius;
  const double rb = b.segment ? b.core_radius : b.radius;
  if (!b.segment) {  // segment a against the point b.center
    const double den = a.half.squaredNorm();
    const double t = den > 0.0 ? std::clamp((b.center - a.center).dot(a.half) / den, -1.0, 1.0) : 0.0;
    return (a.center + t * a.half - b.center).norm() - ra - rb;
  }
  if (!a.segment) {
    const double den = b.half.squaredNorm();
    const double t = den > 0.0 ? std::clamp((a.center - b.center).dot(b.half) / den, -1.0, 1.0) : 0.0;
    return (b.center + t * b.half - a.center).norm() - ra - rb;
  }
  const Vec3 p0 = a.center - a.half, p1 = a.center + a.half;
  const Vec3 q0 = b.center - b.half, q1 = b.center + b.half;
  double s = 0.0, t = 0.0;
  closestSegmentSegment(p0, p1, q0, q1, s, t);
  return ((p0 + s * (p1 - p0)) - (q0 + t * (q1 - q0))).norm() - ra - rb;
}

Bound boundOf(const LinkShape& s) {
  return std::visit([](const auto& v) { return boundOf(Shape(v)); }, s);
}

std::size_t candidatePairs(std::span<const Bound> links, std::span<const Bound> obstacles,
                           double range, std::span<CandidatePair> out) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (std::size_t j = 0; j < obstacles.size(); ++j) {
      if (!mayBeWithin(links[i], obstacles[j], range)) continue;
      if (n < out.size()) out[n] = {static_cast<int>(i), static_cast<int>(j)};
      ++n;
    }
  }
  return n;
}

}  // namespace impnav::geometry
