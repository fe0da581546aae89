// Cartesian impedance with full dynamic decoupling (thesis 3.1.2, 3.2.1, 3.5.1, A.1.5).
//
// Attraction per unit mass (the desired Cartesian inertia is the identity):
//   F = K (Xd − X) + B (Ẋd − Ẋ)
// Torque for a commanded Cartesian acceleration F:
//   τ = Jᵀ (Mx F + Vx + Gx + Fx),  Mx = J⁻ᵀ M J⁻¹,  Vx = J⁻ᵀ (V − M J⁻¹ J̇ q̇),  Gx = J⁻ᵀ G,
//   Fx = J⁻ᵀ F(q̇)
// which is evaluated without ever forming J⁻ᵀ:
//   Jᵀ Mx F = M̂ J# F,   Jᵀ Vx = V − M̂ J# J̇ q̇,   Jᵀ Gx = G,   Jᵀ Fx = F(q̇),
// with J# the damped inverse of singularity.hpp (the exact J⁻¹ away from singularities). With
// everything compensated and the exact model, the plant then moves as Ẍ = F.
// (A.1.5.4 prints a second −M J⁻¹ J̇ q̇ inside Fx; that would count the term twice: not used.)
//
// Switches (Compensation): `inertia_identity` uses Mx = I (τ_F = Jᵀ F, the Fortran's DM = 1) with
// the J̇ q̇ term kept on the nominal model; `inertia_scale` s uses M̂ = s M in both inertial terms;
// `coriolis`, `gravity`, `friction` drop Vx (V and the J̇ q̇ term together, as the Fortran's
// VX = 0), Gx and Fx.
#pragma once

#include "impnav/control/params.hpp"
#include "impnav/control/singularity.hpp"
#include "impnav/model/arm_terms.hpp"
#include "impnav/model/dynamics.hpp"

namespace impnav {

// Attraction toward the target [m/s^2].
template <int N>
Vec<N> attractiveForce(double K, double B, const Vec<N>& x, const Vec<N>& xdot, const Vec<N>& xd,
                       const Vec<N>& xd_dot) {
  return K * (xd - x) + B * (xd_dot - xdot);
}

// The two parts of the decoupling torque: the one linear in the commanded force (τ_F = Jᵀ Mx F)
// and the compensation that does not scale with it (τ_0 = Jᵀ (Vx + Gx + Fx)).
template <int N>
struct DecouplingTorque {
  Vec<N> force_part;  // τ_F [N m]
  Vec<N> bias_part;   // τ_0 [N m]
};

template <int N>
DecouplingTorque<N> decouplingTorque(const ArmTerms<N>& t, const DampedInverse<N>& Jinv,
                                     const Compensation& c, const ArmParameters<N>& params,
                                     const Vec<N>& qd, const Vec<N>& F) {
  DecouplingTorque<N> out;
  const double s = c.inertia_scale;
  if (c.inertia_identity) {
    out.force_part = t.J.transpose() * F;
  } else {
    out.force_part = s * (t.M * Jinv.solve(F));
  }
  out.bias_part.setZero();
  if (c.coriolis) {
    const double sj = c.inertia_identity ? 1.0 : s;
    out.bias_part += t.coriolis - sj * (t.M * Jinv.solve(t.Jdot_qd));
  }
  if (c.gravity) out.bias_part += t.gravity;
  if (c.friction) out.bias_part += frictionTorque(params, qd);
  return out;
}

}  // namespace impnav
