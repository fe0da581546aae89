// Random serial arms for the chain tests, written out as URDF and as MJCF, with an independent
// first-principles evaluation (homogeneous transforms and per-body Jacobians, no recursion).
//
// An arm: links 0 (base) .. n on the path, joint i turning link i about a random unit axis at a
// random frame (random xyz, rpy); link i has a random mass, COM, and a full inertia tensor (random
// principal moments meeting the triangle inequality, turned by a random rotation) given in an
// inertial frame with random rpy. A fixed link "mid" sits between joints 2 and 3 (its mass is
// folded into body 2), a side link "side" hangs off link 1 by a revolute joint (welded at 0, its
// mass folded into body 1) and the tool link "tool" is fixed to link n at a random pose. Some
// joints are prismatic or continuous. Free of GoogleTest.
#pragma once

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "impnav/core/types.hpp"
#include "impnav/model/chain.hpp"
#include "impnav/model/link_tree.hpp"

namespace impnav::testsupport {

struct RandomLink {
  std::string name;
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Vec3 inertial_rpy = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // in the inertial frame (rotated by inertial_rpy)
};

struct RandomJoint {
  std::string name;
  std::string type;             // fixed | revolute | continuous | prismatic
  int parent = 0, child = 0;    // link indices; the child's index is larger
  Vec3 xyz = Vec3::Zero(), rpy = Vec3::Zero(), axis = Vec3::UnitZ();
  double lower = -3.0, upper = 3.0;
  bool on_path = true;          // false: welded at 0 by the loader
};

struct RandomArm {
  std::vector<RandomLink> links;    // parents before children
  std::vector<RandomJoint> joints;  // joints[k] has child link k + 1
  int dof = 0;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);
};

inline Mat3 rpyMatrix(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

inline RandomArm randomArm(std::mt19937& rng, int dof, bool with_extras = true,
                           bool with_prismatic = true) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 1.0);
  auto unit = [&] {
    Vec3 v;
    do v = Vec3(u(rng), u(rng), u(rng));
    while (v.norm() < 0.2);
    return Vec3(v.normalized());
  };
  auto vec = [&](double s) { return Vec3(s * u(rng), s * u(rng), s * u(rng)); };
  auto randomLink = [&](const std::string& name) {
    RandomLink l;
    l.name = name;
    l.mass = 0.2 + 3.0 * pos(rng);
    l.com = vec(0.15);
    l.inertial_rpy = vec(3.0);
    Vec3 p;  // principal moments with a + b > c for every ordering
    do p = Vec3(pos(rng), pos(rng), pos(rng)) * 0.05;
    while (p[0] + p[1] <= 1.05 * p[2] || p[1] + p[2] <= 1.05 * p[0] || p[0] + p[2] <= 1.05 * p[1]);
    const Mat3 Q = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                       .toRotationMatrix();
    l.inertia = Q * p.asDiagonal() * Q.transpose();
    return l;
  };
  RandomArm arm;
  arm.dof = dof;
  arm.gravity = Vec3(0.5 * u(rng), 0.5 * u(rng), -9.81);
  arm.links.push_back(RandomLink{"base", 0.0, Vec3::Zero(), Vec3::Zero(), Mat3::Zero()});
  int prev = 0;
  for (int i = 1; i <= dof; ++i) {
    if (with_extras && i == 3) {  // a fixed link on the path
      RandomLink mid = randomLink("mid");
      arm.links.push_back(mid);
      RandomJoint f;
      f.name = "mid_fixed";
      f.type = "fixed";
      f.parent = prev;
      f.child = static_cast<int>(arm.links.size()) - 1;
      f.xyz = vec(0.2);
      f.rpy = vec(3.0);
      arm.joints.push_back(f);
      prev = f.child;
    }
    arm.links.push_back(randomLink("link" + std::to_string(i)));
    RandomJoint j;
    j.name = "joint" + std::to_string(i);
    const double kind = 0.5 * (u(rng) + 1.0);
    j.type = (with_prismatic && kind < 0.15) ? "prismatic" : (kind < 0.3 ? "continuous" : "revolute");
    if (j.type == "prismatic") {
      j.lower = -0.5;
      j.upper = 0.5;
    }
    j.parent = prev;
    j.child = static_cast<int>(arm.links.size()) - 1;
    j.xyz = vec(0.3);
    j.rpy = vec(3.0);
    j.axis = unit();
    arm.joints.push_back(j);
    prev = j.child;
    if (with_extras && i == 1) {  // a side link, welded
      arm.links.push_back(randomLink("side"));
      RandomJoint s;
      s.name = "side_joint";
      s.type = "revolute";
      s.parent = prev;
      s.child = static_cast<int>(arm.links.size()) - 1;
      s.xyz = vec(0.2);
      s.rpy = vec(3.0);
      s.axis = unit();
      s.on_path = false;
      arm.joints.push_back(s);
    }
  }
  arm.links.push_back(RandomLink{"tool", 0.0, Vec3::Zero(), Vec3::Zero(), Mat3::Zero()});
  RandomJoint t;
  t.name = "tool_fixed";
  t.type = "fixed";
  t.parent = prev;
  t.child = static_cast<int>(arm.links.size()) - 1;
  t.xyz = vec(0.2);
  t.rpy = vec(3.0);
  arm.joints.push_back(t);
  return arm;
}

