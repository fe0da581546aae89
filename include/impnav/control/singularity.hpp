// A damped inverse of the tool Jacobian that stays bounded through singularities.
//
// Damped least squares with a variable damping factor (Nakamura & Hanafusa 1986; Maciejewski &
// Klein 1988): with σmin the smallest singular value of J,
//   λ² = 0                         if σmin ≥ ε   (the exact inverse: J# = J⁻¹)
//   λ² = λmax² (1 − (σmin/ε)²)     if σmin < ε
//   J# v = Jᵀ (J Jᵀ + λ² I)⁻¹ v
// so that ‖J#‖ ≤ max(1/ε, 1/(2 λmax)) everywhere and no determinant is ever divided by.
// elbow3 is singular at q3 = 0 (stretched, also its joint limit) and with the tool on the base
// axis; planar2 at q2 = 0, ±π. Defaults: ε = λmax = 0.02 m/rad (SingularityParams), so
// ‖J#‖ ≤ 50 rad/m: wide enough that an arm falling through its stretched pose at ~8 rad/s (the
// ungravity-compensated Fig. 5.0.7 run) gets bounded torques, narrow enough that straight-line
// tracking elsewhere is exact.
//
// Damping alone cannot leave a singularity: at σmin = 0 neither J# nor Jᵀ passes any force along
// the singular direction (a stretched arm cannot be pulled in by a force along it). So inside the
// damped region the controller adds a joint acceleration along the gradient of det J, toward the
// side of the thesis' inverse-kinematics branch (det J > 0 for both arms: elbow3 q3 < 0, planar2
// q2 > 0), scaled by (1 − σmin/ε) and by the commanded force, |F| / (L_total) [rad/s²]. It fades
// out at the edge of the damped region, so normal tracking is exact.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "impnav/control/params.hpp"
#include "impnav/core/types.hpp"

namespace impnav {

template <int N>
struct DampedInverse {
  Mat<N> inverse;        // J# (N x N) [rad/m]: J⁻¹, or the damped Jᵀ (J Jᵀ + λ² I)⁻¹
  double sigma_min = 0;  // smallest singular value of J, or a lower bound ≥ ε when that
                         // already shows J is regular [m/rad]
  double lambda2 = 0;    // λ² [m²/rad²]; 0 = exact inverse

  DampedInverse(const Mat<N>& J, const SingularityParams& p) {
    // Cheap test first: σmin ≥ |det J| / ‖J‖_F^(N−1) (the other singular values are ≤ ‖J‖_F),
    // so far from singularities the eigenvalue solve is skipped. sigma_min then holds the bound.
    const double fro = J.norm();
    const double det = J.determinant();
    double bound = std::abs(det);
    for (int i = 1; i < N; ++i) bound /= std::max(fro, 1e-300);
    if (bound >= p.threshold) {
      sigma_min = bound;
      inverse = J.inverse();  // fixed-size cofactor inverse; |det J| is bounded away from 0 here
      return;
    }
    const Mat<N> JJt = J * J.transpose();
    Eigen::SelfAdjointEigenSolver<Mat<N>> eig;
    eig.computeDirect(JJt, Eigen::EigenvaluesOnly);
    sigma_min = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
    if (sigma_min < p.threshold) {
      const double r = sigma_min / p.threshold;
      lambda2 = p.max_damping * p.max_damping * (1.0 - r * r);
    }
    if (lambda2 > 0.0)
      inverse = J.transpose() * (JJt + lambda2 * Mat<N>::Identity()).llt().solve(Mat<N>::Identity());
    else
      inverse = J.inverse();  // σmin ≥ ε: as regular as in the cheap branch
  }

  bool damped() const { return lambda2 > 0.0; }

  // J# v: joint increment for the task-space vector v.
  Vec<N> solve(const Vec<N>& v) const { return inverse * v; }
};

// ∇_q det J(q) by central differences (only evaluated inside the damped region).
template <int N, class JacobianFn>
Vec<N> detJacobianGradient(const Vec<N>& q, JacobianFn&& jacobian) {
  constexpr double h = 1e-6;
  Vec<N> g;
  for (int i = 0; i < N; ++i) {
    Vec<N> qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    g[i] = (jacobian(qp).determinant() - jacobian(qm).determinant()) / (2.0 * h);
  }
  return g;
}

}  // namespace impnav
