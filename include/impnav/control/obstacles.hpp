// The proximity sensor: the closest point of the closest obstacle surface.
//
// The obstacles are spheres for elbow3, circles (in the arm's plane) for planar2
// (geometry/sphere.hpp). The sensor reports, like the
// thesis' Fortran (R3DIMP, loop 231–232), the point of each surface nearest the tool point and
// keeps the nearest of those. Ties (equal distances to within 1e-12 m) go to the obstacle listed
// first: deterministic, and independent of the order in which floating-point noise would break
// them.
#pragma once

#include <cmath>
#include <limits>
#include <span>

#include "impnav/core/types.hpp"
#include "impnav/geometry/sphere.hpp"

namespace impnav {

template <int N>
struct SensedPoint {
  bool valid = false;               // false when there are no obstacles
  int index = -1;                   // which obstacle
  Vec<N> point = Vec<N>::Zero();    // closest surface point Xo [m]
  Vec<N> normal = Vec<N>::Zero();   // unit vector from the surface toward the tool (outward) [-]
  double distance = std::numeric_limits<double>::infinity();  // signed: < 0 inside [m]
};

// Closest surface point over all obstacles. Allocates nothing. When the tool is exactly at a
// centre the outward normal is undefined; +x is used (a measure-zero case, flagged by distance).
template <int N>
SensedPoint<N> senseClosest(std::span<const Obstacle<N>> obstacles, const Vec<N>& x) {
  SensedPoint<N> best;
  double best_dn = 0.0;  // |x − centre| of the best so far [m]
  for (int i = 0; i < static_cast<int>(obstacles.size()); ++i) {
    const Obstacle<N>& o = obstacles[i];
    const double d2 = (x - o.center).squaredNorm();
    if (best.valid) {
      // A candidate can only win if |x − c| < best.distance + r: compared squared, so losers cost
      // no square root (the exact test below has a 1e-12 m margin; rounding here is ~1e-16 m).
      const double reach = best.distance + o.radius;
      if (reach <= 0.0 || d2 > reach * reach) continue;
    }
    const double dn = std::sqrt(d2);
    const double dist = dn - o.radius;
    if (best.valid && !(dist < best.distance - 1e-12)) continue;
    best.valid = true;
    best.index = i;
    best.distance = dist;
    best_dn = dn;
  }
  if (best.valid) {
    const Obstacle<N>& o = obstacles[best.index];
    best.normal = best_dn > 0.0 ? Vec<N>((x - o.center) / best_dn) : Vec<N>(Vec<N>::UnitX());
    best.point = o.center + o.radius * best.normal;
  }
  return best;
}

}  // namespace impnav
