// Forward dynamics of a Chain: q̈ = M⁻¹ (τ − C q̇ − G − F(q̇)), and the energy for conservation
// checks.
#pragma once

#include "impnav/model/chain.hpp"

namespace impnav {

// Joint friction of the chain's joints, τ_f = v q̇ + c sign(q̇), sign(0) = 0 [N m].
void chainFriction(const Chain& chain, const ChainVec& qd, ChainVec& tau_f);

// Runs chainKinematics, chainMassMatrix and chainBias at (q, q̇), factors M and writes
// data.qdd [rad/s^2] for the applied torque τ (n, applied as given). Allocates nothing.
void chainForwardDynamics(const Chain& chain, ChainData& data, const ChainVec& q,
                          const ChainVec& qd, const ChainVec& tau);

// q̈ = M⁻¹ (τ − bias − friction) from terms already in `data` at (q, q̇): data.bias and the
// Cholesky factor data.llt of data.M (as chainForwardDynamics or the chain impedance controller
// leave them), e.g. for a plant that is the controller's own model. Writes data.qdd.
void chainAccelerationFromTerms(const Chain& chain, ChainData& data, const ChainVec& qd,
                                const ChainVec& tau);

// Kinetic + potential energy ½ q̇ᵀ M q̇ − Σ m_i g · c_i [J] at (q, q̇); overwrites data's
// kinematics and M.
double chainEnergy(const Chain& chain, ChainData& data, const ChainVec& q, const ChainVec& qd);

}  // namespace impnav
