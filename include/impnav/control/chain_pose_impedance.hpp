// The 6-D (pose) task of the chain impedance controller (chain_impedance.hpp): tool point and
// tool orientation together, in the operational-space way (Khatib 1987), when the target has
// an orientation.
//
// Per unit Cartesian mass and unit rotational inertia (desired inertia = identity):
//   F = [ K (x_d − x) + B (ẋ_d − ẋ) + ẍ_d      ]    [m/s^2]
//       [ Ko e_R + Bo (ω_d − ω) + ω̇_d          ]    [rad/s^2]
// with e_R = log(R_d Rᵀ) (core/rotation.hpp: well defined for any pair of rotations, the
// shorter way round), ω = Jr q̇ the tool's angular velocity, both in the base frame;
//   J6 = [J; Jr] (6 x n),  A = J6 M⁻¹ J6ᵀ (6 x 6),  Λ = A⁻¹,
//   τ_task = J6ᵀ Λ (F − J̇6 q̇)  (+ C q̇ + G, added by the caller)              [N m]
// so that with the exact model [ẍ; ω̇] = F. For a fixed target from rest the rotation stays
// about the fixed axis of e_R and its angle obeys θ̈ + Bo θ̇ + Ko θ = 0, as the position error.
// Near a singularity (a wrist singularity of a 6- or 7-joint arm, or any pose of an arm with
// fewer than 6 joints) A loses rank: with σmin its smallest eigenvalue below ε,
//   Λ = (A + λ² I)⁻¹,  λ² = λmax² (1 − (σmin/ε)²)
// (Nakamura & Hanafusa's variable damping, as the 3-D task), so that Λ ≤ 1/min(ε, λmax²) and the
// torques stay bounded; `lambda2 > 0` reports it. Null space (n > 6): J̄ = M⁻¹ J6ᵀ Λ and the
// dynamically consistent projector P = I − J6ᵀ J̄ᵀ (J6 M⁻¹ P = 0 when λ² = 0); for n = 6 and a
// regular pose P = 0. Allocates nothing.
#pragma once

#include <Eigen/Dense>

#include "impnav/control/joint_stops.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using ChainPoseJacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxChainJoints>;  // 6 x n
using ChainPoseTaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxChainJoints, 6>;  // n x 6

// The orientation part of a pose target (base frame).
struct ChainOrientationTarget {
  Mat3 rotation = Mat3::Identity();           // R_d: base_R_tool wanted
  Vec3 angular_velocity = Vec3::Zero();       // ω_d [rad/s]
  Vec3 angular_acceleration = Vec3::Zero();   // ω̇_d [rad/s^2]
};

struct ChainPoseGains {
  double stiffness = 4.0;             // Ko [1/s^2] (per unit rotational inertia)
  double damping = 4.0;               // Bo [1/s]
};

struct ChainPoseData {
  ChainPoseJacobian J6;               // [J; Jr] (6 x n)
  Vec3 rotation_error = Vec3::Zero(); // e_R = log(R_d Rᵀ) [rad]
  double rotation_angle = 0.0;        // θ = |e_R| ∈ [0, π] [rad]
  Vec3 omega = Vec3::Zero();          // ω = Jr q̇ [rad/s]
  Vec6 F = Vec6::Zero();              // commanded [ẍ; ω̇] [m/s^2; rad/s^2]
  Mat6 A = Mat6::Zero();              // J6 M⁻¹ J6ᵀ
  double sigma_min = 0.0;             // min(σmin, ε): the smallest eigenvalue of A when below ε
  Mat6 Lambda = Mat6::Zero();         // Λ, damped near singularities
  double lambda2 = 0.0;               // damping used (0 = exact inverse)
  ChainPoseTaskMatrix MinvJt;         // M⁻¹ J6ᵀ (n x 6)
  ChainPoseTaskMatrix Jbar;           // J̄ = M⁻¹ J6ᵀ Λ (n x 6)
};

ChainPoseData makeChainPoseData(int dof);

// For the model terms in `m` (chainKinematics, chainJacobians, chainJdotQd, chainMassMatrix at
// q and the Cholesky factor m.llt of M) and q̇: fills `d` (F's position part = F_position, the
// caller's K (x_d − x) + B (ẋ_d − ẋ) + ẍ_d), writes τ_task = J6ᵀ Λ (F − J̇6 q̇) (J̇6 q̇ left out
// when `coriolis` is false) without C q̇ + G, and the projector P (n x n). With `lock`
// (control/joint_stops.hpp) holding joints, J6's columns of the locked joints are zeroed and M⁻¹
// is M_c⁻¹: the task of the arm with those joints held. Allocates nothing.
void chainPoseTask(const ChainData& m, const ChainVec& qd, const Vec3& F_position,
                   const ChainOrientationTarget& target, const ChainPoseGains& gains,
                   double singular_threshold, double max_damping2, bool coriolis,
                   ChainPoseData& d, ChainVec& tau_task, ChainMat& P,
                   const JointLock* lock = nullptr);

}  // namespace impnav
