// Postures and seeded random states of the bundled arms for the control tests. Free of
// GoogleTest.
#pragma once

#include <random>

#include "impnav/control/chain_impedance.hpp"
#include "impnav/model/chain.hpp"

namespace impnav::testsupport {

// The Panda's posture of the control tests: Franka's ready pose with joints 1, 3 and 5 turned
// off zero (0.1, 0.2, 0.3 rad), so that no axes line up [rad].
inline ChainVec pandaReady() {
  ChainVec q(7);
  q << 0.1, -0.785, 0.2, -2.356, 0.3, 1.571, 0.785;
  return q;
}

// A state about the posture q0: joint i moved by u_i spread [rad] and turning at v_i rate
// [rad/s], u_i and v_i uniform in [−1, 1], drawn joint by joint (u_i, then v_i) from rng.
template <class Rng>
void stateNear(const ChainVec& q0, double spread, double rate, Rng& rng, ChainVec& q, ChainVec& qd) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q = q0;
  qd.resize(q0.size());
  for (Eigen::Index i = 0; i < q0.size(); ++i) {
    q[i] += spread * u(rng);
    qd[i] = rate * u(rng);
  }
}

// The gains of the Panda decoupling tests: no torque clipping and no joint-limit damper (so the
// commanded tool acceleration is exactly the plant's), the null space pulling toward
// pandaReady() at 3 N m/rad.
inline ChainImpedanceParams pandaDecouplingGains() {
  ChainImpedanceParams p;
  p.clip = false;
  p.joint_limit_damping = 0.0;
  p.nullspace_stiffness = 3.0;
  p.posture = pandaReady();
  return p;
}

// A tool target point within 0.1 m of (0.4, 0, 0.5) m along each axis, in the Panda's reach
// about pandaReady() [m]; x, y, z uniform, drawn from rng.
template <class Rng>
Vec3 pandaToolPointNear(Rng& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(0.4 + 0.1 * u(rng), 0.1 * u(rng), 0.5 + 0.1 * u(rng));
}

}  // namespace impnav::testsupport