namespace detail {
inline std::string n17(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}
inline std::string v3(const Vec3& v) { return n17(v.x()) + " " + n17(v.y()) + " " + n17(v.z()); }
}  // namespace detail

inline std::string urdfOf(const RandomArm& arm) {
  using detail::n17;
  using detail::v3;
  std::string x = "<?xml version=\"1.0\"?>\n<robot name=\"random\">\n";
  for (const RandomLink& l : arm.links) {
    x += "<link name=\"" + l.name + "\">\n";
    if (l.mass > 0.0) {
      const Mat3& I = l.inertia;
      x += "<inertial><origin xyz=\"" + v3(l.com) + "\" rpy=\"" + v3(l.inertial_rpy) +
           "\"/><mass value=\"" + n17(l.mass) + "\"/><inertia ixx=\"" + n17(I(0, 0)) + "\" ixy=\"" +
           n17(I(0, 1)) + "\" ixz=\"" + n17(I(0, 2)) + "\" iyy=\"" + n17(I(1, 1)) + "\" iyz=\"" +
           n17(I(1, 2)) + "\" izz=\"" + n17(I(2, 2)) + "\"/></inertial>\n";
    }
    x += "</link>\n";
  }
  for (const RandomJoint& j : arm.joints) {
    x += "<joint name=\"" + j.name + "\" type=\"" + j.type + "\"><parent link=\"" +
         arm.links[j.parent].name + "\"/><child link=\"" + arm.links[j.child].name +
         "\"/><origin xyz=\"" + v3(j.xyz) + "\" rpy=\"" + v3(j.rpy) + "\"/>";
    if (j.type != "fixed") x += "<axis xyz=\"" + v3(j.axis) + "\"/>";
    if (j.type == "revolute" || j.type == "prismatic")
      x += "<limit lower=\"" + n17(j.lower) + "\" upper=\"" + n17(j.upper) +
           "\" effort=\"100\" velocity=\"5\"/>";
    x += "</joint>\n";
  }
  return x + "</robot>\n";
}

// MJCF of the same arm: the welded side joint is a body without a joint; no damping, armature,
// contacts or limits, as the comparison with impnav needs.
inline std::string mjcfOf(const RandomArm& arm) {
  using detail::n17;
  using detail::v3;
  std::vector<std::vector<int>> children(arm.links.size());
  std::vector<int> parent_joint(arm.links.size(), -1);
  for (int k = 0; k < static_cast<int>(arm.joints.size()); ++k) {
    children[arm.joints[k].parent].push_back(k);
    parent_joint[arm.joints[k].child] = k;
  }
  std::string x = "<mujoco model=\"random\">\n<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  x += "<option timestep=\"0.001\" gravity=\"" + v3(arm.gravity) + "\">\n";
  x += "<flag contact=\"disable\" constraint=\"disable\" passive=\"disable\" energy=\"enable\"/>\n";
  x += "</option>\n<worldbody>\n";
  // depth-first, recursive by an explicit lambda
  auto body = [&](auto&& self, int link) -> void {
    const RandomJoint& j = arm.joints[parent_joint[link]];
    const Eigen::Quaterniond q(rpyMatrix(j.rpy));
    const RandomLink& l = arm.links[link];
    x += "<body name=\"" + l.name + "\" pos=\"" + v3(j.xyz) + "\" quat=\"" + n17(q.w()) + " " +
         n17(q.x()) + " " + n17(q.y()) + " " + n17(q.z()) + "\">\n";
    if (j.on_path && j.type != "fixed")
      x += "<joint name=\"" + j.name + "\" type=\"" + (j.type == "prismatic" ? "slide" : "hinge") +
           "\" axis=\"" + v3(j.axis) +
           (j.type == "continuous" ? std::string()
                                   : "\" limited=\"true\" range=\"" + n17(j.lower) + " " + n17(j.upper)) +
           "\" damping=\"0\" armature=\"0\" frictionloss=\"0\"/>\n";
    if (l.mass > 0.0) {
      const Mat3 R = rpyMatrix(l.inertial_rpy);
      const Mat3 I = R * l.inertia * R.transpose();
      x += "<inertial pos=\"" + v3(l.com) + "\" mass=\"" + n17(l.mass) + "\" fullinertia=\"" +
           n17(I(0, 0)) + " " + n17(I(1, 1)) + " " + n17(I(2, 2)) + " " + n17(I(0, 1)) + " " +
           n17(I(0, 2)) + " " + n17(I(1, 2)) + "\"/>\n";
    }
    if (l.name == "tool") x += "<site name=\"tool\" pos=\"0 0 0\"/>\n";
    for (int k : children[link]) self(self, arm.joints[k].child);
    x += "</body>\n";
  };
  for (int k : children[0]) body(body, arm.joints[k].child);
  return x + "</worldbody>\n</mujoco>\n";
}

