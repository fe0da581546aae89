// Closed forms of the built-in arms' kinematics and dynamics, for general parameters of their
// structure (hasClosedForm), and the generic fallback.
//
// Both are derived from the Lagrangian L = T − V of the chain (not from the printed equations of
// thesis Appendix A, which carry transcription errors: docs/arms.md):
//   M(q)        from T = ½ q̇ᵀ M q̇, body by body: ½ m |v_com|² + ½ ωᵀ I ω;
//   C(q, q̇) q̇   from the Christoffel symbols of M:
//                 (C q̇)_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k;
//   G(q)        = ∂V/∂q with V = −Σ m_k g·p_k (p_k the COM in the base frame, g any vector).
// Every parameter is read from the Model at run time (so a scenario's overrides of lengths,
// masses and inertias stay exact); only the structure is fixed, found once by structureOf and
// kept in Model::structure, which chooses the kernel.
#include "impnav/model/arm_terms.hpp"

#include <cmath>

#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

bool isDiagonal(const Mat3& I) {
  return I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 0) == 0.0 && I(1, 2) == 0.0 &&
         I(2, 0) == 0.0 && I(2, 1) == 0.0;
}

bool onXAxis(const Vec3& v) { return v.y() == 0.0 && v.z() == 0.0; }

// (i-1)_R_i of frame 2 of elbow3: +90 deg about x1, with exact zeros (model.cpp).
Mat3 elbowShoulderRotation() {
  Mat3 R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return R;
}

// ----------------------------------------------------------------------------------------------
// elbow3
//
// Frames (model.cpp): frame 1 = Rz(q1) at (0, 0, L1); frame 2 = Rx(90°) Rz(q2) at the shoulder,
// so that in frame 1 x2 = c2 x1 + s2 z1, y2 = −s2 x1 + c2 z1, z2 = −y1; frame 3 = frame 2
// turned by q3 at L2 x2. The arm's vertical plane is spanned by e_r = x1 = (c1, s1, 0) and z0;
// in it a point of the arm has the cylindrical coordinates (ρ, z) and azimuth q1:
//   COM of body 2 (link 2):  ρ_a = a c2,              z_a = L1 + a s2
//   COM of body 3 (link 3):  ρ_b = L2 c2 + b c23,     z_b = L1 + L2 s2 + b s23
//   tool point:              ρ_t = L2 c2 + L3 c23,    z_t = L1 + L2 s2 + L3 s23
// with a, b the COMs along the links (body_com[1].x, body_com[2].x; the payload folded into b).
// Body 1 (link 1) has its COM at c0 along x1, at height L1 (0 for the spec's arm).
//
// Kinetic energy. v² = ρ̇² + ρ² q̇1² + ż² (orthogonal cylindrical components), and in body
// frames ω_2 = (q̇1 s2, q̇1 c2, q̇2), ω_3 = (q̇1 s23, q̇1 c23, q̇2 + q̇3), ω_1 = (0, 0, q̇1). With
// diagonal inertias (Ix, Iy, Iz) no product q̇1 q̇2 or q̇1 q̇3 appears, so for every parameter
// of this structure M is block diagonal, M11 plus a 2 x 2 block (gravity does not enter M):
//   M11 = Iz1 + m1 c0² + Ix2 s2² + Iy2 c2² + m2 ρ_a² + Ix3 s23² + Iy3 c23² + m3 ρ_b²
//   M22 = Iz2 + m2 a² + Iz3 + m3 (L2² + b² + 2 L2 b c3)
//   M23 = Iz3 + m3 (b² + L2 b c3)
//   M33 = Iz3 + m3 b²
//
// Coriolis. M depends on q2 (M11 only) and q3. With M11,k = ∂M11/∂q_k and
// β = m3 L2 b s3 (so ∂M22/∂q3 = −2β, ∂M23/∂q3 = −β):
//   M11,3 = 2 s23 c23 (Ix3 − Iy3) − 2 m3 b ρ_b s23
//   M11,2 = 2 s2 c2 (Ix2 − Iy2 − m2 a²) + M11,3 − 2 m3 L2 ρ_b s2
//   (C q̇)1 = q̇1 (M11,2 q̇2 + M11,3 q̇3)
//   (C q̇)2 = −½ M11,2 q̇1² − β q̇3 (2 q̇2 + q̇3)
//   (C q̇)3 = −½ M11,3 q̇1² + β q̇2²
//
// Gravity, g = (gx, gy, gz) arbitrary. With g_r = g·e_r = gx c1 + gy s1, g_t = ∂g_r/∂q1 =
// −gx s1 + gy c1, S = m1 c0 + m2 ρ_a + m3 ρ_b, P = m2 a + m3 L2, Q = m3 b:
//   V = −g_r S − gz (P s2 + Q s23) + const
//   G1 = −g_t S,   G2 = g_r (P s2 + Q s23) − gz (P c2 + Q c23),   G3 = Q (g_r s23 − gz c23)
//
// Kinematics. x = (c1 ρ_t, s1 ρ_t, z_t), so
//   J = [−s1 ρ_t, −c1 h_t, −c1 h3;  c1 ρ_t, −s1 h_t, −s1 h3;  0, ρ_t, L3 c23],
//   h3 = L3 s23, h_t = L2 s2 + h3 (= z_t − L1),
// and at q̈ = 0, with ρ̇ = −h_t q̇2 − h3 q̇3, ρ̈ = −L2 c2 q̇2² − L3 c23 q̇23², z̈ = −L2 s2 q̇2² −
// L3 s23 q̇23², u = ρ̈ − q̇1² ρ_t and w = 2 q̇1 ρ̇:  J̇ q̇ = (c1 u − s1 w, s1 u + c1 w, z̈).
// ----------------------------------------------------------------------------------------------

