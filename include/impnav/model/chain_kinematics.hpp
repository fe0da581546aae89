// Forward kinematics of a Chain (chain.hpp): every body frame, the tool frame, the tool-point and
// angular Jacobians and the acceleration bias J̇ q̇. Allocate nothing.
//
// Call order: chainKinematics first (it stores q and the frames in `data`); chainJacobians and
// chainJdotQd use those frames.
#pragma once

#include "impnav/model/chain.hpp"

namespace impnav {

// Body frames R, p, joint axes, body COMs and the tool frame (tool_R, tool_p) at q (n).
void chainKinematics(const Chain& chain, ChainData& data, const ChainVec& q);

// J (3 x n) [m/rad] and Jr (3 x n) of the tool frame at the q of the last chainKinematics:
// ẋ = J q̇, ω_tool = Jr q̇, in the base frame.
void chainJacobians(const Chain& chain, ChainData& data);

// Jdot_qd = J̇ q̇ [m/s^2] (tool-point acceleration when q̈ = 0, no gravity) and Jrdot_qd = J̇r q̇
// [rad/s^2] at the q of the last chainKinematics and the given q̇ (n).
void chainJdotQd(const Chain& chain, ChainData& data, const ChainVec& qd);

// Position Jacobian Jp (3 x n) [m/rad] of a point fixed in body `body` (0 .. dof-1; -1 = the
// base: all zero), the point given in the base frame at the q of the last chainKinematics:
// ṗ = Jp q̇. The columns of the joints after `body` are zero. Allocates nothing.
void chainPointJacobian(const Chain& chain, const ChainData& data, int body, const Vec3& point,
                        ChainJacobian& Jp);

}  // namespace impnav