// First principles at q (dof): every link's pose by homogeneous transforms from the base, the
// side joint at 0; x, J, Jr of the tool link; M = Σ m Jvᵀ Jv + Jωᵀ I Jω over every massive link.
struct FirstPrinciples {
  Vec3 x;
  Mat3 R;
  Eigen::MatrixXd J, Jr, M;
  double potential = 0.0;  // −Σ m g · c [J]
};

inline FirstPrinciples firstPrinciples(const RandomArm& arm, const Eigen::VectorXd& q) {
  const int nl = static_cast<int>(arm.links.size());
  std::vector<Eigen::Isometry3d> T(nl, Eigen::Isometry3d::Identity());
  // ancestors: for every link, which path joints (dof index) move it, with that joint's axis
  // and origin in the world
  std::vector<std::vector<int>> movers(nl);
  std::vector<Vec3> axis(arm.dof), origin(arm.dof);
  std::vector<bool> prismatic(arm.dof, false);
  int k = 0;
  for (const RandomJoint& j : arm.joints) {
    Eigen::Isometry3d Tj = Eigen::Isometry3d::Identity();
    Tj.translate(j.xyz);
    Tj.rotate(rpyMatrix(j.rpy));
    Eigen::Isometry3d Tc = T[j.parent] * Tj;
    movers[j.child] = movers[j.parent];
    if (j.type != "fixed" && j.on_path) {
      axis[k] = Tc.linear() * j.axis.normalized();
      origin[k] = Tc.translation();
      prismatic[k] = j.type == "prismatic";
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (prismatic[k])
        motion.translate(q[k] * j.axis.normalized());
      else
        motion.rotate(Eigen::AngleAxisd(q[k], j.axis.normalized()));
      Tc = Tc * motion;
      movers[j.child].push_back(k);
      ++k;
    }
    T[j.child] = Tc;
  }
  auto jacobians = [&](int link, const Vec3& point, Eigen::MatrixXd& Jv, Eigen::MatrixXd& Jw) {
    Jv = Eigen::MatrixXd::Zero(3, arm.dof);
    Jw = Eigen::MatrixXd::Zero(3, arm.dof);
    for (int m : movers[link]) {
      if (prismatic[m]) {
        Jv.col(m) = axis[m];
      } else {
        Jv.col(m) = axis[m].cross(point - origin[m]);
        Jw.col(m) = axis[m];
      }
    }
  };
  FirstPrinciples out;
  const int tool = nl - 1;
  out.x = T[tool].translation();
  out.R = T[tool].linear();
  jacobians(tool, out.x, out.J, out.Jr);
  out.M = Eigen::MatrixXd::Zero(arm.dof, arm.dof);
  for (int l = 0; l < nl; ++l) {
    const RandomLink& link = arm.links[l];
    if (!(link.mass > 0.0) || movers[l].empty()) continue;
    const Vec3 c = T[l] * link.com;
    const Mat3 Rin = T[l].linear() * rpyMatrix(link.inertial_rpy);
    const Mat3 I = Rin * link.inertia * Rin.transpose();
    Eigen::MatrixXd Jv, Jw;
    jacobians(l, c, Jv, Jw);
    out.M += link.mass * Jv.transpose() * Jv + Jw.transpose() * I * Jw;
    out.potential -= link.mass * arm.gravity.dot(c);
  }
  return out;
}

// Loader options for a random arm: its tool link and its gravity (a URDF has no gravity).
inline ChainOptions optionsOf(const RandomArm& arm) { return ChainOptions{"tool", arm.gravity}; }

inline Eigen::VectorXd randomQ(std::mt19937& rng, const RandomArm& arm, double scale = 2.5) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q(arm.dof);
  int k = 0;
  for (const RandomJoint& j : arm.joints)
    if (j.type != "fixed" && j.on_path) q[k++] = (j.type == "prismatic" ? 0.4 : scale) * u(rng);
  return q;
}

}  // namespace impnav::testsupport
