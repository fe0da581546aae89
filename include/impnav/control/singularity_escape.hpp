// The way out of a singularity: inside the damped region of the Jacobian's inverse
// (singularity.hpp) damping alone cannot leave it, so the controller adds a joint acceleration
// along the gradient of det J, toward the thesis' inverse-kinematics branch (det J > 0),
//   q̈_escape = (1 − σmin/ε) |F| / (L_total |∇ det J|) ∇ det J        [rad/s²]
// applied through the controller's inertia model (s M, or M when `inertia: none`):
//   τ += s M q̈_escape.
// It fades out at the edge of the damped region (σmin = ε), so normal tracking is exact.
// L_total is the arm's reach, Model::reach, computed once by buildModel. Allocates nothing.
#pragma once

#include "impnav/control/params.hpp"
#include "impnav/control/singularity.hpp"
#include "impnav/core/types.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"

namespace impnav {

// Adds the escape torque to `tau` when the inverse is damped and the escape is on
// (`controller.singularity.escape`); else leaves `tau` untouched (to the bit).
template <int N>
void addSingularityEscape(const Model<N>& model, const ControllerParams& p,
                          const DampedInverse<N>& Jinv, const Mat<N>& M, const Vec<N>& q,
                          const Vec<N>& F, Vec<N>& tau) {
  if (!Jinv.damped() || !p.singularity.escape) return;
  const Vec<N> grad =
      detJacobianGradient<N>(q, [&](const Vec<N>& qq) { return toolJacobian(model, qq); });
  const double gn = grad.norm();
  if (!(gn > 0.0 && model.reach > 0.0)) return;
  const double fade = 1.0 - Jinv.sigma_min / p.singularity.threshold;
  const Vec<N> qdd_escape = (fade * F.norm() / model.reach / gn) * grad;
  const double s = p.compensation.inertia_identity ? 1.0 : p.compensation.inertia_scale;
  tau += s * (M * qdd_escape);
}

}  // namespace impnav
