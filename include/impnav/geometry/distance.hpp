// Closest points and signed distance between two convex shapes (geometry/shapes.hpp).
//
// Conventions (world frame, metres):
//   distance  > 0: the gap; 0: touching; < 0: minus the penetration depth, the length of the
//             shortest translation that separates the shapes.
//   point_a   a point of A's surface, point_b one of B's, with point_b − point_a = distance·normal:
//             when apart, the closest pair; when penetrating, the deepest pair along the normal.
//   normal    unit, from A toward B: moving B along +normal (or A along −normal) increases the
//             distance at rate 1. For a link A and an obstacle B the repulsion on the link acts
//             along −normal.
//
// Methods (docs/geometry.md): closed forms for every pair whose cores are points or segments
// (sphere = point ⊕ ball, capsule = segment ⊕ ball) against points, segments, boxes' point
// queries, cylinders' point queries, and for every shape against a half-space (support
// function), and for box–cylinder and cylinder–cylinder pairs that are apart with a face, cap or
// side contact; GJK on the cores (radii added afterwards, exactly) for the others, with EPA for
// penetrating cores. GJK and EPA terminate exactly on polytope pairs (box–box, capsule–box) and
// converge to ~1e-10 m on curved ones (cylinders). No heap allocation, no virtual calls.
// Two half-spaces: a finite answer only when their normals are opposite; else −infinity.
#pragma once

#include <limits>

#include "impnav/core/types.hpp"
#include "impnav/geometry/shapes.hpp"

namespace impnav::geometry {

struct DistanceResult {
  double distance = std::numeric_limits<double>::infinity();  // signed [m]
  Vec3 point_a = Vec3::Zero();                                 // on A's surface [m]
  Vec3 point_b = Vec3::Zero();                                 // on B's surface [m]
  Vec3 normal = Vec3::UnitX();                                 // unit, A toward B [-]
};

// Signed distance and witnesses of two shapes in the same frame.
DistanceResult signedDistance(const Shape& a, const Shape& b);

// The closed-form part of signedDistance: true, and r = signedDistance(a, b), when the pair is
// answered without GJK/EPA (always, except capsule–box and capsule–cylinder whose core segment
// meets the other shape, box–box, box–cylinder and cylinder–cylinder that penetrate or whose
// contact is a box edge or vertex or a rim against a rim; docs/geometry.md, Methods); false, r
// unspecified, otherwise. For tests and benchmarks of the exact paths.
bool closedFormDistance(const Shape& a, const Shape& b, DistanceResult& r);

// The result for (b, a) from the result for (a, b).
inline DistanceResult swapped(const DistanceResult& r) {
  return {r.distance, r.point_b, r.point_a, -r.normal};
}

// Closest points of two segments p0–p1 and q0–q1: parameters s, t in [0, 1] of the closest pair
// (p0 + s (p1 − p0), q0 + t (q1 − q0)). Degenerate (zero-length) segments are points.
void closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                           double& s, double& t);

}  // namespace impnav::geometry
