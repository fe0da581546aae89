#include "impnav/geometry/broad_phase.hpp"

#include <cmath>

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
      break;
    }
    case ShapeKind::capsule: {
      const auto& v = std::get<Capsule>(s);
      b.center = 0.5 * (v.a + v.b);
      b.radius = 0.5 * (v.b - v.a).norm() + v.radius;
      break;
    }
    case ShapeKind::cylinder: {
      const auto& v = std::get<Cylinder>(s);
      b.center = v.center;
      b.radius = std::hypot(v.radius, 0.5 * v.height);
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
