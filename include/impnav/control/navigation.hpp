// Coastal (planar2, CNS) and Surface (elbow3, SNS) Navigation: escaping local-minimum traps
// (thesis 4.5; the Fortran R3DC3).
//
// Trap: the resultant of attraction and repulsion holds the tool still away from the target. As in
// the Fortran (tool moved < 1e-4 m per 4 ms step, in every axis, for 2 s), a trap is declared when
// the tool speed stays below `trap_speed` for `trap_time` while it is inside an obstacle's range
// and the line of sight to the target is blocked. Then attraction and repulsion are switched off
// and a force tangent to the closest obstacle drives the tool around it:
//   V1 = X − Xo (outward),  V2 = Xd − X,  N = V2 × V1,  Vs = V1 × N
//   SNS: Fs = Ks Vs/|Vs|            CNS: Fc = Kc (|Rom|/R) P,  P = Vs/|Vs| ⟂ Rom
// Navigation ends when the straight segment X→Xd misses every obstacle.
//
// The axis N is fixed when the trap is detected (N0 = V2 × V1 there) and kept for the whole
// episode: the tool then follows the obstacles' "coast" with a constant sense of rotation, like a
// wall follower, instead of re-aiming at the target at every step. Re-aiming (N recomputed each
// step) wedges the tool into the concave seam between two touching obstacles (the trap of thesis
// Fig. 4.3.1): the tangent of one circle that turns toward the target points into the other. With
// a fixed sense the tangents of the two circles alternate and carry the tool along the seam and
// around. In the plane N0 = ±z, which is exactly the CNS choice of P ⟂ Rom and its sign.
//
// Where N0 vanishes (the target straight behind the obstacle: V2 within ~3° of −V1) a side is
// chosen: in 3-D
// the axis that makes the tool go over the top (tangent nearest +z, else +y), in 2-D the counter-
// clockwise sense. If the tool stalls while navigating (a joint limit, a corner), the sense is
// reversed, "to seek a feasible path on the other side of the obstacle" (thesis 4.5). So the
// scheme cannot stall for good.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "impnav/control/obstacles.hpp"
#include "impnav/control/params.hpp"

namespace impnav {

enum class ControlMode { impedance, navigation, pd };

const char* toString(ControlMode mode);

template <int N>
struct NavigationState {
  ControlMode mode = ControlMode::impedance;
  double slow_time = 0.0;         // how long the tool has been still in a trap-like state [s]
  Vec3 axis = Vec3::UnitZ();      // N0: the navigation rotates the tool about this axis [-]
  bool trap_detected = false;     // ever
  int episodes = 0;               // navigation episodes so far
};

// True when the segment a→b passes outside every obstacle (distance from each centre > radius).
template <int N>
bool lineOfSightClear(std::span<const Obstacle<N>> obstacles, const Vec<N>& a, const Vec<N>& b) {
  const Vec<N> d = b - a;
  const double dd = d.squaredNorm();
  const double inv_dd = dd > 0.0 ? 1.0 / dd : 0.0;
  for (const Obstacle<N>& o : obstacles) {
    const double s = std::clamp((o.center - a).dot(d) * inv_dd, 0.0, 1.0);
    if ((a + s * d - o.center).squaredNorm() <= o.radius * o.radius) return false;
  }
  return true;
}

// The thesis' two navigation schemes. Which one applies is a property of the task space, not
// of the arm: a tool moving in a plane (2 task coordinates) goes round circles, CNS (4.5.1: the
// tangential force Kc |Rom| / R grows with the distance from the surface, the axis N0 is ±z);
// one moving in space goes round spheres, SNS (4.5.2: a constant tangential force Kc about an
// axis N0 chosen from V1 and V2).
enum class NavigationScheme { circular, spherical };

template <int N>
constexpr NavigationScheme navigationScheme() {
  static_assert(N == 2 || N == 3, "navigation: a task space of 2 or 3 coordinates");
  return N == 2 ? NavigationScheme::circular : NavigationScheme::spherical;
}

namespace detail {
template <int N>
Vec3 lift(const Vec<N>& v) {
  Vec3 out = Vec3::Zero();
  out.template head<N>() = v;
  return out;
}
}  // namespace detail

// Chooses N0 at the start of an episode from V1 (outward normal) and V2 (toward the target).
template <int N>
Vec3 navigationAxis(const Vec<N>& outward, const Vec<N>& to_target) {
  const Vec3 v1 = detail::lift<N>(outward), v2 = detail::lift<N>(to_target);
  Vec3 axis = v2.cross(v1);
  // "Straight behind": within ~3 deg (sin < 0.05) the side V2 x V1 points to is numerical drift,
  // not geometry, so the documented rule below decides instead.
  if (axis.norm() > 0.05 * v1.norm() * v2.norm()) return axis.normalized();
  if constexpr (navigationScheme<N>() == NavigationScheme::circular)
    return -Vec3::UnitZ();  // V1 x (-z) turns V1 by +90 deg: counter-clockwise
  // 3-D: the axis for which Vs = V1 x N0 is the tangent u nearest "up" (else +y): N0 = u x V1.
  Vec3 u = Vec3::UnitZ() - v1 * v1.dot(Vec3::UnitZ());
  if (u.norm() < 1e-6) u = Vec3::UnitY() - v1 * v1.dot(Vec3::UnitY());
  return u.normalized().cross(v1).normalized();
}

// Unit navigation direction Vs/|Vs| = V1 × N0 / |V1 × N0| (task coordinates).
template <int N>
Vec<N> navigationDirection(const Vec<N>& outward, const NavigationState<N>& st) {
  const Vec3 v1 = detail::lift<N>(outward);
  Vec3 vs = v1.cross(st.axis);
  if (vs.norm() < 1e-9) {
    // V1 along N0 (the tool went round to the axis): any tangent will do; take one fixed one.
    vs = v1.cross(Vec3::UnitX());
    if (vs.norm() < 1e-9) vs = v1.cross(Vec3::UnitY());
  }
  return Vec<N>(vs.template head<N>().normalized());
}

}  // namespace impnav
