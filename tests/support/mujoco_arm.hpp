// An independent engine on the same machine: MJCF for an impnav arm, loaded into MuJoCo 2.2.
//
// mjcfFromParameters() writes the arm of shared/spec/robots.md from its ArmParameters, derived
// again from the spec's description rather than copied from src/model/model.cpp's frames:
//
//   elbow3   body link1 at (0, 0, L1), hinge about z; link2 at the shoulder and link3 at (L2, 0, 0)
//            of link2, both hinges about -y (at q = 0 the arm lies along +x and a positive angle
//            raises the part beyond the joint, as the spec says), tool site at (L3, 0, 0).
//            The bodies are not rotated, so a link's principal inertias, given in impnav's link
//            frame (x along the link, y across in the arm's plane, z the joint axis), become
//            diaginertia = (Ix, Iz, Iy) in MuJoCo's body frame (x along, y = -axis, z across).
//   planar2  link1 at the base, link2 at (L1, 0, 0), hinges about z, tool site at (L2, 0, 0);
//            diaginertia = (Ix, Iy, Iz) directly.
//
// Each link's COM is at (com, 0, 0) of its body. The payload w is a separate body welded to the
// last link at the tool point, with zero inertia: a true point mass (MuJoCo accepts zero inertia
// on a body without joints). Gravity is <option gravity>; contacts, constraints (so also joint
// limits) and passive forces are disabled, no damping, armature or friction loss is written.
//
// Inertia floor. MuJoCo 2.2's compiler rejects a body that carries a joint unless its mass and
// every principal inertia exceed mjMINVAL = 1e-15 ("mass and inertia of moving bodies must be
// larger than mjMINVAL"), and it requires the triangle inequality A + B >= C of the principal
// inertias. planar2's links are point masses (inertia 0), so the writer raises every principal
// inertia of a jointed body to at least kMujocoMinInertia = 1e-12 kg m^2. Its effect on M is at
// most N * 1e-12 kg m^2 per entry, i.e. below 1e-11 relative to planar2's smallest diagonal entry
// (m2 L2^2 = 0.18), two orders below the 1e-9 the comparisons ask for; mujocoEquivalent() returns
// the parameters with the same floor so that a test can also compare against exactly MuJoCo's
// machine. The elbow3 links' inertias are far above the floor and are written unchanged.
//
// Free of GoogleTest: the benchmark binary uses this header too. Errors throw std::runtime_error.
#pragma once

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "impnav/core/types.hpp"
#include "impnav/model/parameters.hpp"

