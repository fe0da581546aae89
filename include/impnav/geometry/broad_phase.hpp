// Broad phase: bounding spheres, so that a link–obstacle pair farther apart than the repulsion
// range costs one squared-distance comparison, and inside them bounding capsules, so that a pair
// whose spheres overlap but whose long shapes do not come near (a forearm and a plate beside its
// elbow) costs one segment–segment distance instead of an exact one.
//
// Every bounded shape lies inside its bounding sphere and inside its bounding capsule (a segment
// about the same centre, `half` each way, plus `core_radius`): capsule = itself; cylinder = its
// axis plus its radius; box = its longest axis plus the half diagonal of its cross-section; sphere
// = a zero segment). So the distance between two bounds (or between a bound and a half-space,
// which is exact for a sphere or capsule) is a lower bound of the shapes' distance: a pair whose
// bound is beyond the range R is skipped, and a pair within R is never skipped. A box is also the
// intersection of its three slabs: between the spheres and the capsules, a box pair is tested by
// the gap along the box's axes (slabBoundDistance), which skips a link beside a plate's face
// (the plate's bounding capsule is as thick as the plate is wide). Link bounds are
// computed once in the link frame (boundOf(LinkShape)) and moved with the link each step
// (moved()); obstacle bounds from the obstacle's shape at time t.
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
  Vec3 half = Vec3::Zero();       // the bounding capsule's segment: center ± half [m]
  double core_radius = 0.0;       // the bounding capsule's radius [m]
  bool segment = false;           // half != 0: the capsule test can be tighter than the sphere's
  bool box = false;               // the shape is the box (axes, half_size): the slab test
  Mat3 axes = Mat3::Identity();   // the box's axes (columns) [-]
  Vec3 half_size = Vec3::Zero();  // the box's half edge lengths along its axes [m]
};

// The smallest sphere about the shape's centre that contains it (a half-space is its own bound).
Bound boundOf(const Shape& s);
Bound boundOf(const LinkShape& s);

// A link-frame bound in the world.
inline Bound moved(const Bound& b, const RigidTransform& x) {
  Bound out = b;
  out.center = x.apply(b.center);
  if (b.half_space) out.normal = x.rotation * b.normal;
  if (b.segment) out.half = x.rotation * b.half;
  if (b.box) out.axes = x.rotation * b.axes;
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

// A lower bound of the distance of any two shapes inside the bounds from their bounding capsules
// (either may be a sphere; −infinity for two half-spaces) [m]. At least as tight as
// boundDistance for capsules, cylinders and elongated boxes; it costs a segment–segment distance.
double capsuleBoundDistance(const Bound& a, const Bound& b);

// A lower bound of the distance of the shape inside a's bounding capsule (or sphere; not a
// half-space) to the box b (b.box) from the box's slabs [m]: along each box axis, the gap between
// the projections of a's segment and of the box, less a's radius; the largest of the three (the
// distance is at least the gap along any unit direction, penetration included). Costs two
// 3 x 3 products, no division or square root; for a capsule beside a plate's face it is tighter
// than the plate's bounding capsule.
inline double slabBoundDistance(const Bound& a, const Bound& b) {
  const Vec3 c = b.axes.transpose() * (a.center - b.center);
  const Vec3 e = a.segment ? Vec3((b.axes.transpose() * a.half).cwiseAbs()) : Vec3::Zero();
  const double r = a.segment ? a.core_radius : a.radius;
  return (c.cwiseAbs() - e - b.half_size).maxCoeff() - r;
}

// Rounding guard of the capsule test [m]: the bound and the exact distance are computed by
// different formulas, so a pair is skipped only when its bound exceeds the range by more than
// rounding can explain.
inline constexpr double kBoundSlack = 1e-12;

// The bounding spheres' stage: false only if the bounding spheres are farther apart than range
// [m] (a half-space's bound never is). A squared norm and a comparison, no square root.
inline bool spheresMayBeWithin(const Bound& a, const Bound& b, double range) {
  if (a.half_space || b.half_space) return true;
  const double reach = range + a.radius + b.radius;
  return reach >= 0.0 && (a.center - b.center).squaredNorm() <= reach * reach;
}

// The stages after the spheres' (for a pair that passed spheresMayBeWithin): a half-space's
// exact bound; else the slab test when either is a box; then the capsule test when a bound is
// elongated (capsuleBoundDistance). The capsule test is decided without its segment–segment
// distance when the centres are within R of each other plus the core radii: the centres lie on
// the bounding segments, so the capsules are at most that far apart and the test would pass
// (its answer is the same; it costs a squared norm instead of ~15 ns).
inline bool capsulesMayBeWithin(const Bound& a, const Bound& b, double range) {
  if (a.half_space || b.half_space) {
    if (boundDistance(a, b) > range) return false;
  } else if (b.box || a.box) {
    if ((b.box ? slabBoundDistance(a, b) : slabBoundDistance(b, a)) > range + kBoundSlack)
      return false;
  }
  if (!(a.segment || b.segment)) return true;
  if (!(a.half_space || b.half_space)) {
    const double reach = range + (a.segment ? a.core_radius : a.radius) +
                         (b.segment ? b.core_radius : b.radius);
    if (reach >= 0.0 && (a.center - b.center).squaredNorm() <= reach * reach) return true;
  }
  return capsuleBoundDistance(a, b) <= range + kBoundSlack;
}

// false only if the shapes in the bounds are certainly farther apart than range [m]. Costs a
// squared norm and a comparison when the bounding spheres are apart (no square root); when they
// overlap, also the slab test for a box and the capsule test for an elongated bound.
inline bool mayBeWithin(const Bound& a, const Bound& b, double range) {
  return spheresMayBeWithin(a, b, range) && capsulesMayBeWithin(a, b, range);
}

struct CandidatePair {
  int link = -1;      // index into the link bounds
  int obstacle = -1;  // index into the obstacle bounds
};

// All pairs (link, obstacle) that may be within range (mayBeWithin), in link-major order. Writes
// the first out.size() of them into out and returns how many there are (more than out.size():
// the caller's buffer was too small). Allocates nothing.
std::size_t candidatePairs(std::span<const Bound> links, std::span<const Bound> obstacles,
                           double range, std::span<CandidatePair> out);

}  // namespace impnav::geometry
