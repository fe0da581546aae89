// Everything the controller and the plant need of an arm at one state, computed in one pass.
//
// The hot path. The generic implementation runs the reference algorithms (kinematics.hpp,
// dynamics.hpp); a model with the structure of a built-in arm (Model::closed_form, decided once
// by buildModel) uses closed forms of the same physics instead, derived in arm_terms.cpp for
// general parameters of that structure (lengths, masses, centres of mass, inertias, payload,
// any gravity vector). tests/model/arm_terms_test.cpp keeps the two equal to 1e-12.
#pragma once

#include "impnav/core/types.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

template <int N>
struct ArmTerms {
  Vec<N> x = Vec<N>::Zero();        // tool point [m]
  Mat<N> J = Mat<N>::Zero();        // position Jacobian dX/dq (N x N) [m/rad]
  Vec<N> Jdot_qd = Vec<N>::Zero();  // J̇ q̇ [m/s^2]
  Mat<N> M = Mat<N>::Zero();        // joint-space mass matrix [kg m^2]
  Vec<N> coriolis = Vec<N>::Zero(); // C(q, q̇) q̇, centrifugal and Coriolis V (A.1.3.15) [N m]
  Vec<N> gravity = Vec<N>::Zero();  // G(q) [N m]
};

// Fills `out` for (q, q̇): closed forms when model.closed_form, the generic algorithms otherwise.
// Allocates nothing.
template <int N>
void computeArmTerms(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, ArmTerms<N>& out);

// The same through the generic reference algorithms only (for tests and benchmarks).
template <int N>
void computeArmTermsGeneric(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                            ArmTerms<N>& out);

// Forward dynamics of the plant q̈ = M⁻¹ (τ − C q̇ − G − F) [rad/s^2], as forwardDynamics
// (dynamics.hpp, the reference) but through the closed-form M and bias when model.closed_form,
// solving with the structure of M (elbow3: a scalar and a 2 x 2 block; planar2: 2 x 2).
// Allocates nothing.
template <int N>
Vec<N> forwardDynamicsFast(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                           const Vec<N>& tau);

// M⁻¹ r [rad/s^2] for the mass matrix M of this model: with the structure of M when
// model.closed_form (as forwardDynamicsFast), a Cholesky solve otherwise. Allocates nothing.
template <int N>
Vec<N> solveMassMatrix(const Model<N>& model, const Mat<N>& M, const Vec<N>& r);

// The plant's q̈ = M⁻¹ (τ − C q̇ − G − F(q̇)) [rad/s^2] from arm terms already computed at (q, q̇)
// (the controller's, when its model is the plant's: simulate() then needs no second dynamics
// evaluation for the start of a step). Allocates nothing.
template <int N>
Vec<N> accelerationFromTerms(const Model<N>& model, const ArmTerms<N>& terms, const Vec<N>& qd,
                             const Vec<N>& tau);

// Whether the chain has exactly the structure the closed forms assume (exact comparisons):
//   elbow3 (N = 3): joint 1 about z0 through (0, 0, L1); frame 2 at the shoulder turned +90 deg
//     about x1 (the Craig table of A.1.1); frame 3 at (L2, 0, 0) of frame 2; tool at (L3, 0, 0)
//     of frame 3;
//   planar2 (N = 2): frame 1 at the base, frame 2 at (L1, 0, 0) of frame 1, tool at (L2, 0, 0);
// and for both, every body's COM on its link's x axis, (c_i, 0, 0), and its inertia about the
// COM diagonal in the link frame. Any other chain is computed by the generic algorithms.
template <int N>
bool hasClosedForm(const Model<N>& model);

// The structure the chain has (ArmStructure::general when no closed form fits it).
template <int N>
ArmStructure structureOf(const Model<N>& model);

}  // namespace impnav
