// Joint-limit repulsion for chain arms: every revolute joint is repelled from its limits before
// it reaches them, by the thesis' repulsion law (repulsion.hpp, thesis 4.2.2–3 and 4.3.1–2) in
// joint space, decoupled as the whole-arm pairs are (arm_repulsion.hpp).
//
// For joint i and each of its limits, the distance [rad]
//   r = q_i − q_min,i  (gradient g = +e_i),   r = q_max,i − q_i  (g = −e_i),   ṙ = gᵀ q̇,
// the force per unit mass pushing r up, for r < Rq (0 for r >= Rq):
//   f = Kq (max(r, 0) − Rq)² + Bq max(0, −ṙ)                                   [rad/s^2]
// and the torque, decoupled along the one joint-space direction g:
//   τ += g m f,   m = 1/a,   a = gᵀ M⁻¹ g = (M⁻¹)_ii                          [N m]
// m is the inertia [kg m^2] the joint's coordinate has when every other joint is free, so that
// alone this torque makes r̈ = f exactly (with the model's M). a >= 1/M_ii > 0 always: unlike a
// link pair, a joint can always be moved along its own axis, so no fading or damping of m is
// needed. Past the limit (r < 0) the field saturates at Kq Rq². The field is the gradient of the
// potential U(q) = Kq (Rq − r(q))³ / 3 per unit mass: τ_field = −m ∇U. A joint moving away from
// its limit is never braked.
//
// Why: the plant's stops (sim/chain_simulate.hpp applyJointStops, a plastic impact) hold a joint
// the controller's model takes as free, so Λ, the pair masses and the null space misdirect the
// command (docs/trap-escape.md, "Collisions"). The joint-limit dampers of the thesis
// (joint_limits.hpp) act only past the limit; this law keeps the joints off their stops.
//
// The gains (jointLimitRepulsionStopping, the defaults below), from one physical requirement:
// a joint that enters the range at the speed v must come to rest within Rq under either part of
// the law alone (decoupled, nothing else acting).
//   the damper alone: r̈ = Bq |ṙ| brings ṙ = −v to rest after the distance v / Bq: Bq = v / Rq;
//   the field alone: its work over the range per unit mass, ∫₀^Rq Kq (Rq − r)² dr = Kq Rq³/3,
//     must take the kinetic energy ½ v²: Kq = 3 v² / (2 Rq³).
// The Panda's whole-arm obstacle law (bench/trap_families.hpp: Ko = 3000 1/(m s^2), R = 0.05 m,
// Bo = 10 1/s) meets the same requirement for a point at 0.5 m/s (Bo R = 0.5 m/s, Ko R³/3 =
// ½ 0.5²). Defaults: v = 2.61 rad/s, the fastest joint of the bundled Panda (its URDF velocity
// limits: 2.175 rad/s joints 1–4, 2.61 joints 5–7), and Rq = 0.2 rad, one fifteenth of the
// Panda's shortest range (joint 4, 3.0 rad; elbow3's shortest, q2, is 1.95 rad: a tenth), so that
// at least 86 % of every range is outside the law. Then Bq = 13.05 1/s, Kq = 1277.3
// 1/(rad s^2); the field at the limit is Kq Rq² = 51.1 rad/s². The UR5e's joints (π rad/s) would
// come to rest within 0.24 rad by the damper; elbow3's file limits its joints to 10 rad/s (a
// nominal value). The torque is not bounded by the law: the actuators' clip (or Cartesian
// Rescaling, where the law scales with the command as the whole-arm repulsion does) applies to
// the total (sim/chain_simulate.cpp).
//
// Prismatic joints and joints without finite limits get nothing. With a JointLock (joint_stops.hpp)
// holding joints, a locked joint gets nothing (its entry of g is zeroed, as for the whole-arm
// pairs) and a = (M_c⁻¹)_ii for the others: the mass of the arm with the locked joints held.
//
// Everything is sized once (makeJointLimitRepulsionData): the step allocates nothing, no I/O.
#pragma once

#include <limits>

#include "impnav/control/joint_stops.hpp"
#include "impnav/control/params.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

// The law's parameters as a RepulsionParams (enabled, Kq [1/(rad s^2)], Rq [rad], Bq [1/s]) such
// that a joint entering the range at `speed` [rad/s] comes to rest within `range` [rad] under
// the damper alone and under the field alone (the header): Kq = 3 v²/(2 Rq³), Bq = v/Rq.
RepulsionParams jointLimitRepulsionStopping(double speed, double range, bool enabled = true);

inline constexpr double kJointLimitRepulsionSpeed = 2.61;  // v [rad/s] (the Panda's joints 5–7)
inline constexpr double kJointLimitRepulsionRange = 0.2;   // Rq [rad]

// The default law (off): jointLimitRepulsionStopping(2.61 rad/s, 0.2 rad, false).
RepulsionParams defaultJointLimitRepulsion();

struct JointLimitRepulsionData {
  ChainVec tau;            // the torque [N m] (n)
  ChainVec y;              // scratch (n): L⁻¹ e_i with M = L Lᵀ
  int active = 0;          // joints within Rq of a limit in the last step
  double closest = std::numeric_limits<double>::infinity();  // smallest r over the limits [rad]
  int closest_joint = -1;  // its joint (−1: none finite)
};

JointLimitRepulsionData makeJointLimitRepulsionData(const Chain& chain);

// data.tau for the state (q, q̇), given the controller's model terms `kin` at q (the Cholesky
// factor of M in kin.llt, as chainImpedanceModel leaves ChainImpedanceData::model). Add it to the
// command. With params.enabled false: τ = 0 (and closest is still computed). Allocates nothing.
void jointLimitRepulsionTorque(const Chain& chain, const RepulsionParams& params,
                               JointLimitRepulsionData& data, const ChainData& kin,
                               const ChainVec& q, const ChainVec& qd,
                               const JointLock* lock = nullptr);

}  // namespace impnav