struct Elbow3Trig {
  double s1, c1, s2, c2, s3, c3, s23, c23;  // three sin/cos; q2 + q3 by the addition formulas
};

Elbow3Trig elbow3Trig(const Vec<3>& q) {
  Elbow3Trig t;
  t.s1 = std::sin(q[0]);
  t.c1 = std::cos(q[0]);
  t.s2 = std::sin(q[1]);
  t.c2 = std::cos(q[1]);
  t.s3 = std::sin(q[2]);
  t.c3 = std::cos(q[2]);
  t.s23 = t.s2 * t.c3 + t.c2 * t.s3;
  t.c23 = t.c2 * t.c3 - t.s2 * t.s3;
  return t;
}

// M, C q̇ and G of elbow3 (derivation above).
void elbow3Dynamics(const Model<3>& model, const Elbow3Trig& t, const Vec<3>& qd, Mat<3>& M,
                    Vec<3>& coriolis, Vec<3>& gravity) {
  const double L2 = model.joint_origin[2].x();
  const double m1 = model.body_mass[0], m2 = model.body_mass[1], m3 = model.body_mass[2];
  const double c0 = model.body_com[0].x(), a = model.body_com[1].x(), b = model.body_com[2].x();
  const Mat3& I1 = model.body_inertia[0];
  const Mat3& I2 = model.body_inertia[1];
  const Mat3& I3 = model.body_inertia[2];
  const double rho_a = a * t.c2;
  const double rho_b = L2 * t.c2 + b * t.c23;

  const double m3b = m3 * b;
  const double k = m3b * L2;  // m3 L2 b
  const double M33 = I3(2, 2) + m3b * b;
  const double M23 = M33 + k * t.c3;
  const double M22 = I2(2, 2) + m2 * a * a + M33 + m3 * L2 * L2 + 2.0 * k * t.c3;
  const double M11 = I1(2, 2) + m1 * c0 * c0 + I2(0, 0) * t.s2 * t.s2 +
                     I2(1, 1) * t.c2 * t.c2 + m2 * rho_a * rho_a + I3(0, 0) * t.s23 * t.s23 +
                     I3(1, 1) * t.c23 * t.c23 + m3 * rho_b * rho_b;
  M << M11, 0.0, 0.0, 0.0, M22, M23, 0.0, M23, M33;

  const double dM11_3 = 2.0 * t.s23 * (t.c23 * (I3(0, 0) - I3(1, 1)) - m3b * rho_b);
  const double dM11_2 =
      2.0 * t.s2 * (t.c2 * (I2(0, 0) - I2(1, 1) - m2 * a * a) - m3 * L2 * rho_b) + dM11_3;
  const double beta = k * t.s3;
  const double w1sq = qd[0] * qd[0];
  coriolis[0] = qd[0] * (dM11_2 * qd[1] + dM11_3 * qd[2]);
  coriolis[1] = -0.5 * dM11_2 * w1sq - beta * qd[2] * (2.0 * qd[1] + qd[2]);
  coriolis[2] = -0.5 * dM11_3 * w1sq + beta * qd[1] * qd[1];

  const Vec3& g = model.gravity;
  const double g_r = g.x() * t.c1 + g.y() * t.s1;
  const double g_t = g.y() * t.c1 - g.x() * t.s1;
  const double P = m2 * a + m3 * L2, Q = m3b;
  const double S = m1 * c0 + m2 * rho_a + m3 * rho_b;
  gravity[0] = -g_t * S;
  gravity[1] = g_r * (P * t.s2 + Q * t.s23) - g.z() * (P * t.c2 + Q * t.c23);
  gravity[2] = Q * (g_r * t.s23 - g.z() * t.c23);
}

