// Joint stops in the controller's model: the arm with the joints that rest on their stops locked.
//
// The plant stops a joint at its limit (sim/chain_simulate.hpp applyJointStops: an exact plastic
// impact). A joint on its stop that the torque accelerates further outward is held there by the
// stop, and the arm then moves as the chain with that joint locked: with the locked set L and
// the free joints F, M_FF q̈_F = τ_F − (C q̇ + G + friction)_F and q̈_L = 0. A controller that takes
// every joint as free commands accelerations the arm does not make (docs/trap-escape.md,
// "Collisions": Panda shelf seed 0, Λ's largest eigenvalue 7 → 53 kg with joint 6 on its stop).
//
// The constrained model. M_c is M with the rows and columns of L replaced by the identity's, so
// M_c⁻¹ = [M_FF⁻¹ 0; 0 I] (free block first). Every joint-space direction the controller hands to
// M⁻¹ has its entries of L zeroed (removeLocked: the locked joints' columns of J and J6, each
// repulsion pair's g, the navigation's link-force g) and is solved with M_c's factor
// (lockedFactor, solveLocked): M_c⁻¹ x is then M_FF⁻¹ x_F on the free joints and 0 on L. So
// Λ = (J_F M_FF⁻¹ J_Fᵀ)⁻¹, J̄ (0 on L), the null-space projector P (the identity's rows and
// columns on L) and each pair's mass 1/(g_Fᵀ M_FF⁻¹ g_F) are those of the arm with L locked, and
// with the lock held the tool moves as commanded, ẍ = F ([ẍ; ω̇] = F for a pose task). The locked
// joints get no task, repulsion or link-force torque (their entries of Jᵀ and g are 0); what they
// get besides (C q̇ + G, the null space's (M q̈_0)_L) does not move the free joints while the stop
// holds.
//
// Which joints (lockJointStops): the active set of the stops that push under the torque τ the arm
// was last given, the same problem as the plant's plastic impact with accelerations for rates
// (projectOntoStops): among the joints on a stop (q at or beyond the limit and not moving off it,
// side · q̇ ≥ −1e-9 rad/s, a round-off margin: the plant's impact leaves q̇_i = 0 up to round-off),
// the set A such that q̈ = M⁻¹ (τ − C q̇ − G − friction) projected onto {q̈_A = 0} needs on every
// stop of A a force pushing inward and leaves no other stop joint accelerating outward. The last
// torque, not this step's, because this step's depends on the set: the last one is what put the
// joint on its stop or keeps it there. A joint the locked command pulls off its stop leaves it in
// that step and is free in the next; one the free command drives onto its stop is locked in the
// next.
//
// Everything is sized once (makeJointLock); no call allocates.
#pragma once

#include <array>
#include <span>

#include <Eigen/Dense>

#include "impnav/model/chain.hpp"

namespace impnav {

struct JointLock {
  int count = 0;                                 // |L|, 0: every joint free
  std::array<bool, kMaxChainJoints> locked{};    // joint i is in L
  ChainCholesky llt;                             // factor of M_c (valid when count > 0)
  // scratch
  ChainMat Minv, Mc;                             // M⁻¹, M_c (n x n)
  ChainVec qdd;                                  // the free model's q̈ under τ [rad/s^2] (n)
};

JointLock makeJointLock(int dof);

// True when `lock` is given and holds a joint (the consumers' test: nullptr or none locked is the
// free model, computed exactly as without a lock).
inline bool anyLocked(const JointLock* lock) { return lock != nullptr && lock->count > 0; }

// The stops' active set on a joint-space vector v (a rate, or an acceleration), side[i] = +1 on
// the upper stop, −1 on the lower one, 0 free: v ← v + Minv E_A λ, the projection in the metric
// M onto {v_A = 0} for the set A of stops that push (λ_i against side_i; a stop whose λ would pull
// leaves A, a stop joint left moving outward, side_i v_i > 1e-12, joins it). `in` gets A. Returns
// |A|. The plant's impact (applyJointStops) and lockJointStops both solve it. Allocates nothing.
int projectOntoStops(const ChainMat& Minv, std::span<const int> side, ChainVec& v,
                     std::array<bool, kMaxChainJoints>& in);

// Locks exactly the joints `joints` (indices; M from `m`, chainMassMatrix at q): lock.locked,
// lock.count and the factor of M_c. Allocates nothing.
void lockJoints(const ChainData& m, std::span<const int> joints, JointLock& lock);

// Decides L for the state (q, q̇) whose model terms are in `m` (M, its factor m.llt, the bias
// C q̇ + G at (q, q̇)) and the torque `tau` last applied (n) [N m], and locks it (lockJoints). True
// when a joint is locked. Without a joint on a stop it costs n comparisons. Allocates nothing.
bool lockJointStops(const Chain& chain, const ChainData& m, const ChainVec& q, const ChainVec& qd,
                    const ChainVec& tau, JointLock& lock);

// x's entries of L set to 0: the rows of L of a vector or an n-row matrix (Jᵀ, g).
template <class Derived>
void removeLocked(const JointLock& lock, Eigen::MatrixBase<Derived>& x) {
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    if (lock.locked[static_cast<std::size_t>(i)]) x.row(i).setZero();
}

// The factor to solve with: M_c's when a joint is locked, else M's own (m.llt).
inline const ChainCholesky& lockedFactor(const ChainData& m, const JointLock* lock) {
  return anyLocked(lock) ? lock->llt : m.llt;
}

// x ← M⁻¹ x for the free model, M_c⁻¹ x with x's rows of L zeroed first for the locked one (x: a
// vector or an n-row matrix).
template <class Derived>
void solveLocked(const ChainData& m, const JointLock* lock, Eigen::MatrixBase<Derived>& x) {
  if (anyLocked(lock)) removeLocked(*lock, x);
  lockedFactor(m, lock).solveInPlace(x);
}

}  // namespace impnav
