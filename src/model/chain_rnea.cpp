#include "impnav/model/chain_rnea.hpp"

#include "chain_recursion.hpp"

namespace impnav {
namespace {

// Backward pass: the force f and moment n (about the body origin) that body i-1 exerts on the
// bodies i .. n-1, projected on joint i.
void backwardPass(const Chain& chain, ChainData& d, ChainVec& tau) {
  Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero();
  for (int i = chain.dof - 1; i >= 0; --i) {
    const ChainBody& b = chain.bodies[i];
    const Vec3 rc = d.com[i] - d.p[i];
    const Vec3& w = d.w[i];
    const Vec3 ac = d.vd[i] + d.wd[i].cross(rc) + w.cross(w.cross(rc));
    const Mat3 I = d.R[i] * b.inertia * d.R[i].transpose();
    const Vec3 F = b.mass * ac;
    const Vec3 N = I * d.wd[i] + w.cross(I * w);
    Vec3 n = N + rc.cross(F) + n_next;
    if (i + 1 < chain.dof) n += (d.p[i + 1] - d.p[i]).cross(f_next);
    const Vec3 f = F + f_next;
    tau[i] = chain.joints[i].type == ChainJointType::prismatic ? d.axis[i].dot(f)
                                                               : d.axis[i].dot(n);
    d.f[i] = f;
    d.n[i] = n;
    f_next = f;
    n_next = n;
  }
}

}  // namespace

void chainInverseDynamics(const Chain& chain, ChainData& d, const ChainVec& qd,
                          const ChainVec& qdd, ChainVec& tau) {
  detail::chainForwardPass(chain, d, qd, &qdd, -chain.gravity);
  backwardPass(chain, d, tau);
}

void chainBias(const Chain& chain, ChainData& d, const ChainVec& qd) {
  detail::chainForwardPass(chain, d, qd, nullptr, -chain.gravity);
  backwardPass(chain, d, d.bias);
}

}  // namespace impnav
