// A sphere (elbow3's 3-D scene) or a circle in the arm's plane (planar2): today's obstacle shape.
//
// geometry/ is the layer of shapes, closest points and signed distances, below control, io and
// report; it knows nothing of arms or controllers (docs/architecture.md).
#pragma once

#include <cmath>

#include "impnav/core/types.hpp"

namespace impnav {

template <int N>
struct Sphere {
  Vec<N> center = Vec<N>::Zero();  // [m]
  double radius = 0.0;             // [m], > 0
};

// The scene's obstacles are spheres (circles for planar2).
template <int N>
using Obstacle = Sphere<N>;

// Signed distance from x to the surface: < 0 inside [m].
template <int N>
double signedDistance(const Sphere<N>& s, const Vec<N>& x) {
  return (x - s.center).norm() - s.radius;
}

// x lies inside or on the surface.
template <int N>
bool contains(const Sphere<N>& s, const Vec<N>& x) {
  return (x - s.center).norm() <= s.radius;
}

}  // namespace impnav
