// Coastal (planar2, CNS) and Surface (elbow3, SNS) Navigation: escaping local-minimum traps
// (thesis 4.5; the Fortran R3DC3).
//
// Trap: the resultant of attraction and repulsion holds the tool still away from the target. As in
// the Fortran (tool moved < 1e-4 m per 4 ms step, in every axis, for 2 s), a trap is declared when
// the tool speed stays below `trap_speed` for `trap_time` while it is inside an obstacle's range
// and the line of sight to the target is blocked. Then attraction and repulsion are switched off
// and a force tangent to the obstacle drives the tool around it:
//   V1 = X − Xo (outward),  V2 = Xd − X,  N = V2 × V1,  Vs = V1 × N = V2 |V1|² − V1 (V1·V2)
//   SNS: Fs = Ks Vs/|Vs|            CNS: Fc = Kc (|Rom|/R) P,  P = Vs/|Vs| ⟂ Rom
// (the vector form of Vs holds in the plane too, where it is the CNS direction P that turns
// toward the target). Navigation ends when the straight segment X→Xd misses every obstacle.
//
// Where Vs vanishes (the target straight behind the obstacle) the previous direction, projected
// onto the tangent, is kept; at the very first step a fixed side is chosen (in 3-D the tangent
// closest to "up" +z, else +y; in 2-D the counter-clockwise tangent). If the tool stalls while
// navigating (a joint limit, another obstacle), the side is reversed, "to seek a feasible path on
// the other side of the obstacle" (thesis 4.5). So the scheme cannot stall for good.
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
  double side = 1.0;              // +1 / −1: which way around the obstacle
  bool has_direction = false;     // `direction` holds the last navigation direction
  Vec<N> direction = Vec<N>::Zero();
  bool trap_detected = false;     // ever
  int episodes = 0;               // navigation episodes so far
};

// True when the segment a→b passes outside every obstacle (distance from each centre > radius).
template <int N>
bool lineOfSightClear(std::span<const Obstacle<N>> obstacles, const Vec<N>& a, const Vec<N>& b) {
  const Vec<N> d = b - a;
  const double dd = d.squaredNorm();
  for (const Obstacle<N>& o : obstacles) {
    double s = dd > 0.0 ? (o.center - a).dot(d) / dd : 0.0;
    s = std::clamp(s, 0.0, 1.0);
    if ((a + s * d - o.center).norm() <= o.radius) return false;
  }
  return true;
}

// Unit navigation direction: `side` × Vs/|Vs| (see above), the degenerate case handled. Stores
// it in st.direction for the next step.
template <int N>
Vec<N> navigationDirection(const Vec<N>& outward, const Vec<N>& to_target, NavigationState<N>& st) {
  const Vec<N>& n = outward;  // unit outward normal
  const Vec<N> vs = to_target - n * n.dot(to_target);
  Vec<N> dir = Vec<N>::Zero();
  if (vs.norm() > 1e-6 * std::max(to_target.norm(), 1e-9)) {
    dir = st.side * vs.normalized();
  } else if (st.has_direction) {
    dir = st.direction - n * n.dot(st.direction);  // keep going the way we went
    if (dir.norm() < 1e-9) dir.setZero();
  }
  if (dir.isZero()) {
    // A fixed, documented side: 3-D the tangent nearest +z (else +y); 2-D counter-clockwise.
    if constexpr (N == 3) {
      Vec<N> up = Vec<N>::UnitZ();
      dir = up - n * n.dot(up);
      if (dir.norm() < 1e-6) {
        up = Vec<N>::UnitY();
        dir = up - n * n.dot(up);
      }
    } else {
      dir = Vec<N>(-n[1], n[0]);
    }
    dir = st.side * dir;
  }
  dir.normalize();
  st.direction = dir;
  st.has_direction = true;
  return dir;
}

}  // namespace impnav
