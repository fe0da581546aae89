#include "impnav/model/chain_inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "impnav/model/chain_kinematics.hpp"

namespace impnav {
namespace {

constexpr double kMaxStep = 0.5;  // [rad] per iteration
constexpr double kMinDamping = 1e-6, kMaxDamping = 1e3;  // λ bounds [m]

double lower(const ChainJoint& j) { return std::isfinite(j.q_min) ? j.q_min : -kPi; }
double upper(const ChainJoint& j) { return std::isfinite(j.q_max) ? j.q_max : kPi; }

void clampToLimits(const Chain& chain, ChainVec& q) {
  for (int i = 0; i < chain.dof; ++i)
    q[i] = std::clamp(q[i], chain.joints[i].q_min, chain.joints[i].q_max);
}

double errorAt(const Chain& chain, ChainData& d, const ChainVec& q, const Vec3& x) {
  chainKinematics(chain, d, q);
  return (x - d.tool_p).norm();
}

// One descent from q (clamped first); returns the error at the q it leaves.
double descend(const Chain& chain, ChainData& d, const Vec3& x, const ChainVec& seed, ChainVec& q,
               const ChainIkOptions& o) {
  const int n = chain.dof;
  clampToLimits(chain, q);
  double err = errorAt(chain, d, q, x);
  double lambda = o.damping;
  ChainVec trial(n), dq(n);
  bool posture = o.posture_gain > 0.0 && n > 3;
  for (int it = 0; it < o.max_iterations && err > o.tolerance; ++it) {
    chainKinematics(chain, d, q);
    chainJacobians(chain, d);
    const Vec3 e = x - d.tool_p;
    const Mat3 A = d.J * d.J.transpose() + lambda * lambda * Mat3::Identity();
    const Eigen::LDLT<Mat3> ldlt(A);
    dq = d.J.transpose() * ldlt.solve(e);
    if (posture) {
      // (I − J⁺ J) k (seed − q), J⁺ = Jᵀ A⁻¹
      ChainVec z = o.posture_gain * (seed - q);
      const Vec3 Jz = d.J * z;
      z -= d.J.transpose() * ldlt.solve(Jz);
      dq += z;
    }
    const double norm = dq.norm();
    if (norm > kMaxStep) dq *= kMaxStep / norm;
    trial = q + dq;
    clampToLimits(chain, trial);
    const double trial_err = errorAt(chain, d, trial, x);
    if (trial_err < err) {
      q = trial;
      err = trial_err;
      lambda = std::max(lambda * 0.5, kMinDamping);
    } else if (posture) {
      posture = false;  // the pull is second order in x, but may still spoil a fine step
    } else {
      lambda *= 4.0;
      if (lambda > kMaxDamping) break;  // no direction lowers the error: a local minimum
    }
  }
  return err;
}

// Start r (1, 2, ...) of the restarts: a Halton point of the joint ranges (bases 2, 3, 5, ...).
double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}

}  // namespace

ChainVec chainMidRange(const Chain& chain) {
  ChainVec q = ChainVec::Zero(chain.dof);
  for (int i = 0; i < chain.dof; ++i) {
    const ChainJoint& j = chain.joints[i];
    q[i] = std::isfinite(j.q_min) && std::isfinite(j.q_max) ? 0.5 * (j.q_min + j.q_max) : 0.0;
  }
  return q;
}

ChainIkResult chainInverseKinematics(const Chain& chain, const Vec3& x, const ChainVec& seed,
                                     const ChainIkOptions& o) {
  static constexpr int kPrimes[kMaxChainJoints] = {2, 3, 5, 7, 11, 13, 17, 19};
  ChainData d = makeChainData(chain);
  ChainIkResult best;
  best.q = seed;
  clampToLimits(chain, best.q);
  ChainVec q(chain.dof);
  for (int s = 0; s <= o.restarts; ++s) {
    if (s == 0) {
      q = seed;
    } else {
      for (int i = 0; i < chain.dof; ++i) {
        const ChainJoint& j = chain.joints[i];
        q[i] = lower(j) + halton(s, kPrimes[i]) * (upper(j) - lower(j));
      }
    }
    const double err = descend(chain, d, x, seed, q, o);
    best.starts = s + 1;
    if (err < best.error) {
      best.error = err;
      best.q = q;
    }
    if (best.error <= o.tolerance) break;
  }
  best.converged = best.error <= o.tolerance;
  return best;
}

}  // namespace impnav
