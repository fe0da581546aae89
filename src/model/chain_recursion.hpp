// The forward velocity/acceleration pass shared by chain_rnea.cpp and chain_kinematics.cpp
// (internal). World-frame quantities of body i: angular velocity w, angular acceleration wd and
// the linear acceleration vd of its origin, for joint rates q̇, accelerations q̈ (nullptr = 0) and
// base acceleration a0 (−g for inverse dynamics, 0 for J̇ q̇).
#pragma once

#include "impnav/model/chain.hpp"

namespace impnav::detail {

inline void chainForwardPass(const Chain& chain, ChainData& d, const ChainVec& qd,
                             const ChainVec* qdd, const Vec3& a0) {
  Vec3 w = Vec3::Zero(), wd = Vec3::Zero(), a = a0, o = Vec3::Zero();
  for (int i = 0; i < chain.dof; ++i) {
    const Vec3& s = d.axis[i];
    const Vec3 r = d.p[i] - o;
    Vec3 ai = a + wd.cross(r) + w.cross(w.cross(r));
    const double acc = qdd ? (*qdd)[i] : 0.0;
    if (chain.joints[i].type == ChainJointType::prismatic) {
      ai += 2.0 * qd[i] * w.cross(s) + acc * s;
    } else {
      wd = wd + qd[i] * w.cross(s) + acc * s;
      w = w + qd[i] * s;
    }
    d.w[i] = w;
    d.wd[i] = wd;
    d.vd[i] = ai;
    a = ai;
    o = d.p[i];
  }
}

}  // namespace impnav::detail
