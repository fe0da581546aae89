// MJCF through MuJoCo's own compiler (mj_loadXML) into a LinkTree (link_tree.hpp): the compiled
// mjModel's body tree, one joint per body at most.
//
// Frames. A MuJoCo hinge turns about an anchor jnt_pos in its body frame; impnav's link frame of
// such a body is the body frame moved to the anchor, and the body's inertial, geoms and children
// are re-expressed there. MuJoCo stores every inertia diagonalised (body_inertia in the
// body_iquat frame); it is turned back into a full tensor in the link axes. MuJoCo's
// diagonalisation of a full tensor is accurate to about 1e-8 relative.
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_loader.hpp"

namespace impnav {
namespace {

std::string oneLine(const char* text) {
  std::string s(text);
  std::string out;
  for (char c : s) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else {
      out += (static_cast<unsigned char>(c) < 32 || c == 127) ? '?' : c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

Mat3 quatMatrix(const mjtNum* q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
}
Vec3 vec(const mjtNum* v) { return Vec3(v[0], v[1], v[2]); }

std::string bodyName(const mjModel* m, int b) {
  const char* n = mj_id2name(m, mjOBJ_BODY, b);
  if (n && *n) return n;
  return b == 0 ? std::string("world") : fmt::format("body{}", b);
}

LinkTree treeOf(const mjModel* m, const std::string& origin) {
  LinkTree tree;
  tree.source = origin;
  tree.gravity = vec(m->opt.gravity);
  // anchor[b]: the joint anchor of body b in its body frame (0 without a joint)
  std::vector<Vec3> anchor(m->nbody, Vec3::Zero());
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_jntnum[b] > 1)
      throw Error(fmt::format("{}: link '{}': {} joints in one body; a serial chain takes one",
                              origin, bodyName(m, b), m->body_jntnum[b]));
    if (m->body_jntnum[b] == 1) anchor[b] = vec(m->jnt_pos + 3 * m->body_jntadr[b]);
  }
  for (int b = 0; b < m->nbody; ++b) {
    TreeLink l;
    l.name = bodyName(m, b);
    if (b > 0) {
      l.mass = m->body_mass[b];
      const Mat3 R = quatMatrix(m->body_iquat + 4 * b);
      l.com = vec(m->body_ipos + 3 * b) - anchor[b];
      l.inertia = R * vec(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
    }
    tree.links.push_back(std::move(l));
  }
  for (int g = 0; g < m->ngeom; ++g) {
    ChainShape s;
    const mjtNum* size = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE: s.kind = ChainShape::Kind::sphere; s.radius = size[0]; break;
      case mjGEOM_CAPSULE:
        s.kind = ChainShape::Kind::capsule; s.radius = size[0]; s.length = 2.0 * size[1]; break;
      case mjGEOM_CYLINDER:
        s.kind = ChainShape::Kind::cylinder; s.radius = size[0]; s.length = 2.0 * size[1]; break;
      case mjGEOM_BOX: s.kind = ChainShape::Kind::box; s.size = 2.0 * vec(size); break;
      default: continue;  // planes, meshes, ...: not link primitives
    }
    const int b = m->geom_bodyid[g];
    s.origin = vec(m->geom_pos + 3 * g) - anchor[b];
    s.rotation = quatMatrix(m->geom_quat + 4 * g);
    tree.links[b].shapes.push_back(s);
  }
  for (int b = 1; b < m->nbody; ++b) {
    const int p = m->body_parentid[b];
    TreeJoint j;
    j.parent = bodyName(m, p);
    j.child = bodyName(m, b);
    j.rotation = quatMatrix(m->body_quat + 4 * b);
    j.origin = vec(m->body_pos + 3 * b) - anchor[p] + j.rotation * anchor[b];
    if (m->body_jntnum[b] == 0) {
      j.name = j.child + "_weld";
      j.type = TreeJointType::fixed;
    } else {
      const int k = m->body_jntadr[b];
      const char* n = mj_id2name(m, mjOBJ_JOINT, k);
      j.name = n && *n ? std::string(n) : fmt::format("joint{}", k);
      switch (m->jnt_type[k]) {
        case mjJNT_HINGE:
          j.type = m->jnt_limited[k] ? TreeJointType::revolute : TreeJointType::continuous;
          break;
        case mjJNT_SLIDE: j.type = TreeJointType::prismatic; break;
        case mjJNT_BALL: j.type = TreeJointType::ball; break;
        default: j.type = TreeJointType::floating; break;
      }
      j.axis = vec(m->jnt_axis + 3 * k);
      if (m->jnt_limited[k]) {
        j.lower = m->jnt_range[2 * k];
        j.upper = m->jnt_range[2 * k + 1];
      } else if (j.type == TreeJointType::prismatic) {
        throw Error(fmt::format("{}: joint '{}': a slide joint needs a range", origin, j.name));
      }
      if (j.type != TreeJointType::floating && j.type != TreeJointType::ball) {
        const int dof = m->jnt_dofadr[k];
        j.damping = m->dof_damping[dof];
        j.friction = m->dof_frictionloss[dof];
        j.armature = m->dof_armature[dof];
      }
      for (int a = 0; a < m->nu; ++a)
        if (m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_trnid[2 * a] == k &&
            m->actuator_forcelimited[a])
          j.effort = std::max(std::abs(m->actuator_forcerange[2 * a]),
                              std::abs(m->actuator_forcerange[2 * a + 1]));
    }
    tree.joints.push_back(std::move(j));
  }
  return tree;
}

std::mutex& compilerMutex() {
  static std::mutex mx;  // MuJoCo's warning handler is global
  return mx;
}

Chain compile(const char* file, const mjVFS* vfs, const std::string& origin,
              const ChainOptions& options) {
  char error[1024] = "";
  mjModel* m = nullptr;
  {
    std::lock_guard<std::mutex> lock(compilerMutex());
    m = mj_loadXML(file, vfs, error, sizeof(error));
  }
  if (!m) throw Error(fmt::format("{}: not a valid MJCF: {}", origin, oneLine(error)));
  std::unique_ptr<mjModel, void (*)(mjModel*)> owner(m, mj_deleteModel);
  return buildChain(treeOf(m, origin), options);
}

}  // namespace

Chain loadMjcfFile(const std::filesystem::path& file, const ChainOptions& options) {
  return compile(file.string().c_str(), nullptr, file.string(), options);
}

Chain loadMjcfString(const std::string& xml, const std::string& origin,
                     const ChainOptions& options) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "impnav_arm.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(std::max<std::size_t>(xml.size(), 1))) != 0)
    throw Error(fmt::format("{}: MuJoCo cannot hold the MJCF text in memory", origin));
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  struct Deleter {
    mjVFS* v;
    ~Deleter() { mj_deleteVFS(v); }
  } deleter{vfs.get()};
  return compile(name, vfs.get(), origin, options);
}

}  // namespace impnav
