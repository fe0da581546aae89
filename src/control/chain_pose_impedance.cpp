#include "impnav/control/chain_pose_impedance.hpp"

#include <algorithm>

#include "impnav/core/rotation.hpp"

namespace impnav {

ChainPoseData makeChainPoseData(int dof) {
  ChainPoseData d;
  d.J6 = ChainPoseJacobian::Zero(6, dof);
  d.MinvJt = ChainPoseTaskMatrix::Zero(dof, 6);
  d.Jbar = ChainPoseTaskMatrix::Zero(dof, 6);
  return d;
}

void chainPoseTask(const ChainData& m, const ChainVec& qd, const Vec3& F_position,
                   const ChainOrientationTarget& target, const ChainPoseGains& gains,
                   double singular_threshold, double max_damping2, bool coriolis,
                   ChainPoseData& d, ChainVec& tau_task, ChainMat& P, const JointLock* lock) {
  const int n = static_cast<int>(qd.size());
  d.J6.topRows<3>() = m.J;
  d.J6.bottomRows<3>() = m.Jr;
  if (anyLocked(lock)) {
    auto J6t = d.J6.transpose();
    removeLocked(*lock, J6t);  // the locked joints' columns
  }

  d.rotation_error = orientationError(target.rotation, m.tool_R);
  d.rotation_angle = d.rotation_error.norm();
  d.omega = m.Jr * qd;
  d.F.head<3>() = F_position;
  d.F.tail<3>() = gains.stiffness * d.rotation_error +
                  gains.damping * (target.angular_velocity - d.omega) +
                  target.angular_acceleration;

  // Λ = (J6 M⁻¹ J6ᵀ)⁻¹ from the eigen-decomposition of A, damped near singularities.
  d.MinvJt = d.J6.transpose();
  lockedFactor(m, lock).solveInPlace(d.MinvJt);
  d.A.noalias() = d.J6 * d.MinvJt;
  d.A = 0.5 * (d.A + d.A.transpose());
  // σmin > ε exactly when A − ε I is positive definite: one Cholesky factorisation decides, and
  // the eigenvalues (the costly part) are computed only near a singularity.
  d.lambda2 = 0.0;
  d.sigma_min = singular_threshold;
  const Eigen::LLT<Mat6> regular(d.A - singular_threshold * Mat6::Identity());
  if (regular.info() != Eigen::Success) {
    const Eigen::SelfAdjointEigenSolver<Mat6> eig(d.A, Eigen::EigenvaluesOnly);
    d.sigma_min = std::max(eig.eigenvalues()[0], 0.0);
    if (d.sigma_min < singular_threshold) {
      const double r = d.sigma_min / singular_threshold;
      d.lambda2 = max_damping2 * (1.0 - r * r);
    }
  }
  d.Lambda = (d.A + d.lambda2 * Mat6::Identity()).llt().solve(Mat6::Identity());

  Vec6 a = d.F;
  if (coriolis) {
    a.head<3>() -= m.Jdot_qd;
    a.tail<3>() -= m.Jrdot_qd;
  }
  tau_task.noalias() = d.J6.transpose() * (d.Lambda * a);

  d.Jbar.noalias() = d.MinvJt * d.Lambda;
  P.setIdentity(n, n);
  P.noalias() -= d.J6.transpose() * d.Jbar.transpose();
}

}  // namespace impnav
