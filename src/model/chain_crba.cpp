#include "impnav/model/chain_crba.hpp"

namespace impnav {
namespace {

Mat3 shift(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

}  // namespace

// World-frame composite bodies: C_i = bodies i .. n-1 with mass mc, COM cc and inertia Ic about
// cc. A unit q̈_i (no velocity, no gravity) moves C_i rigidly; the wrench that takes, as moment
// about joint j's origin, projected on joint j's axis, is M(j, i) for j <= i.
void chainMassMatrix(const Chain& chain, ChainData& d) {
  const int n = chain.dof;
  double mc = 0.0;
  Vec3 cc = Vec3::Zero();
  Mat3 Ic = Mat3::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const ChainBody& b = chain.bodies[i];
    const double m = mc + b.mass;
    const Vec3 c = (mc * cc + b.mass * d.com[i]) / m;
    Ic = Ic + shift(mc, cc - c) + d.R[i] * b.inertia * d.R[i].transpose() +
         shift(b.mass, d.com[i] - c);
    mc = m;
    cc = c;
    const Vec3& si = d.axis[i];
    Vec3 F, N;  // force, and moment about cc
    if (chain.joints[i].type == ChainJointType::prismatic) {
      F = mc * si;
      N.setZero();
    } else {
      F = mc * si.cross(cc - d.p[i]);
      N = Ic * si;
    }
    for (int j = i; j >= 0; --j) {
      const Vec3& sj = d.axis[j];
      const double v = chain.joints[j].type == ChainJointType::prismatic
                           ? sj.dot(F)
                           : sj.dot(N + (cc - d.p[j]).cross(F));
      d.M(j, i) = v;
      d.M(i, j) = v;
    }
    d.M(i, i) += chain.joints[i].armature;
  }
}

}  // namespace impnav
