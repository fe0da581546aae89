// The controller's constant parameters: the scenario's `controller:` block, in SI units.
//
// Symbols are the thesis' (K, B of 3.2.1; Ko, R, Bo of 4.2–4.3; Kq of 3.3.1; Kc/Ks of 4.5).
// The desired Cartesian inertia is the identity (thesis 3.4), so K and B are per unit mass:
// with full compensation the closed loop is Ẍ = K (Xd − X) + B (Ẋd − Ẋ) + Fo.
#pragma once

namespace impnav {

enum class ControllerType { impedance, joint_pd };
enum class Saturation { none, rescale };

// What the controller cancels, and how well (thesis ch. 5).
struct Compensation {
  bool inertia_identity = false;  // `inertia: none`: Mx = I, τ = Jᵀ F (no inertia model at all)
  double inertia_scale = 1.0;     // scale of the controller's inertia model M̂ = s M (0.5, 1.5, ...)
  bool coriolis = true;           // Vx (centrifugal/Coriolis and the J̇ q̇ term)
  bool gravity = true;            // Gx
  bool friction = true;           // Fx (the controller's friction model = the plant's)
};

struct RepulsionParams {
  bool enabled = false;   // the `repulsion:` block is present
  double gain = 0.0;      // Ko [N/m^2 per kg]  (Fo = Ko (r − R)² n, eq. 4.2.2)
  double range = 0.0;     // R, radius of effectiveness from the obstacle surface [m]
  double damping = 0.0;   // Bo [1/s per unit mass] (eq. 4.3.1)
};

// Coastal (planar2) / Surface (elbow3) Navigation, thesis 4.5.
struct NavigationParams {
  bool enabled = false;      // the `navigation:` block is present
  double gain = 0.0;         // Kc (CNS) / Ks (SNS) [N/kg = m/s^2]
  double trap_speed = 0.025; // a trap: tool speed below this ... [m/s] (the Fortran: 1e-4 m per
                             // 4 ms step)
  double trap_time = 2.0;    // ... for this long, inside an obstacle's range, away from the
                             // target [s]
};

// Damped inverse of the Jacobian near singularities (see control/singularity.hpp).
// Damped least squares J# = Jᵀ (J Jᵀ + λ² I)⁻¹ with λ² = λmax² (1 − (σmin/ε)²) below ε, so the
// inverse is exact away from singularities and ‖J#‖ ≤ max(1/ε, 1/(2 λmax)) everywhere.
struct SingularityParams {
  double threshold = 0.02;     // ε, smallest singular value of J where damping starts [m/rad]
                               // (elbow3: |q3| below ~7 deg, or the tool within ~2 cm of the base axis)
  double max_damping = 0.02;   // λmax, the damping at σmin = 0 [m/rad]
  bool escape = true;          // inside the damped region, also push the joints out of the
                               // singularity toward the IK branch (det J > 0); see singularity.hpp
};

struct ControllerParams {
  ControllerType type = ControllerType::impedance;
  double stiffness = 4.0;          // K [N/m per kg = 1/s^2]   (joint_pd: Kp [N m/rad])
  double damping = 4.0;            // B [N/(m/s) per kg = 1/s] (joint_pd: Kv [N m s/rad])
  RepulsionParams repulsion;
  double joint_limit_damping = 0.0;  // Kq [N m s/rad], eq. 3.3.1; 0 = off
  Saturation saturation = Saturation::none;
  NavigationParams navigation;
  Compensation compensation;
  SingularityParams singularity;
};

}  // namespace impnav