void elbow3Terms(const Model<3>& model, const Vec<3>& q, const Vec<3>& qd, ArmTerms<3>& out) {
  const Elbow3Trig t = elbow3Trig(q);
  const double L1 = model.joint_origin[0].z();
  const double L2 = model.joint_origin[2].x();
  const double L3 = model.tool.x();

  const double rho = L2 * t.c2 + L3 * t.c23;
  const double h3 = L3 * t.s23;
  const double ht = L2 * t.s2 + h3;
  const double l3c = L3 * t.c23;
  out.x << t.c1 * rho, t.s1 * rho, L1 + ht;
  out.J << -t.s1 * rho, -t.c1 * ht, -t.c1 * h3,  //
      t.c1 * rho, -t.s1 * ht, -t.s1 * h3,        //
      0.0, rho, l3c;

  const double w2 = qd[1], w23 = qd[1] + qd[2];
  const double rho_dot = -ht * w2 - h3 * qd[2];
  const double rho_ddot = -L2 * t.c2 * w2 * w2 - l3c * w23 * w23;
  const double z_ddot = -L2 * t.s2 * w2 * w2 - h3 * w23 * w23;
  const double u = rho_ddot - qd[0] * qd[0] * rho;
  const double w = 2.0 * qd[0] * rho_dot;
  out.Jdot_qd << t.c1 * u - t.s1 * w, t.s1 * u + t.c1 * w, z_ddot;

  elbow3Dynamics(model, t, qd, out.M, out.coriolis, out.gravity);
}

// M = diag(M11, B) with B the 2 x 2 block of joints 2, 3 (SPD): Cramer's rule on B.
Vec<3> elbow3Solve(const Mat<3>& M, const Vec<3>& r) {
  const double inv_det = 1.0 / (M(1, 1) * M(2, 2) - M(1, 2) * M(1, 2));
  return Vec<3>(r[0] / M(0, 0), (M(2, 2) * r[1] - M(1, 2) * r[2]) * inv_det,
                (M(1, 1) * r[2] - M(1, 2) * r[1]) * inv_det);
}

Vec<3> elbow3ForwardDynamics(const Model<3>& model, const Vec<3>& q, const Vec<3>& qd,
                             const Vec<3>& tau) {
  Mat<3> M;
  Vec<3> coriolis, gravity;
  elbow3Dynamics(model, elbow3Trig(q), qd, M, coriolis, gravity);
  return elbow3Solve(M, tau - coriolis - gravity - frictionTorque(model.params, qd));
}

bool elbow3Structure(const Model<3>& m) {
  const Vec3& o0 = m.joint_origin[0];
  return m.joint_rotation[0] == Mat3::Identity() && o0.x() == 0.0 && o0.y() == 0.0 &&
         m.joint_rotation[1] == elbowShoulderRotation() && m.joint_origin[1] == Vec3::Zero() &&
         m.joint_rotation[2] == Mat3::Identity() && onXAxis(m.joint_origin[2]) &&
         onXAxis(m.tool);
}

// ----------------------------------------------------------------------------------------------
// planar2
//
// Two links in the x–y plane, both joints about z; body i has mass m_i, COM at a_i along link i,
// inertia Iz_i about its COM (Ix, Iy never enter: ω = (0, 0, q̇)). With q̇12 = q̇1 + q̇2:
//   T = ½ (Iz1 + m1 a1²) q̇1² + ½ Iz2 q̇12² + ½ m2 (L1² q̇1² + a2² q̇12² + 2 L1 a2 c2 q̇1 q̇12)
//   M22 = Iz2 + m2 a2²,   M12 = M22 + k c2,   M11 = Iz1 + m1 a1² + m2 L1² + M22 + 2 k c2,
//   k = m2 L1 a2;  with β = k s2 the Christoffel sums give
//   (C q̇)1 = −β q̇2 (2 q̇1 + q̇2),   (C q̇)2 = β q̇1².
// Gravity (gx, gy, gz): gz does no work in the plane. With P = m1 a1 + m2 L1, Q = m2 a2:
//   V = −gx (P c1 + Q c12) − gy (P s1 + Q s12)
//   G1 = gx (P s1 + Q s12) − gy (P c1 + Q c12),   G2 = Q (gx s12 − gy c12).
// Kinematics: x = (L1 c1 + L2 c12, L1 s1 + L2 s12), J = ∂x/∂q, and at q̈ = 0
//   J̇ q̇ = −(L1 c1 q̇1² + L2 c12 q̇12², L1 s1 q̇1² + L2 s12 q̇12²).
// (The spec's point-mass arm is a_i = L_i, Iz_i = 0.)
// ----------------------------------------------------------------------------------------------

