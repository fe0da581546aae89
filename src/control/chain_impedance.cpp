#include "impnav/control/chain_impedance.hpp"

#include "impnav/control/rescaling.hpp"

#include <algorithm>
#include <cmath>

#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_rnea.hpp"

namespace impnav {

ChainImpedanceData makeChainImpedanceData(const Chain& model) {
  const int n = model.dof;
  ChainImpedanceData d;
  d.model = makeChainData(model);
  d.MinvJt = ChainTaskMatrix::Zero(n, 3);
  d.Jbar = ChainTaskMatrix::Zero(n, 3);
  d.P = ChainMat::Identity(n, n);
  d.Jc = ChainJacobian::Zero(3, n);
  d.tau_task = ChainVec::Zero(n);
  d.tau_bias = ChainVec::Zero(n);
  d.tau_force = ChainVec::Zero(n);
  d.tau_fixed = ChainVec::Zero(n);
  d.tau_null = ChainVec::Zero(n);
  d.tau_limits = ChainVec::Zero(n);
  d.tau = ChainVec::Zero(n);
  d.scratch = ChainVec::Zero(n);
  d.pose = makeChainPoseData(n);
  return d;
}

namespace {

// The 3-D task: Λ = (J M⁻¹ Jᵀ)⁻¹ damped near singularities, τ_task = Jᵀ Λ (F − J̇ q̇) (without
// C q̇ + G), J̄ and the projector P. With joints locked: J_c (their columns zeroed) for J and M_c⁻¹
// (joint_stops.hpp) for M⁻¹.
void threeDTask(const ChainImpedanceParams& p, ChainImpedanceData& d, int n,
                const JointLock* lock) {
  ChainData& m = d.model;
  if (anyLocked(lock)) {
    d.Jc = m.J;
    auto Jt = d.Jc.transpose();
    removeLocked(*lock, Jt);
  }
  const ChainJacobian& J = anyLocked(lock) ? d.Jc : m.J;
  // Λ = (J M⁻¹ Jᵀ)⁻¹, damped near singularities.
  d.MinvJt = J.transpose();
  lockedFactor(m, lock).solveInPlace(d.MinvJt);
  d.A = J * d.MinvJt;
  d.A = 0.5 * (d.A + d.A.transpose());
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(d.A, Eigen::EigenvaluesOnly);
  const double sigma = std::max(eig.eigenvalues()[0], 0.0);
  d.lambda2 = 0.0;
  if (sigma < p.singular_threshold) {
    const double r = sigma / p.singular_threshold;
    d.lambda2 = p.max_damping2 * (1.0 - r * r);
  }
  d.Lambda = (d.A + d.lambda2 * Mat3::Identity()).llt().solve(Mat3::Identity());

  // Task torque.
  Vec3 a = d.F;
  if (p.coriolis) a -= m.Jdot_qd;
  d.tau_task = J.transpose() * (d.Lambda * a);
  d.Jbar = d.MinvJt * d.Lambda;
  d.P.setIdentity(n, n);
  d.P.noalias() -= J.transpose() * d.Jbar.transpose();
}

// τ = τ_fixed + α scratch (scratch: the part that scales) within the model's effort limits,
// rescaling.hpp.
void rescaleScratch(const Chain& model, ChainImpedanceData& d, ChainVec& tau) {
  const auto limit = [&model](Eigen::Index i) {
    return model.joints[static_cast<std::size_t>(i)].effort_limit;
  };
  const BasicRescaleResult<ChainVec> r = rescaleTorque(d.tau_fixed, d.scratch, limit);
  tau = r.tau;
  d.scale = r.scale;
  d.rescaled = r.rescaled;
  d.bias_saturated = r.bias_saturated;
}

}  // namespace

void chainImpedanceModel(const Chain& model, ChainImpedanceData& d, const ChainVec& q,
                         const ChainVec& qd) {
  ChainData& m = d.model;
  chainKinematics(model, m, q);
  chainJacobians(model, m);
  chainJdotQd(model, m, qd);
  chainMassMatrix(model, m);
  chainBias(model, m, qd);  // C q̇ + G
  m.llt.compute(m.M);
}

void chainImpedanceTerms(const Chain& model, const ChainImpedanceParams& p, ChainImpedanceData& d,
                         const ChainVec& q, const ChainVec& qd, const ChainTarget& target,
                         const JointLock* lock) {
  chainImpedanceModel(model, d, q, qd);
  chainImpedanceTask(model, p, d, q, qd, target, lock);
}

void chainImpedanceTask(const Chain& model, const ChainImpedanceParams& p, ChainImpedanceData& d,
                        const ChainVec& q, const ChainVec& qd, const ChainTarget& target,
                        const JointLock* lock) {
  const int n = model.dof;
  ChainData& m = d.model;
  d.locked = anyLocked(lock);

  d.x = m.tool_p;
  d.xdot = m.J * qd;
  d.F = p.stiffness * (target.position - d.x) + p.damping * (target.velocity - d.xdot) +
        target.acceleration;

  d.pose_task = target.orientation.has_value();
  if (d.pose_task) {
    chainPoseTask(m, qd, d.F, *target.orientation, p.orientation, p.singular_threshold,
                  p.max_damping2, p.coriolis, d.pose, d.tau_task, d.P, lock);
    d.lambda2 = d.pose.lambda2;
  } else {
    threeDTask(p, d, n, lock);
  }
  d.singular = d.lambda2 > 0.0;

  if (p.coriolis && p.gravity) {
    d.tau_bias = m.bias;
  } else if (p.gravity || p.coriolis) {
    // bias = C q̇ + G: split by one more pass with q̇ = 0 (G alone)
    d.scratch = m.bias;
    d.tau_limits.setZero();
    chainBias(model, m, d.tau_limits);  // G
    if (p.gravity) d.tau_bias = m.bias;
    else d.tau_bias = d.scratch - m.bias;
  } else {
    d.tau_bias.setZero();
  }

  // Null space: τ_null = P M (Kn (q_p − q) − Dn q̇), P from the task above.
  d.scratch = -p.nullspace_damping * qd;
  if (p.posture.size() == n && p.nullspace_stiffness > 0.0)
    d.scratch += p.nullspace_stiffness * (p.posture - q);
  d.tau_limits.noalias() = m.M * d.scratch;
  d.tau_null.noalias() = d.P * d.tau_limits;

  // Joint-limit dampers.
  d.limits_active = false;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = model.joints[i];
    const bool outside = q[i] > j.q_max || q[i] < j.q_min;
    d.tau_limits[i] = outside && p.joint_limit_damping > 0.0 ? -p.joint_limit_damping * qd[i] : 0.0;
    d.limits_active = d.limits_active || (outside && p.joint_limit_damping > 0.0);
  }

