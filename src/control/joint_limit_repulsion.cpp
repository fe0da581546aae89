#include "impnav/control/joint_limit_repulsion.hpp"

#include <algorithm>
#include <cmath>

namespace impnav {

RepulsionParams jointLimitRepulsionStopping(double speed, double range, bool enabled) {
  RepulsionParams p;
  p.enabled = enabled;
  p.range = range;
  p.damping = speed / range;                                   // Bq = v / Rq
  p.gain = 3.0 * speed * speed / (2.0 * range * range * range);  // Kq = 3 v² / (2 Rq³)
  return p;
}

RepulsionParams defaultJointLimitRepulsion() {
  return jointLimitRepulsionStopping(kJointLimitRepulsionSpeed, kJointLimitRepulsionRange, false);
}

JointLimitRepulsionData makeJointLimitRepulsionData(const Chain& chain) {
  JointLimitRepulsionData d;
  d.tau = ChainVec::Zero(chain.dof);
  d.y = ChainVec::Zero(chain.dof);
  return d;
}

void jointLimitRepulsionTorque(const Chain& chain, const RepulsionParams& params,
                               JointLimitRepulsionData& d, const ChainData& kin, const ChainVec& q,
                               const ChainVec& qd, const JointLock* lock) {
  const int n = chain.dof;
  d.tau.setZero();
  d.active = 0;
  d.closest = std::numeric_limits<double>::infinity();
  d.closest_joint = -1;
  const double R = params.range;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
    if (j.type != ChainJointType::revolute) continue;
    // the two limits: r and the sign of g = ±e_i
    const double r_lo = q[i] - j.q_min, r_hi = j.q_max - q[i];
    for (const double r : {r_lo, r_hi})
      if (std::isfinite(r) && r < d.closest) {
        d.closest = r;
        d.closest_joint = i;
      }
    if (!params.enabled) continue;
    if (!(r_lo < R) && !(r_hi < R)) continue;
    if (lock != nullptr && lock->count > 0 && lock->locked[static_cast<std::size_t>(i)]) continue;
    // a = (M⁻¹)_ii = |L⁻¹ e_i|²
    d.y.setZero();
    d.y[i] = 1.0;
    lockedFactor(kin, lock).matrixLLT().triangularView<Eigen::Lower>().solveInPlace(d.y);
    const double m = 1.0 / d.y.squaredNorm();
    double tau = 0.0;
    for (int side = 0; side < 2; ++side) {
      const double r = side == 0 ? r_lo : r_hi;
      if (!(r < R)) continue;
      const double g = side == 0 ? 1.0 : -1.0;
      const double rd = g * qd[i];
      const double depth = std::max(r, 0.0) - R;
      const double f = params.gain * depth * depth + params.damping * std::max(0.0, -rd);
      tau += g * m * f;
    }
    d.tau[i] = tau;
    ++d.active;
  }
}

}  // namespace impnav
