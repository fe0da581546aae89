// Composite-rigid-body algorithm for a Chain: the joint-space mass matrix M(q).
#pragma once

#include "impnav/model/chain.hpp"

namespace impnav {

// data.M (n x n, symmetric positive definite) [kg m^2] at the q of the last chainKinematics
// (chain_kinematics.hpp). Allocates nothing.
void chainMassMatrix(const Chain& chain, ChainData& data);

}  // namespace impnav
