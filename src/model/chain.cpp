#include "impnav/model/chain.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "impnav/core/error.hpp"

namespace impnav {
namespace {

[[noreturn]] void fail(const Chain& chain, const std::string& what) {
  std::string m = chain.source.empty() ? what : fmt::format("{}: {}", chain.source, what);
  for (char& c : m)
    if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';  // names come from files
  throw Error(m);
}

Mat3 shiftInertia(double mass, const Vec3& d) {
  return mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
}

}  // namespace

const char* toString(ChainJointType type) {
  switch (type) {
    case ChainJointType::revolute: return "revolute";
    case ChainJointType::continuous: return "continuous";
    case ChainJointType::prismatic: return "prismatic";
  }
  return "?";
}

ChainData makeChainData(const Chain& chain) {
  const int n = chain.dof;
  ChainData d;
  d.dof = n;
  d.q = ChainVec::Zero(n);
  d.J = ChainJacobian::Zero(3, n);
  d.Jr = ChainJacobian::Zero(3, n);
  d.M = ChainMat::Zero(n, n);
  d.bias = ChainVec::Zero(n);
  d.qdd = ChainVec::Zero(n);
  d.llt.compute(ChainMat::Identity(n, n));
  return d;
}

void checkChain(const Chain& chain) {
  if (chain.dof < 1 || chain.dof > kMaxChainJoints)
    fail(chain, fmt::format("the chain from '{}' to '{}' has {} movable joints; impnav takes 1 to {}",
                            chain.base_link, chain.tool_link, chain.dof, kMaxChainJoints));
  for (int i = 0; i < chain.dof; ++i) {
    const ChainJoint& j = chain.joints[i];
    const ChainBody& b = chain.bodies[i];
    if (!j.origin.allFinite() || !j.rotation.allFinite())
      fail(chain, fmt::format("joint '{}': origin is not finite", j.name));
    if (!j.axis.allFinite() || std::abs(j.axis.norm() - 1.0) > 1e-9)
      fail(chain, fmt::format("joint '{}': axis must be a unit vector", j.name));
    if (std::isnan(j.q_min) || std::isnan(j.q_max) || !(j.q_min < j.q_max))
      fail(chain, fmt::format("joint '{}': limits must satisfy lower < upper, got [{}, {}]", j.name,
                              j.q_min, j.q_max));
    if (!(j.velocity_limit > 0.0) || !(j.effort_limit > 0.0))
      fail(chain, fmt::format("joint '{}': velocity and effort limits must be > 0", j.name));
    if (!std::isfinite(j.viscous) || j.viscous < 0.0 || !std::isfinite(j.coulomb) ||
        j.coulomb < 0.0 || !std::isfinite(j.armature) || j.armature < 0.0)
      fail(chain, fmt::format("joint '{}': friction and armature must be finite and >= 0", j.name));
    if (!std::isfinite(b.mass) || !(b.mass > 0.0))
      fail(chain, fmt::format("link '{}' moves alone (joint '{}') but its mass is {} kg; it must be > 0",
                              b.name, j.name, b.mass));
    if (!b.com.allFinite() || !b.inertia.allFinite())
      fail(chain, fmt::format("link '{}': centre of mass or inertia is not finite", b.name));
  }
  if (!chain.tool_origin.allFinite() || !chain.tool_rotation.allFinite())
    fail(chain, fmt::format("tool link '{}': frame is not finite", chain.tool_link));
  if (!chain.gravity.allFinite()) fail(chain, "gravity must be finite");
}

void addPointMassToLastBody(Chain& chain, double mass, const Vec3& point) {
  if (!(mass > 0.0)) return;
  ChainBody& b = chain.bodies[chain.dof - 1];
  const double mt = b.mass + mass;
  const Vec3 c = (b.mass * b.com + mass * point) / mt;
  b.inertia += shiftInertia(b.mass, b.com - c) + shiftInertia(mass, point - c);
  b.mass = mt;
  b.com = c;
}

}  // namespace impnav
