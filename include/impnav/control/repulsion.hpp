// The repulsive field of the closest sensed obstacle point (thesis 4.2.2–3 with damping 4.3.1–2).
//
// With r the distance from the tool point X to the closest surface point Xo and n = (X − Xo)/r:
//   Fo = Ko (r − R)² n − Bo Ẋ    for r < R,    Fo = 0 otherwise.
// The force is zero with zero slope at the edge of the range and grows to Ko R² at the surface.
// Inside an obstacle (r < 0, which a sampled controller can reach) n is the outward normal from
// the centre and the force saturates at its surface value Ko R², still pushing outward — the
// printed formula would push inward there, because (X − Xo) flips.
#pragma once

#include <algorithm>

#include "impnav/control/obstacles.hpp"
#include "impnav/control/params.hpp"

namespace impnav {

// Repulsive Cartesian force per unit mass [m/s^2] (the desired inertia is the identity).
template <int N>
Vec<N> repulsiveForce(const RepulsionParams& p, const SensedPoint<N>& s, const Vec<N>& xdot) {
  if (!p.enabled || !s.valid || !(s.distance < p.range)) return Vec<N>::Zero();
  const double r = std::max(s.distance, 0.0);
  const double gap = r - p.range;
  return p.gain * gap * gap * s.normal - p.damping * xdot;
}

}  // namespace impnav
