// URDF through urdfdom (Debian liburdfdom-dev) into a LinkTree (link_tree.hpp).
//
// urdfdom reports its parse errors through console_bridge; they are captured here (instead of
// printed) and become the reason of the one-line impnav::Error.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <mutex>
#include <vector>
#include <string>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <urdf_parser/urdf_parser.h>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_loader.hpp"

namespace impnav {
namespace {

// Collects console_bridge's error messages during one parse: urdfdom logs the innermost reason
// first ("Unable to parse component [nan] to a double"), then where it was ("Malformed parent
// origin element for joint [j1]"); the first three, joined, are the reason.
class CaptureHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR || count_ >= 3) return;
    if (!first_error.empty()) first_error += "; ";
    first_error += text;
    ++count_;
  }
  std::string first_error;

 private:
  int count_ = 0;
};

std::mutex& parserMutex() {
  static std::mutex m;  // console_bridge's handler is global
  return m;
}

// One printable line: newlines and tabs become spaces, any other control byte '?' (a file's
// bytes may end up in urdfdom's message).
std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
    else if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
  }
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

Mat3 rotationOf(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
}
Vec3 vectorOf(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }

void addShape(TreeLink& link, const urdf::Collision& c) {
  if (!c.geometry) return;
  ChainShape s;
  s.rotation = rotationOf(c.origin.rotation);
  s.origin = vectorOf(c.origin.position);
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE: {
      s.kind = ChainShape::Kind::sphere;
      s.radius = static_cast<const urdf::Sphere&>(*c.geometry).radius;
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& g = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = ChainShape::Kind::cylinder;
      s.radius = g.radius;
      s.length = g.length;
      break;
    }
    case urdf::Geometry::BOX: {
      s.kind = ChainShape::Kind::box;
      s.size = vectorOf(static_cast<const urdf::Box&>(*c.geometry).dim);
      break;
    }
    default:
      return;  // meshes are not primitives (docs/arms-from-files.md)
  }
  link.shapes.push_back(s);
}

// URDF has no capsule: it is written as a cylinder with a sphere of the same radius on each end
// of its axis. Such triples of one link become one capsule shape.
void mergeCapsules(TreeLink& link) {
  std::vector<ChainShape>& v = link.shapes;
  auto near = [](const Vec3& a, const Vec3& b) { return (a - b).norm() <= 1e-9 * (1.0 + a.norm()); };
  for (std::size_t c = 0; c < v.size(); ++c) {
    if (v[c].kind != ChainShape::Kind::cylinder) continue;
    const Vec3 half = 0.5 * v[c].length * v[c].rotation.col(2);
    const Vec3 ends[2] = {v[c].origin - half, v[c].origin + half};
    std::size_t found[2] = {v.size(), v.size()};
    for (int e = 0; e < 2; ++e)
      for (std::size_t k = 0; k < v.size(); ++k)
        if (k != found[0] && v[k].kind == ChainShape::Kind::sphere &&
            std::abs(v[k].radius - v[c].radius) <= 1e-12 * (1.0 + v[c].radius) &&
            near(v[k].origin, ends[e])) {
          found[e] = k;
          break;
        }
    if (found[0] == v.size() || found[1] == v.size()) continue;
    v[c].kind = ChainShape::Kind::capsule;
    const std::size_t hi = std::max(found[0], found[1]), lo = std::min(found[0], found[1]);
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(hi));
    v.erase(v.begin() + static_cast<std::ptrdiff_t>(lo));
    c = static_cast<std::size_t>(-1);  // indices moved: start over (a link has few shapes)
  }
}

}  // namespace

LinkTree urdfLinkTree(const std::string& xml, const std::string& origin) {
  urdf::ModelInterfaceSharedPtr model;
  std::string reason;
  {
    std::lock_guard<std::mutex> lock(parserMutex());
    CaptureHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      model.reset();
      handler.first_error = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    reason = handler.first_error;
  }
  if (!model) {
    if (reason.empty()) reason = "not a URDF file";
    // urdfdom's own words for a missing parent run on for four sentences: keep the first.
    const auto stop = reason.find(".  ");
    if (stop != std::string::npos) reason.resize(stop);
    throw Error(fmt::format("{}: not a valid URDF: {}", origin, oneLine(reason)));
  }
  LinkTree tree;
  tree.source = origin;
  for (const auto& [name, link] : model->links_) {
    TreeLink l;
    l.name = name;
    if (link->inertial) {
      const urdf::Inertial& in = *link->inertial;
      l.mass = in.mass;
      const Mat3 R = rotationOf(in.origin.rotation);
      Mat3 I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      l.com = vectorOf(in.origin.position);
      l.inertia = R * I * R.transpose();
    }
    for (const auto& c : link->collision_array)
      if (c) addShape(l, *c);
    mergeCapsules(l);
    tree.links.push_back(std::move(l));
  }
  for (const auto& [name, joint] : model->joints_) {
    TreeJoint j;
    j.name = name;
    j.parent = joint->parent_link_name;
    j.child = joint->child_link_name;
    switch (joint->type) {
      case urdf::Joint::REVOLUTE: j.type = TreeJointType::revolute; break;
      case urdf::Joint::CONTINUOUS: j.type = TreeJointType::continuous; break;
      case urdf::Joint::PRISMATIC: j.type = TreeJointType::prismatic; break;
      case urdf::Joint::FLOATING: j.type = TreeJointType::floating; break;
      case urdf::Joint::PLANAR: j.type = TreeJointType::planar; break;
      case urdf::Joint::FIXED: j.type = TreeJointType::fixed; break;
      default:
        throw Error(fmt::format("{}: joint '{}': unknown type", origin, name));
    }
    j.rotation = rotationOf(joint->parent_to_joint_origin_transform.rotation);
    j.origin = vectorOf(joint->parent_to_joint_origin_transform.position);
    j.axis = vectorOf(joint->axis);
    if (joint->limits && j.type != TreeJointType::continuous) {
      j.lower = joint->limits->lower;
      j.upper = joint->limits->upper;
    }
    if (joint->limits) {
      // URDF: 0 or an absent attribute means "not given"
      if (joint->limits->velocity != 0.0) j.velocity = joint->limits->velocity;
      if (joint->limits->effort != 0.0) j.effort = joint->limits->effort;
    }
    if (joint->dynamics) {
      j.damping = joint->dynamics->damping;
      j.friction = joint->dynamics->friction;
    }
    tree.joints.push_back(std::move(j));
  }
  return tree;
}

Chain loadUrdfString(const std::string& xml, const std::string& origin,
                     const ChainOptions& options) {
  return buildChain(urdfLinkTree(xml, origin), options);
}

}  // namespace impnav