  d.tau = d.tau_task + d.tau_bias + d.tau_null + d.tau_limits;
  d.clipped = false;
  d.scale = 1.0;
  d.rescaled = false;
  d.bias_saturated = false;
  if (p.saturation == Saturation::rescale) {
    // The command's part Jᵀ Λ F; the rest of τ_task (− Jᵀ Λ J̇ q̇) does not scale.
    if (d.pose_task)
      d.tau_force.noalias() = d.pose.J6.transpose() * (d.pose.Lambda * d.pose.F);
    else
      d.tau_force.noalias() = (d.locked ? d.Jc : m.J).transpose() * (d.Lambda * d.F);
    d.tau_fixed = d.tau_task - d.tau_force + d.tau_bias + d.tau_limits;
  }
}

void chainImpedanceTorque(const Chain& model, const ChainImpedanceParams& p, ChainImpedanceData& d,
                          const ChainVec& q, const ChainVec& qd, const ChainTarget& target) {
  chainImpedanceTerms(model, p, d, q, qd, target);
  if (p.saturation == Saturation::rescale) {
    d.scratch = d.tau_force + d.tau_null;
    rescaleScratch(model, d, d.tau);
  } else if (p.clip) {
    for (int i = 0; i < model.dof; ++i) {
      const double lim = model.joints[i].effort_limit;
      if (std::abs(d.tau[i]) > lim) {
        d.tau[i] = std::clamp(d.tau[i], -lim, lim);
        d.clipped = true;
      }
    }
  }
}

void chainRescaleTorque(const Chain& model, ChainImpedanceData& d, const ChainVec& extra,
                        ChainVec& tau) {
  d.scratch = d.tau_force + d.tau_null + extra;
  rescaleScratch(model, d, tau);
}

}  // namespace impnav
