#include "impnav/model/link_tree.hpp"

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "impnav/core/error.hpp"

namespace impnav {
namespace {

// Names come from the file: a control byte in one must not break the one-line message.
[[noreturn]] void fail(const LinkTree& t, const std::string& what) {
  std::string m = fmt::format("{}: {}", t.source, what);
  for (char& c : m)
    if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
  throw Error(m);
}

std::string vecText(const Vec3& v) { return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z()); }

bool absurd(const Vec3& v) { return !v.allFinite() || v.cwiseAbs().maxCoeff() > kMaxLength; }

bool movable(TreeJointType t) {
  return t == TreeJointType::revolute || t == TreeJointType::continuous ||
         t == TreeJointType::prismatic;
}

const char* typeName(TreeJointType t) {
  switch (t) {
    case TreeJointType::fixed: return "fixed";
    case TreeJointType::revolute: return "revolute";
    case TreeJointType::continuous: return "continuous";
    case TreeJointType::prismatic: return "prismatic";
    case TreeJointType::floating: return "floating";
    case TreeJointType::planar: return "planar";
    case TreeJointType::ball: return "ball";
  }
  return "?";
}

void checkLink(const LinkTree& t, const TreeLink& l) {
  const std::string where = fmt::format("link '{}'", l.name);
  if (!std::isfinite(l.mass)) fail(t, where + ": mass is not a finite number");
  if (l.mass < 0.0) fail(t, fmt::format("{}: mass is negative ({} kg)", where, l.mass));
  if (l.mass > kMaxMass) fail(t, fmt::format("{}: mass {} kg is absurd (> {:g} kg)", where, l.mass, kMaxMass));
  if (absurd(l.com))
    fail(t, fmt::format("{}: centre of mass {} is not finite or more than 1 km away", where,
                        vecText(l.com)));
  if (!l.inertia.allFinite()) fail(t, where + ": inertia is not finite");
  if (l.inertia.cwiseAbs().maxCoeff() > kMaxMass * kMaxLength * kMaxLength)
    fail(t, fmt::format("{}: inertia is absurd (an entry beyond {:g} kg m^2)", where,
                        kMaxMass * kMaxLength * kMaxLength));
  if (l.mass > 0.0 || !l.inertia.isZero(0.0)) {
    const Mat3 sym = 0.5 * (l.inertia + l.inertia.transpose());
    const Eigen::SelfAdjointEigenSolver<Mat3> es(sym, Eigen::EigenvaluesOnly);
    const Vec3 ev = es.eigenvalues();  // ascending
    if (!(ev[0] > 0.0))
      fail(t, fmt::format("{}: inertia is not positive definite (principal moments {:g}, {:g}, {:g} kg m^2)",
                          where, ev[0], ev[1], ev[2]));
    if (ev[0] + ev[1] < ev[2] * (1.0 - 1e-9))
      fail(t, fmt::format("{}: inertia violates the triangle inequality (principal moments "
                          "{:g} + {:g} < {:g} kg m^2)",
                          where, ev[0], ev[1], ev[2]));
  }
  for (const ChainShape& s : l.shapes) {
    const bool ok = std::isfinite(s.radius) && s.radius >= 0.0 && s.radius <= kMaxLength &&
                    std::isfinite(s.length) && s.length >= 0.0 && s.length <= kMaxLength &&
                    s.size.allFinite() && (s.size.array() >= 0.0).all() &&
                    s.size.maxCoeff() <= kMaxLength && !absurd(s.origin) && s.rotation.allFinite();
    if (!ok) fail(t, where + ": a collision shape has a negative, non-finite or absurd size or pose");
  }
}

void checkJoint(const LinkTree& t, const TreeJoint& j) {
  const std::string where = fmt::format("joint '{}'", j.name);
  if (!movable(j.type) && j.type != TreeJointType::fixed)
    fail(t, fmt::format("{}: type '{}' cannot be part of a serial chain (revolute, continuous, "
                        "prismatic or fixed)", where, typeName(j.type)));
  if (absurd(j.origin))
    fail(t, fmt::format("{}: origin {} is not finite or more than 1 km away", where, vecText(j.origin)));
  if (!j.rotation.allFinite()) fail(t, where + ": origin rotation (rpy) is not finite");
  if (!movable(j.type)) return;
  if (!j.axis.allFinite()) fail(t, where + ": axis is not finite");
  if (!(j.axis.norm() > 1e-12)) fail(t, where + ": axis is zero");
  if (j.type != TreeJointType::continuous) {
    if (std::isnan(j.lower) || std::isnan(j.upper)) fail(t, where + ": limits are not numbers");
    if (j.lower > j.upper)
      fail(t, fmt::format("{}: limits are reversed (lower {} > upper {})", where, j.lower, j.upper));
    if (j.lower == j.upper)
      fail(t, fmt::format("{}: limits leave no motion (lower = upper = {})", where, j.lower));
    if (std::abs(j.lower) > kMaxLength || std::abs(j.upper) > kMaxLength)
      fail(t, fmt::format("{}: limits [{}, {}] are absurd", where, j.lower, j.upper));
  }
  if (std::isnan(j.velocity) || !(j.velocity > 0.0))
    fail(t, fmt::format("{}: velocity limit must be > 0, got {}", where, j.velocity));
  if (std::isnan(j.effort) || !(j.effort > 0.0))
    fail(t, fmt::format("{}: effort limit must be > 0, got {}", where, j.effort));
  for (double v : {j.damping, j.friction, j.armature})
    if (!std::isfinite(v) || v < 0.0 || v > kMaxMass)
      fail(t, fmt::format("{}: damping, friction and armature must be finite and >= 0", where));
}

std::string someNames(const std::vector<std::string>& names) {
  constexpr std::size_t kMax = 12;
  std::vector<std::string> shown(names.begin(), names.begin() + std::min(names.size(), kMax));
  std::string s = fmt::format("{}", fmt::join(shown, ", "));
  if (names.size() > kMax) s += fmt::format(", ... ({} in all)", names.size());
  return s;
}

// Mass, first moment and inertia about the body origin, accumulated while links are welded on.
struct MassSum {
  double m = 0.0;
  Vec3 mc = Vec3::Zero();
  Mat3 Io = Mat3::Zero();
  void add(double mass, const Vec3& c, const Mat3& Ic) {
    m += mass;
    mc += mass * c;
    Io += Ic + mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
  }
};

}  // namespace