namespace impnav::testsupport {

inline constexpr double kMujocoMinInertia = 1e-12;  // [kg m^2], see the header comment

// The parameters as MuJoCo models them: every principal link inertia at least kMujocoMinInertia.
template <int N>
ArmParameters<N> mujocoEquivalent(ArmParameters<N> p) {
  for (auto& link : p.links) link.inertia = link.inertia.cwiseMax(kMujocoMinInertia);
  return p;
}

namespace detail {

inline std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

inline std::string vec3(double a, double b, double c) {
  return num(a) + " " + num(b) + " " + num(c);
}

// <inertial> of a jointed link: COM (com, 0, 0), principal inertias (a, b, c) in the body frame.
inline std::string linkInertial(const LinkParameters& l, double a, double b, double c) {
  return "<inertial pos=\"" + vec3(l.com, 0.0, 0.0) + "\" mass=\"" + num(l.mass) +
         "\" diaginertia=\"" +
         vec3(std::max(a, kMujocoMinInertia), std::max(b, kMujocoMinInertia),
              std::max(c, kMujocoMinInertia)) +
         "\"/>\n";
}

inline std::string payloadBody(double w, double tool_x) {
  if (!(w > 0.0)) return "";
  return "<body name=\"payload\" pos=\"" + vec3(tool_x, 0.0, 0.0) +
         "\"><inertial pos=\"0 0 0\" mass=\"" + num(w) + "\" diaginertia=\"0 0 0\"/></body>\n";
}

inline std::string joint(const char* name, const char* axis) {
  return std::string("<joint name=\"") + name + "\" type=\"hinge\" pos=\"0 0 0\" axis=\"" + axis +
         "\" damping=\"0\" armature=\"0\" frictionloss=\"0\" stiffness=\"0\"/>\n";
}

}  // namespace detail

// MJCF of the arm (see the header comment for the frames). Friction (viscous, Coulomb), limits
// and torque limits are not part of the MuJoCo model: compare with them off.
template <int N>
std::string mjcfFromParameters(const ArmParameters<N>& p) {
  static_assert(N == 2 || N == 3, "planar2 or elbow3");
  using detail::joint;
  using detail::linkInertial;
  using detail::num;
  using detail::vec3;
  std::string x;
  x += "<mujoco model=\"" + p.name + "\">\n";
  x += "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  x += "<option timestep=\"0.001\" gravity=\"" + vec3(p.gravity.x(), p.gravity.y(), p.gravity.z()) +
       "\">\n";
  x += "<flag contact=\"disable\" constraint=\"disable\" passive=\"disable\" energy=\"enable\"/>\n";
  x += "</option>\n<worldbody>\n";
  if constexpr (N == 3) {
    const auto& l1 = p.links[0];
    const auto& l2 = p.links[1];
    const auto& l3 = p.links[2];
    x += "<body name=\"link1\" pos=\"" + vec3(0.0, 0.0, p.base_height) + "\">\n";
    x += joint("q1", "0 0 1");
    x += linkInertial(l1, l1.inertia.x(), l1.inertia.y(), l1.inertia.z());
    x += "<body name=\"link2\" pos=\"0 0 0\">\n";
    x += joint("q2", "0 -1 0");
    x += linkInertial(l2, l2.inertia.x(), l2.inertia.z(), l2.inertia.y());
    x += "<body name=\"link3\" pos=\"" + vec3(l2.length, 0.0, 0.0) + "\">\n";
    x += joint("q3", "0 -1 0");
    x += linkInertial(l3, l3.inertia.x(), l3.inertia.z(), l3.inertia.y());
    x += "<site name=\"tool\" pos=\"" + vec3(l3.length, 0.0, 0.0) + "\"/>\n";
    x += detail::payloadBody(p.payload, l3.length);
    x += "</body>\n</body>\n</body>\n";
  } else {
    const auto& l1 = p.links[0];
    const auto& l2 = p.links[1];
    x += "<body name=\"link1\" pos=\"0 0 0\">\n";
    x += joint("q1", "0 0 1");
    x += linkInertial(l1, l1.inertia.x(), l1.inertia.y(), l1.inertia.z());
    x += "<body name=\"link2\" pos=\"" + vec3(l1.length, 0.0, 0.0) + "\">\n";
    x += joint("q2", "0 0 1");
    x += linkInertial(l2, l2.inertia.x(), l2.inertia.y(), l2.inertia.z());
    x += "<site name=\"tool\" pos=\"" + vec3(l2.length, 0.0, 0.0) + "\"/>\n";
    x += detail::payloadBody(p.payload, l2.length);
    x += "</body>\n</body>\n";
  }
  x += "</worldbody>\n</mujoco>\n";
  return x;
}

// Compiles an MJCF string through MuJoCo's virtual file system (no temporary file).
inline mjModel* loadMjcfString(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();  // ~2 MB: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "impnav_arm.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw std::runtime_error("MuJoCo: cannot create the in-memory MJCF file");
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw std::runtime_error(std::string("MuJoCo rejected the MJCF: ") + error + "\n" + xml);
  return m;
}

// One arm in MuJoCo: model, data and accessors in impnav's types. Not copyable.
template <int N>
class MujocoArm {
 public:
  explicit MujocoArm(const ArmParameters<N>& params)
      : model_(loadMjcfString(mjcfFromParameters(params))), data_(mj_makeData(model_)) {
    if (model_->nv != N || model_->nq != N)
      throw std::runtime_error("MuJoCo model has the wrong number of joints");
    tool_site_ = mj_name2id(model_, mjOBJ_SITE, "tool");
    if (tool_site_ < 0) throw std::runtime_error("MuJoCo model has no tool site");
  }
  ~MujocoArm() {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  MujocoArm(const MujocoArm&) = delete;
  MujocoArm& operator=(const MujocoArm&) = delete;

  // Sets (q, q̇) and the applied joint torque, then runs mj_forward (positions, velocities,
  // M, bias, qacc, energy).
  void forward(const Vec<N>& q, const Vec<N>& qd, const Vec<N>& tau = Vec<N>::Zero()) {
    for (int i = 0; i < N; ++i) {
      data_->qpos[i] = q[i];
      data_->qvel[i] = qd[i];
      data_->qfrc_applied[i] = tau[i];
    }
    mj_forward(model_, data_);
  }

  // Joint-space mass matrix, mj_fullM of qM [kg m^2].
  Mat<N> massMatrix() const {
    mjtNum dense[N * N];
    mj_fullM(model_, dense, data_->qM);
    Mat<N> M;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) M(i, j) = dense[i * N + j];
    return M;
  }

  // qfrc_bias = C(q, q̇) q̇ + G(q) [N m].
  Vec<N> bias() const { return Eigen::Map<const Vec<N>>(data_->qfrc_bias); }

  // qacc = M⁻¹ (τ − bias) [rad/s^2] (no passive forces, constraints or actuators).
  Vec<N> qdd() const { return Eigen::Map<const Vec<N>>(data_->qacc); }

  // Tool point, first N coordinates of site_xpos [m].
  Vec<N> toolPosition() const {
    return Eigen::Map<const Vec3>(data_->site_xpos + 3 * tool_site_).head<N>();
  }

  // Tool-point position Jacobian, first N rows of mj_jacSite [m/rad].
  Mat<N> toolJacobian() const {
    mjtNum jacp[3 * N];
    mj_jacSite(model_, data_, jacp, nullptr, tool_site_);
    Mat<N> J;
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) J(r, c) = jacp[r * N + c];
    return J;
  }

  // J̇ q̇ of the tool point: the site's linear acceleration with q̈ = 0, from
  // mj_rnePostConstraint + mj_objectAcceleration. MuJoCo's body accelerations include the
  // fictitious base acceleration −g, which is added back. Overwrites qacc (call forward() again
  // before reading qdd()).
  Vec<N> toolJdotQd() {
    for (int i = 0; i < N; ++i) data_->qacc[i] = 0.0;
    mj_rnePostConstraint(model_, data_);
    mjtNum acc[6];  // (angular, linear), world orientation, at the site
    mj_objectAcceleration(model_, data_, mjOBJ_SITE, tool_site_, acc, 0);
    Vec3 a(acc[3], acc[4], acc[5]);
    a += Vec3(model_->opt.gravity[0], model_->opt.gravity[1], model_->opt.gravity[2]);
    return a.head<N>();
  }

  // Potential + kinetic energy as MuJoCo computes it (mjENBL_ENERGY) [J].
  double totalEnergy() const { return data_->energy[0] + data_->energy[1]; }

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }

 private:
  mjModel* model_;
  mjData* data_;
  int tool_site_ = -1;
};

}  // namespace impnav::testsupport
