// Recursive Newton–Euler for a Chain: inverse dynamics and the bias C(q, q̇) q̇ + G(q).
#pragma once

#include "impnav/model/chain.hpp"

namespace impnav {

// τ = M q̈ + C q̇ + G (no friction) [N m] at the q of the last chainKinematics
// (chain_kinematics.hpp), into `tau` (n). Uses data's recursion scratch; allocates nothing.
void chainInverseDynamics(const Chain& chain, ChainData& data, const ChainVec& qd,
                          const ChainVec& qdd, ChainVec& tau);

// data.bias = C(q, q̇) q̇ + G(q) [N m] (chainInverseDynamics with q̈ = 0).
void chainBias(const Chain& chain, ChainData& data, const ChainVec& qd);

}  // namespace impnav
