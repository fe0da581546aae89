// The plain potential field of the benchmark (docs/benchmark.md): the classic Cartesian field
// without decoupling (no task-space inertia, no inertia shaping of the repulsion), as a baseline
// for impnav's decoupled law:
//   τ = Jᵀ (Kp (x_d − x) − Kd ẋ) + Σ_pairs Jpᵀ F_pair − Dq q̇ + G(q)                 [N m]
//   F_pair = (Kr (r − R)² + Br max(0, −ṙ)) (−n)  for r < R, along the separating direction
// for every link–obstacle pair (Jp: the link's witness point; n from the link toward the
// obstacle) and every self pair (the relative Jacobian), with the same broad phase and exact
// distances as the whole-arm repulsion (control/arm_repulsion.hpp). The forces are in newtons:
// the gains are the whole-arm law's (per unit mass) times a fixed nominal mass (kNominalMass),
// not tuned per arm or scene. Allocates nothing per step.
#pragma once

#include <span>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/model/chain.hpp"

namespace impnav::bench {

inline constexpr double kNominalMass = 3.0;  // [kg]

struct PotentialFieldGains {
  double kp = 4.0 * kNominalMass;        // Kp [N/m]
  double kd = 4.0 * kNominalMass;        // Kd [N s/m]
  double joint_damping = 0.1;            // Dq [N m s/rad] (the null space; small: explicit damping of the UR5e wrist, 3e-4 kg m², is stable at dt = 2 ms only below 0.3)
  RepulsionParams obstacles{true, 3000.0 * kNominalMass, 0.05, 10.0 * kNominalMass};  // Kr [N/m²], R [m], Br [N s/m]
  RepulsionParams self{true, 3000.0 * kNominalMass, 0.03, 10.0 * kNominalMass};
};

struct PotentialFieldData {
  ChainData kin;      // kinematics, J and G at q (chainBias with q̇ = 0)
  ChainVec zero;      // q̇ = 0 (n)
  ArmRepulsionData pairs;  // posed shapes, bounds, scratch Jacobians
  ChainVec tau;       // [N m] (n), not clipped
};

PotentialFieldData makePotentialFieldData(const Chain& chain, const ArmRepulsionModel& model);

// data.tau at (q, q̇) for the static obstacles. Allocates nothing.
void potentialFieldTorque(const Chain& chain, const ArmRepulsionModel& model,
                          const PotentialFieldGains& gains, PotentialFieldData& data,
                          const ChainVec& q, const ChainVec& qd, const Vec3& target,
                          std::span<const geometry::Shape> obstacles);

}  // namespace impnav::bench