struct Planar2Trig {
  double s1, c1, s2, c2, s12, c12;  // two sin/cos; q1 + q2 by the addition formulas
};

Planar2Trig planar2Trig(const Vec<2>& q) {
  Planar2Trig t;
  t.s1 = std::sin(q[0]);
  t.c1 = std::cos(q[0]);
  t.s2 = std::sin(q[1]);
  t.c2 = std::cos(q[1]);
  t.s12 = t.s1 * t.c2 + t.c1 * t.s2;
  t.c12 = t.c1 * t.c2 - t.s1 * t.s2;
  return t;
}

void planar2Dynamics(const Model<2>& model, const Planar2Trig& t, const Vec<2>& qd, Mat<2>& M,
                     Vec<2>& coriolis, Vec<2>& gravity) {
  const double L1 = model.joint_origin[1].x();
  const double m1 = model.body_mass[0], m2 = model.body_mass[1];
  const double a1 = model.body_com[0].x(), a2 = model.body_com[1].x();
  const double k = m2 * L1 * a2;
  const double M22 = model.body_inertia[1](2, 2) + m2 * a2 * a2;
  const double M12 = M22 + k * t.c2;
  const double M11 = model.body_inertia[0](2, 2) + m1 * a1 * a1 + m2 * L1 * L1 + M22 +
                     2.0 * k * t.c2;
  M << M11, M12, M12, M22;

  const double beta = k * t.s2;
  coriolis[0] = -beta * qd[1] * (2.0 * qd[0] + qd[1]);
  coriolis[1] = beta * qd[0] * qd[0];

  const double gx = model.gravity.x(), gy = model.gravity.y();
  const double P = m1 * a1 + m2 * L1, Q = m2 * a2;
  gravity[1] = Q * (gx * t.s12 - gy * t.c12);
  gravity[0] = P * (gx * t.s1 - gy * t.c1) + gravity[1];
}

void planar2Terms(const Model<2>& model, const Vec<2>& q, const Vec<2>& qd, ArmTerms<2>& out) {
  const Planar2Trig t = planar2Trig(q);
  const double L1 = model.joint_origin[1].x();
  const double L2 = model.tool.x();
  const double x1 = L1 * t.c1, y1 = L1 * t.s1;   // elbow
  const double x2 = L2 * t.c12, y2 = L2 * t.s12;  // elbow to tool
  out.x << x1 + x2, y1 + y2;
  out.J << -y1 - y2, -y2, x1 + x2, x2;
  const double w1sq = qd[0] * qd[0];
  const double w12 = qd[0] + qd[1];
  const double w12sq = w12 * w12;
  out.Jdot_qd << -x1 * w1sq - x2 * w12sq, -y1 * w1sq - y2 * w12sq;
  planar2Dynamics(model, t, qd, out.M, out.coriolis, out.gravity);
}

// M is 2 x 2 SPD: Cramer's rule.
Vec<2> planar2Solve(const Mat<2>& M, const Vec<2>& r) {
  const double inv_det = 1.0 / (M(0, 0) * M(1, 1) - M(0, 1) * M(0, 1));
  return Vec<2>((M(1, 1) * r[0] - M(0, 1) * r[1]) * inv_det,
                (M(0, 0) * r[1] - M(0, 1) * r[0]) * inv_det);
}

Vec<2> planar2ForwardDynamics(const Model<2>& model, const Vec<2>& q, const Vec<2>& qd,
                              const Vec<2>& tau) {
  Mat<2> M;
  Vec<2> coriolis, gravity;
  planar2Dynamics(model, planar2Trig(q), qd, M, coriolis, gravity);
  return planar2Solve(M, tau - coriolis - gravity - frictionTorque(model.params, qd));
}

