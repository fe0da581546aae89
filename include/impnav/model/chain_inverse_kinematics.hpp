// Numerical inverse kinematics of a Chain's tool point: damped least squares (Levenberg–
// Marquardt) within the joint limits, from a seed posture, with deterministic restarts spread
// over the joint ranges when the seed's descent does not reach the point.
//
// Each iteration: e = x_d − x(q), Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e (+ for a redundant arm a pull toward
// the seed in the null space of J, so that the solution stays near the seed), the step shortened
// to at most 0.5 rad, q ← clamp(q + Δq, q_min, q_max); λ shrinks after a step that lowered |e| and
// grows (the step rejected) after one that did not. Continuous joints (no limits) restart within
// [−π, π].
#pragma once

#include <limits>

#include "impnav/model/chain.hpp"

namespace impnav {

struct ChainIkOptions {
  double tolerance = 1e-9;     // |x(q) − x_d| at which it stops [m]
  int max_iterations = 300;    // per start
  int restarts = 24;           // further starts after the seed's, deterministic
  double damping = 1e-2;       // initial λ [m]
  double posture_gain = 0.1;   // null-space pull toward the seed per iteration [1] (0 = off)
};

struct ChainIkResult {
  ChainVec q;                  // the best posture found (within the limits) [rad]
  double error = std::numeric_limits<double>::infinity();  // |x(q) − x_d| [m]
  bool converged = false;      // error <= tolerance
  int starts = 0;              // starts tried (1 = the seed's)
};

// The posture whose tool point is x (base frame) nearest the seed. Never throws; the caller
// decides what an unconverged result means. Allocates only its workspace.
ChainIkResult chainInverseKinematics(const Chain& chain, const Vec3& x, const ChainVec& seed,
                                     const ChainIkOptions& options = {});

// The default seed: the middle of each joint's range (0 for a continuous joint).
ChainVec chainMidRange(const Chain& chain);

}  // namespace impnav
