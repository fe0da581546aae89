// Internal to src/geometry: GJK and EPA on convex "cores" (a point, a segment, a box, a cylinder)
// for the pairs distance.cpp has no closed form for. A sphere is a point core with margin = its
// radius, a capsule a segment core with margin; margins are added after the core distance, which
// is exact (the Minkowski sum with a ball shifts every boundary point by the radius along the
// normal).
#pragma once

#include "impnav/geometry/distance.hpp"

namespace impnav::geometry::detail {

struct Core {
  enum class Kind { point, segment, box, cylinder };
  Kind kind = Kind::point;
  Vec3 c = Vec3::Zero();        // point; segment end a; box / cylinder centre [m]
  Vec3 d = Vec3::Zero();        // segment end b; cylinder unit axis
  Mat3 rot = Mat3::Identity();  // box rotation
  Vec3 half = Vec3::Zero();     // box half sizes; cylinder (radius, half height, 0) [m]
  double margin = 0.0;          // radius added around the core [m]
};

Core coreOf(const Shape& s);  // not for HalfSpace

// The point of the core farthest along dir (dir need not be unit).
Vec3 support(const Core& k, const Vec3& dir);

// A representative interior point (for the first search direction).
Vec3 centerOf(const Core& k);

// Signed distance of the two cores (margins not included), witnesses and normal as in
// DistanceResult. Exact on polytope cores; on cylinders to ~1e-10 m.
DistanceResult coreDistance(const Core& a, const Core& b);

}  // namespace impnav::geometry::detail
