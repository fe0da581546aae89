#include "impnav/model/chain_kinematics.hpp"

#include "chain_recursion.hpp"

namespace impnav {

void chainKinematics(const Chain& chain, ChainData& d, const ChainVec& q) {
  d.q = q;
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < chain.dof; ++i) {
    const ChainJoint& j = chain.joints[i];
    p = p + R * j.origin;
    R = R * j.rotation;
    if (j.type == ChainJointType::prismatic) {
      p = p + q[i] * (R * j.axis);
    } else {
      R = R * Eigen::AngleAxisd(q[i], j.axis).toRotationMatrix();
    }
    d.R[i] = R;
    d.p[i] = p;
    d.axis[i] = R * j.axis;
    d.com[i] = p + R * chain.bodies[i].com;
  }
  d.tool_R = R * chain.tool_rotation;
  d.tool_p = p + R * chain.tool_origin;
}

void chainJacobians(const Chain& chain, ChainData& d) {
  for (int i = 0; i < chain.dof; ++i) {
    const Vec3& s = d.axis[i];
    if (chain.joints[i].type == ChainJointType::prismatic) {
      d.J.col(i) = s;
      d.Jr.col(i).setZero();
    } else {
      d.J.col(i) = s.cross(d.tool_p - d.p[i]);
      d.Jr.col(i) = s;
    }
  }
}

void chainPointJacobian(const Chain& chain, const ChainData& d, int body, const Vec3& point,
                        ChainJacobian& Jp) {
  Jp.setZero(3, chain.dof);
  for (int i = 0; i <= body && i < chain.dof; ++i) {
    const Vec3& s = d.axis[i];
    if (chain.joints[i].type == ChainJointType::prismatic) Jp.col(i) = s;
    else Jp.col(i) = s.cross(point - d.p[i]);
  }
}

void chainJdotQd(const Chain& chain, ChainData& d, const ChainVec& qd) {
  detail::chainForwardPass(chain, d, qd, nullptr, Vec3::Zero());
  const int k = chain.dof - 1;
  const Vec3 r = d.tool_p - d.p[k];
  d.Jdot_qd = d.vd[k] + d.wd[k].cross(r) + d.w[k].cross(d.w[k].cross(r));
  d.Jrdot_qd = d.wd[k];
}

}  // namespace impnav