bool planar2Structure(const Model<2>& m) {
  return m.joint_rotation[0] == Mat3::Identity() && m.joint_origin[0] == Vec3::Zero() &&
         m.joint_rotation[1] == Mat3::Identity() && onXAxis(m.joint_origin[1]) &&
         onXAxis(m.tool);
}

}  // namespace

// The closed-form kernels are written for their arm's number of joints; which one runs is the
// model's structure (data). `if constexpr` below only keeps a 3-joint kernel from being compiled
// for a 2-joint model and the other way round.
template <int N>
ArmStructure structureOf(const Model<N>& model) {
  for (int i = 0; i < N; ++i)
    if (!onXAxis(model.body_com[i]) || !isDiagonal(model.body_inertia[i]))
      return ArmStructure::general;
  if constexpr (N == 3) {
    if (elbow3Structure(model)) return ArmStructure::elbow3;
  } else if constexpr (N == 2) {
    if (planar2Structure(model)) return ArmStructure::planar2;
  }
  return ArmStructure::general;
}

template <int N>
bool hasClosedForm(const Model<N>& model) {
  return structureOf(model) != ArmStructure::general;
}

template <int N>
void computeArmTermsGeneric(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                            ArmTerms<N>& out) {
  out.x = toolPosition(model, q);
  out.J = toolJacobian(model, q);
  out.Jdot_qd = toolJdotQd(model, q, qd);
  out.M = massMatrix(model, q);
  out.gravity = gravityTorque(model, q);
  // C q̇ directly (RNEA without gravity at q̈ = 0), not bias − G, which would lose C q̇ to
  // cancellation when the gravity term dominates.
  out.coriolis = inverseDynamicsNoGravity(model, q, qd, Vec<N>::Zero().eval());
}

template <int N>
void computeArmTerms(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, ArmTerms<N>& out) {
  if (model.closed_form) {
    if constexpr (N == 3) {
      if (model.structure == ArmStructure::elbow3) return elbow3Terms(model, q, qd, out);
    } else if constexpr (N == 2) {
      if (model.structure == ArmStructure::planar2) return planar2Terms(model, q, qd, out);
    }
  }
  computeArmTermsGeneric(model, q, qd, out);
}

template <int N>
Vec<N> forwardDynamicsFast(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                           const Vec<N>& tau) {
  if (model.closed_form) {
    if constexpr (N == 3) {
      if (model.structure == ArmStructure::elbow3)
        return elbow3ForwardDynamics(model, q, qd, tau);
    } else if constexpr (N == 2) {
      if (model.structure == ArmStructure::planar2)
        return planar2ForwardDynamics(model, q, qd, tau);
    }
  }
  return forwardDynamics(model, q, qd, tau);
}

template <int N>
Vec<N> solveMassMatrix(const Model<N>& model, const Mat<N>& M, const Vec<N>& r) {
  if (model.closed_form) {
    if constexpr (N == 3) {
      if (model.structure == ArmStructure::elbow3) return elbow3Solve(M, r);
    } else if constexpr (N == 2) {
      if (model.structure == ArmStructure::planar2) return planar2Solve(M, r);
    }
  }
  return M.llt().solve(r);
}

template <int N>
Vec<N> accelerationFromTerms(const Model<N>& model, const ArmTerms<N>& terms, const Vec<N>& qd,
                             const Vec<N>& tau) {
  return solveMassMatrix(model, terms.M,
                         Vec<N>(tau - terms.coriolis - terms.gravity -
                                frictionTorque(model.params, qd)));
}

#define IMPNAV_INSTANTIATE(N)                                                                     \
  template bool hasClosedForm(const Model<N>&);                                                   \
  template ArmStructure structureOf(const Model<N>&);                                             \
  template void computeArmTerms(const Model<N>&, const Vec<N>&, const Vec<N>&, ArmTerms<N>&);     \
  template void computeArmTermsGeneric(const Model<N>&, const Vec<N>&, const Vec<N>&,             \
                                       ArmTerms<N>&);                                             \
  template Vec<N> forwardDynamicsFast(const Model<N>&, const Vec<N>&, const Vec<N>&, const Vec<N>&); \
  template Vec<N> solveMassMatrix(const Model<N>&, const Mat<N>&, const Vec<N>&);                 \
  template Vec<N> accelerationFromTerms(const Model<N>&, const ArmTerms<N>&, const Vec<N>&,       \
                                        const Vec<N>&);
IMPNAV_INSTANTIATE(2)
IMPNAV_INSTANTIATE(3)
#undef IMPNAV_INSTANTIATE

}  // namespace impnav
