// MJCF of a loaded Chain (chain.hpp), for running MuJoCo on exactly the arm impnav loaded (the
// benchmarks' BM_MjStep_panda): one body per chain body at its joint frame, the joint's axis,
// the body's mass, COM and full inertia, a site "tool" at the tool frame. Contacts, constraints
// (joint limits) and passive forces are off; no damping or armature. Free of GoogleTest.
#pragma once

#include <iomanip>
#include <sstream>
#include <string>

#include <Eigen/Geometry>

#include "impnav/model/chain.hpp"

namespace impnav::testsupport {

inline std::string mjcfOfChain(const Chain& c) {
  std::ostringstream x;
  x << std::setprecision(17);
  auto v3 = [&](const Vec3& v) { x << v.x() << ' ' << v.y() << ' ' << v.z(); };
  auto quat = [&](const Mat3& R) {
    const Eigen::Quaterniond q(R);
    x << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  };
  x << "<mujoco model=\"chain\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
    << "<option timestep=\"0.001\" gravity=\"";
  v3(c.gravity);
  x << "\">\n<flag contact=\"disable\" constraint=\"disable\" passive=\"disable\"/>\n</option>\n"
    << "<worldbody>\n";
  for (int i = 0; i < c.dof; ++i) {
    const ChainJoint& j = c.joints[i];
    const ChainBody& b = c.bodies[i];
    x << "<body name=\"b" << i << "\" pos=\"";
    v3(j.origin);
    x << "\" quat=\"";
    quat(j.rotation);
    x << "\">\n<joint name=\"j" << i << "\" type=\""
      << (j.type == ChainJointType::prismatic ? "slide" : "hinge") << "\" axis=\"";
    v3(j.axis);
    x << "\" damping=\"0\" armature=\"0\" frictionloss=\"0\"/>\n<inertial pos=\"";
    v3(b.com);
    const Mat3& I = b.inertia;
    x << "\" mass=\"" << b.mass << "\" fullinertia=\"" << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2)
      << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2) << "\"/>\n";
  }
  x << "<site name=\"tool\" pos=\"";
  v3(c.tool_origin);
  x << "\" quat=\"";
  quat(c.tool_rotation);
  x << "\"/>\n";
  for (int i = 0; i < c.dof; ++i) x << "</body>\n";
  x << "</worldbody>\n</mujoco>\n";
  return x.str();
}

}  // namespace impnav::testsupport
