// Cartesian impedance for chain arms (include/impnav/model/chain.hpp): the tool point (3-D task)
// of an arm with any number n of joints, fully decoupled as in the thesis (impedance.hpp), with
// the null space of a redundant arm (n > 3) damped, and optionally held at a posture.
//
// Per unit Cartesian mass (desired inertia = identity), as for the thesis arms:
//   F = K (x_d − x) + B (ẋ_d − ẋ) + ẍ_d                                  [m/s^2]
//   Λ = (J M⁻¹ Jᵀ)⁻¹                        task-space inertia (3 x 3)   [kg]
//   τ_task = Jᵀ Λ (F − J̇ q̇) + C q̇ + G                                   [N m]
// so that with the exact model the tool moves as ẍ = F. Near a singularity J M⁻¹ Jᵀ loses rank:
// Λ is then the damped inverse (J M⁻¹ Jᵀ + λ² I)⁻¹ with λ² = λmax² (1 − (σmin/ε)²) when the
// smallest eigenvalue σmin of J M⁻¹ Jᵀ is below ε (Nakamura & Hanafusa's variable damping, as
// singularity.hpp), so Λ stays bounded by 1/λ².
// Null space (dynamically consistent, Khatib 1987): J̄ = M⁻¹ Jᵀ Λ, P = I − Jᵀ J̄ᵀ, and
//   τ_null = P M (Kn (q_posture − q) − Dn q̇)                              [N m]
// which moves the joints without disturbing the tool's acceleration; with no posture, Kn = 0 and
// the null-space motion of a redundant arm is damped (it would drift otherwise).
// Joint-limit dampers (thesis 3.3.1): a joint outside its limits gets −Kq q̇_i on top.
// Torque clipping: every τ_i is clipped to the joint's effort limit (the actuators could not do more).
// Cartesian Rescaling (saturation = rescale, rescaling.hpp; thesis 3.4) instead: the torque is
//   τ = τ0 + α a,  τ0 = C q̇ + G − Jᵀ Λ J̇ q̇ + τ_limits  (does not scale),
//                  a  = Jᵀ Λ F + τ_null                 (the command; the caller adds repulsion)
// with the largest α ∈ [0, 1] that keeps every joint within its effort limit, so that with the
// exact model the tool's [ẍ; ω̇] = α F keeps the direction of the whole (3-D or 6-D) command
// (J M⁻¹ τ_null = 0). When τ0 alone breaks a limit, α = 0 and the torque is clipped.
// Pose targets: when the target has an orientation the task is the full 6-D pose
// (chain_pose_impedance.hpp: F gets the orientation part Ko e_R + Bo (ω_d − ω) + ω̇_d, Λ is the
// 6 x 6 (J6 M⁻¹ J6ᵀ)⁻¹, J̄ and P are those of J6); the null space, the joint-limit dampers and
// the clipping are the same. Without an orientation every number is the 3-D one above.
// Joint stops (control/joint_stops.hpp): given a JointLock, the joints it locks (on their stops,
// pushed outward) are taken out of the task: their columns of J (J6) are zeroed and M⁻¹ is the
// inverse of the free joints' block, so Λ, J̄, P (and τ_task) are those of the arm with those
// joints held; without one (or with none locked) every number is computed exactly as above.
// Everything is computed in a workspace allocated once (ChainImpedanceData): no heap, no I/O.
#pragma once

#include <optional>

#include <Eigen/Dense>

#include "impnav/control/chain_pose_impedance.hpp"
#include "impnav/control/joint_stops.hpp"
#include "impnav/control/params.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

using ChainTaskMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxChainJoints, 3>;  // n x 3

struct ChainImpedanceParams {
  double stiffness = 4.0;             // K [1/s^2] (per unit Cartesian mass)
  double damping = 4.0;               // B [1/s]
  ChainPoseGains orientation;         // Ko, Bo: used when the target has an orientation
  double nullspace_stiffness = 0.0;   // Kn [1/s^2], toward `posture` (0: damping only)
  double nullspace_damping = 3.0;     // Dn [1/s]
  ChainVec posture;                   // q_posture (n) [rad]; empty = none
  double joint_limit_damping = 10.0;  // Kq [N m s/rad]; 0 = off
  double singular_threshold = 1e-3;   // ε on the eigenvalues of J M⁻¹ Jᵀ (J6 M⁻¹ J6ᵀ) [1/kg]
  double max_damping2 = 1e-3;         // λmax² > 0 [1/kg]: Λ ≤ 1/min(ε, λmax²) near singularities
  bool gravity = true;                // compensate G
  bool coriolis = true;               // compensate C q̇ and the J̇ q̇ term
  bool clip = true;                   // clip τ to the joints' effort limits
  Saturation saturation = Saturation::none;  // rescale: Cartesian Rescaling instead of the clip
};

struct ChainTarget {
  Vec3 position = Vec3::Zero();       // x_d [m]
  Vec3 velocity = Vec3::Zero();       // ẋ_d [m/s]
  Vec3 acceleration = Vec3::Zero();   // ẍ_d [m/s^2]
  std::optional<ChainOrientationTarget> orientation;  // R_d, ω_d, ω̇_d; none = 3-D task
};