Chain buildChain(const LinkTree& t, const ChainOptions& options) {
  if (t.links.empty()) fail(t, "the file defines no link");
  std::map<std::string, int> index;
  for (int i = 0; i < static_cast<int>(t.links.size()); ++i) {
    if (!index.emplace(t.links[i].name, i).second)
      fail(t, fmt::format("link '{}' is defined twice", t.links[i].name));
    checkLink(t, t.links[i]);
  }
  const int nl = static_cast<int>(t.links.size());
  std::vector<int> parent_joint(nl, -1);
  std::vector<std::vector<int>> child_joints(nl);
  for (int k = 0; k < static_cast<int>(t.joints.size()); ++k) {
    const TreeJoint& j = t.joints[k];
    const auto p = index.find(j.parent), c = index.find(j.child);
    if (p == index.end())
      fail(t, fmt::format("joint '{}': parent link '{}' is not defined", j.name, j.parent));
    if (c == index.end())
      fail(t, fmt::format("joint '{}': child link '{}' is not defined", j.name, j.child));
    if (parent_joint[c->second] >= 0)
      fail(t, fmt::format("link '{}' has two parents (joints '{}' and '{}')", j.child,
                          t.joints[parent_joint[c->second]].name, j.name));
    checkJoint(t, j);
    parent_joint[c->second] = k;
    child_joints[p->second].push_back(k);
  }
  std::vector<std::string> roots;
  for (int i = 0; i < nl; ++i)
    if (parent_joint[i] < 0) roots.push_back(t.links[i].name);
  if (roots.empty()) fail(t, "no root link: the joints form a cycle");
  if (roots.size() > 1)
    fail(t, fmt::format("links {} have no parent joint (a tree has one root): a joint is missing",
                        someNames(roots)));
  const int root = index.at(roots.front());

  // Reachability from the root (a cycle elsewhere leaves links unreached).
  std::vector<int> order;  // links in depth-first order from the root
  {
    std::vector<int> stack{root};
    while (!stack.empty()) {
      const int l = stack.back();
      stack.pop_back();
      order.push_back(l);
      for (auto it = child_joints[l].rbegin(); it != child_joints[l].rend(); ++it)
        stack.push_back(index.at(t.joints[*it].child));
    }
    if (static_cast<int>(order.size()) != nl) {
      std::vector<bool> seen(nl, false);
      for (int l : order) seen[l] = true;
      for (int i = 0; i < nl; ++i)
        if (!seen[i])
          fail(t, fmt::format("link '{}' is not connected to the root '{}' (the joints form a cycle)",
                              t.links[i].name, t.links[root].name));
    }
  }

  int tool = -1;
  if (!options.tool.empty()) {
    const auto it = index.find(options.tool);
    if (it == index.end()) {
      std::vector<std::string> names;
      for (const TreeLink& l : t.links) names.push_back(l.name);
      fail(t, fmt::format("no link '{}' for the tool (links: {})", options.tool, someNames(names)));
    }
    tool = it->second;
  } else {
    std::vector<std::string> ends;
    for (int i = 0; i < nl; ++i)
      if (child_joints[i].empty()) ends.push_back(t.links[i].name);
    if (ends.size() != 1)
      fail(t, fmt::format("the tree has {} end links ({}): say which is the tool (tool: LINK, "
                          "--tool LINK)", ends.size(), someNames(ends)));
    tool = index.at(ends.front());
  }

  // The root -> tool path and its movable joints, in order.
  std::vector<int> path;  // joint indices, root first
  for (int l = tool; parent_joint[l] >= 0; l = index.at(t.joints[parent_joint[l]].parent))
    path.insert(path.begin(), parent_joint[l]);
  std::vector<int> body_of_joint(t.joints.size(), -1);
  int dof = 0;
  for (int k : path)
    if (movable(t.joints[k].type)) body_of_joint[k] = dof++;
  if (dof == 0)
    fail(t, fmt::format("no movable joint between the root '{}' and the tool '{}'",
                        t.links[root].name, t.links[tool].name));
  if (dof > kMaxChainJoints)
    fail(t, fmt::format("the chain from '{}' to '{}' has {} movable joints; impnav takes 1 to {}",
                        t.links[root].name, t.links[tool].name, dof, kMaxChainJoints));

  Chain chain;
  chain.source = t.source;
  chain.base_link = t.links[root].name;
  chain.tool_link = t.links[tool].name;
  chain.dof = dof;
  chain.gravity = options.gravity ? *options.gravity
                                  : (t.gravity ? *t.gravity : Vec3(0.0, 0.0, -9.81));
  std::vector<MassSum> mass(dof);

  // Every link's owner (the body it moves with; -1 = base) and its pose in the owner's frame.
  std::vector<int> owner(nl, -1);
  std::vector<Mat3> Rl(nl, Mat3::Identity());
  std::vector<Vec3> pl(nl, Vec3::Zero());
  for (int l : order) {  // parents come before children
    if (parent_joint[l] >= 0) {
      const TreeJoint& j = t.joints[parent_joint[l]];
      const int p = index.at(j.parent);
      const Mat3 R = Rl[p] * j.rotation;
      const Vec3 o = pl[p] + Rl[p] * j.origin;
      const int k = body_of_joint[parent_joint[l]];
      if (k >= 0) {
        ChainJoint& cj = chain.joints[k];
        cj.name = j.name;
        cj.type = j.type == TreeJointType::prismatic    ? ChainJointType::prismatic
                  : j.type == TreeJointType::continuous ? ChainJointType::continuous
                                                        : ChainJointType::revolute;
        cj.rotation = R;
        cj.origin = o;
        cj.axis = j.axis.normalized();
        if (j.type != TreeJointType::continuous) {
          cj.q_min = j.lower;
          cj.q_max = j.upper;
        }
        cj.velocity_limit = j.velocity;
        cj.effort_limit = j.effort;
        cj.viscous = j.damping;
        cj.coulomb = j.friction;
        cj.armature = j.armature;
        chain.bodies[k].name = t.links[l].name;
        owner[l] = k;
      } else {
        owner[l] = owner[p];
        Rl[l] = R;
        pl[l] = o;
        if (owner[l] >= 0)
          chain.bodies[owner[l]].welded.push_back(t.links[l].name);
        else
          chain.base_welded.push_back(t.links[l].name);
      }
    }
    const TreeLink& link = t.links[l];
    if (owner[l] >= 0 && link.mass > 0.0)
      mass[owner[l]].add(link.mass, pl[l] + Rl[l] * link.com,
                         Rl[l] * link.inertia * Rl[l].transpose());
    for (ChainShape s : link.shapes) {
      s.body = owner[l];
      s.link = link.name;
      s.origin = pl[l] + Rl[l] * s.origin;
      s.rotation = Rl[l] * s.rotation;
      chain.shapes.push_back(s);
    }
  }
  chain.tool_rotation = Rl[tool];
  chain.tool_origin = pl[tool];
  for (int k = 0; k < dof; ++k) {
    ChainBody& b = chain.bodies[k];
    const MassSum& s = mass[k];
    b.mass = s.m;
    if (s.m > 0.0) {
      b.com = s.mc / s.m;
      b.inertia = s.Io - s.m * (b.com.squaredNorm() * Mat3::Identity() - b.com * b.com.transpose());
      b.inertia = 0.5 * (b.inertia + b.inertia.transpose());
    }
  }
  checkChain(chain);
  return chain;
}

}  // namespace impnav
