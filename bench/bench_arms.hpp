// The arms and states every benchmark of impnav_bench uses, so that impnav, MuJoCo and KDL are
// timed on the same machine in the same state.
#pragma once

#include "impnav/model/model.hpp"
#include "impnav/model/parameters.hpp"

namespace impnav::bench {

// elbow3 as specified (gravity (0, 0, -9.81)), at the spec's state in motion.
inline ArmParameters<3> elbow3BenchParameters() { return elbow3Parameters(); }
inline const Vec<3> kElbow3Q(0.3, -0.7, 1.1);     // [rad] (the spec's check state)
inline const Vec<3> kElbow3Qd(0.5, -1.2, 2.0);    // [rad/s]
inline const Vec<3> kElbow3Tau(1.0, -2.0, 0.5);   // [N m]

// planar2 as specified, in the vertical plane (gravity (0, -9.81)) so that G is not trivially 0.
inline ArmParameters<2> planar2BenchParameters() {
  auto p = planar2Parameters();
  p.gravity = Vec3(0.0, -9.81, 0.0);
  return p;
}
inline const Vec<2> kPlanar2Q(0.3, 1.0);      // [rad]
inline const Vec<2> kPlanar2Qd(0.5, -0.7);    // [rad/s]
inline const Vec<2> kPlanar2Tau(0.2, -0.1);   // [N m]

inline constexpr double kBenchDt = 1e-3;      // [s], a 1 kHz loop

}  // namespace impnav::bench