struct ChainImpedanceData {
  ChainData model;                    // the controller's model at (q, q̇): x, J, J̇ q̇, M, bias
  Vec3 x = Vec3::Zero();              // tool point [m]
  Vec3 xdot = Vec3::Zero();           // tool velocity J q̇ [m/s]
  Vec3 F = Vec3::Zero();              // commanded tool acceleration [m/s^2]
  Mat3 A = Mat3::Zero();              // J M⁻¹ Jᵀ [1/kg] (3-D task only)
  Mat3 Lambda = Mat3::Zero();         // task-space inertia Λ [kg] (3-D task only)
  double lambda2 = 0.0;               // damping used on A or pose.A (0 = exact inverse) [1/kg]
  ChainTaskMatrix MinvJt;             // M⁻¹ Jᵀ (n x 3) (3-D task only)
  ChainTaskMatrix Jbar;               // dynamically consistent inverse J̄ = M⁻¹ Jᵀ Λ (n x 3)
  ChainMat P;                         // null-space projector I − Jᵀ J̄ᵀ (or of J6) (n x n)
  ChainJacobian Jc;                   // J with the locked joints' columns zeroed (3 x n; 3-D task)
  bool locked = false;                // the last task was that of the arm with joints locked
  ChainPoseData pose;                 // the 6-D task's terms (target with an orientation)
  bool pose_task = false;             // the last step was a 6-D pose task
  // The parts and the total (clipped or rescaled) [N m] (n each): τ = τ_task + τ_bias + τ_null +
  // τ_limits, with τ_task = Jᵀ Λ (F − J̇ q̇) and τ_bias the compensation C q̇ + G (as compensated).
  ChainVec tau_task, tau_bias, tau_null, tau_limits, tau;
  // With saturation = rescale: τ_force = Jᵀ Λ F (J6 for a pose task), τ_fixed = τ0, the part that
  // does not scale (τ_task − τ_force + τ_bias + τ_limits); τ = τ_fixed + scale (τ_force + τ_null).
  ChainVec tau_force, tau_fixed;
  ChainVec scratch;
  bool limits_active = false;         // a joint-limit damper acted
  bool clipped = false;               // a torque was clipped
  double scale = 1.0;                 // α of the last step's rescaling (1 without)
  bool rescaled = false;              // α < 1
  bool bias_saturated = false;        // τ_fixed alone broke a limit (then clipped)
  bool singular = false;              // near a singularity: Λ was damped (lambda2 > 0)
};

ChainImpedanceData makeChainImpedanceData(const Chain& model);

// Fills data.tau for the state (q, q̇) and the target: chainImpedanceTerms, then clipped or
// rescaled (params.clip, params.saturation) within the model's effort limits. Allocates nothing.
void chainImpedanceTorque(const Chain& model, const ChainImpedanceParams& params,
                          ChainImpedanceData& data, const ChainVec& q, const ChainVec& qd,
                          const ChainTarget& target);

// Every term of chainImpedanceTorque (and, with saturation = rescale, τ_force and τ_fixed) with
// data.tau their plain sum, neither clipped nor rescaled (data.clipped, data.rescaled false,
// data.scale 1): for a caller that adds torques of its own and saturates the total once (the
// chain simulation: chainRescaleTorque, or the actuators' clip). Allocates nothing.
// `lock` (control/joint_stops.hpp; made for this state's M): the arm with its joints held.
void chainImpedanceTerms(const Chain& model, const ChainImpedanceParams& params,
                         ChainImpedanceData& data, const ChainVec& q, const ChainVec& qd,
                         const ChainTarget& target, const JointLock* lock = nullptr);

// chainImpedanceTerms in two parts: the model terms at (q, q̇) into data.model (kinematics,
// Jacobians, J̇ q̇, M and its factor, the bias C q̇ + G), then the rest for the target. A caller
// that decides a JointLock from the model terms (lockJointStops) calls the first, then the second
// with it; chainImpedanceTerms is the two in a row. Allocate nothing.
void chainImpedanceModel(const Chain& model, ChainImpedanceData& data, const ChainVec& q,
                         const ChainVec& qd);
void chainImpedanceTask(const Chain& model, const ChainImpedanceParams& params,
                        ChainImpedanceData& data, const ChainVec& q, const ChainVec& qd,
                        const ChainTarget& target, const JointLock* lock = nullptr);

// Cartesian Rescaling of the last chainImpedanceTerms (or chainImpedanceTorque) of `model`
// (saturation = rescale) with `extra` (n: torques that scale with the command, e.g. the
// whole-arm repulsion) added to the force part: writes `tau` = τ_fixed + α (τ_force + τ_null +
// extra) within the model's effort limits and data.scale, data.rescaled, data.bias_saturated.
// Allocates nothing.
void chainRescaleTorque(const Chain& model, ChainImpedanceData& data, const ChainVec& extra,
                        ChainVec& tau);

}  // namespace impnav
