// Broad phase: bounding spheres, so that a link–obstacle pair farther apart than the repulsion
// range costs one squared-distance comparison.
//
// Every bounded shape lies inside its bounding sphere, so the distance between two bounding
// spheres (or between a bounding sphere and a half-space, which is exact) is a lower bound of the
// shapes' distance: a pair whose bound is beyond the range R is skipped, and a pair within R is
// never skipped. Link bounds are computed once in the link frame (boundOf(LinkShape)) and moved
// with the link each step (moved()); obstacle bounds from the obstacle's shape at time t.
#pragma once

#include <cstddef>
#include <limits>
#include <span>

#include "impnav/core/types.hpp"
#include "impnav/geometry/shapes.hpp"

namespace impnav::geometry {

struct Bound {
  Vec3 center = Vec3::Zero();     // sphere centre, or a point of a half-space's plane [m]
  double radius = 0.0;            // [m]; +infinity for a half-space
  bool half_space = false;        // the bound is the half-space itself
  Vec3 normal = Vec3::UnitZ();    // the half-space's unit normal (free side) [-]
};

// The smallest sphere about the shape's centre that contains it (a half-space is its own bound).
Bound boundOf(const Shape& s);
Bound boundOf(const LinkShape& s);

// A link-frame bound in the world.
inline Bound moved(const Bound& b, const RigidTransform& x) {
  Bound out = b;
  out.center = x.apply(b.center);
  if (b.half_space) out.normal = x.rotation * b.normal;
  return out;
}

// A lower bound of the distance of any two shapes inside the bounds [m] (−infinity for two
// half-spaces).
inline double boundDistance(const Bound& a, const Bound& b) {
  if (a.half_space && b.half_space) return -std::numeric_limits<double>::infinity();
  if (b.half_space) return b.normal.dot(a.center - b.center) - a.radius;
  if (a.half_space) return a.normal.dot(b.center - a.center) - b.radius;
  return (a.center - b.center).norm() - a.radius - b.radius;
}

// false only if the shapes in the bounds are certainly farther apart than range [m]. Costs a
// squared norm and a comparison for two spheres (no square root).
inline bool mayBeWithin(const Bound& a, const Bound& b, double range) {
  if (a.half_space || b.half_space) return boundDistance(a, b) <= range;
  const double reach = range + a.radius + b.radius;
  return reach >= 0.0 && (a.center - b.center).squaredNorm() <= reach * reach;
}

struct CandidatePair {
  int link = -1;      // index into the link bounds
  int obstacle = -1;  // index into the obstacle bounds
};

// All pairs (link, obstacle) that may be within range, in link-major order. Writes the first
// out.size() of them into out and returns how many there are (more than out.size(): the caller's
// buffer was too small). Allocates nothing.
std::size_t candidatePairs(std::span<const Bound> links, std::span<const Bound> obstacles,
                           double range, std::span<CandidatePair> out);

}  // namespace impnav::geometry
