// A serial arm of 1 to kMaxChainJoints joints whose number is chosen at run time: the constant
// model (Chain) of an arm read from a URDF or MJCF file (chain_loader.hpp), and its workspace
// (ChainData), allocated once, as Pinocchio's Model / Data or MuJoCo's mjModel / mjData.
//
// Frames. Body i (i = 0 .. dof-1) is rigidly attached to the frame of joint i. At q = 0 that
// frame sits at `origin` with orientation `rotation` in the frame of body i-1 (body -1 = the
// fixed base, i.e. the root link of the file); joint i turns about (revolute, continuous) or
// slides along (prismatic) its unit `axis`, given in its own frame. The tool frame is fixed in
// the last body. Every vector of the chain is in SI units (m, kg, kg m^2, rad).
//
// What the loaders fold (docs/arms-from-files.md): fixed joints on the root -> tool path go into
// the next joint's origin (or the tool frame); every link off that path (a hand's fingers, a
// flange frame, a sensor) is welded at its joint's zero position to the body it hangs from, its
// mass, centre of mass and inertia added to that body's. Links welded to the base do not move
// and take no part in the dynamics.
//
// Shapes use Eigen's fixed maximum sizes (ChainVec, ChainMat, ChainJacobian), so no algorithm on
// a Chain allocates on the heap.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "impnav/core/types.hpp"
#include "impnav/model/chain_cholesky.hpp"
#include "impnav/model/chain_types.hpp"

namespace impnav {

enum class ChainJointType { revolute, continuous, prismatic };

const char* toString(ChainJointType type);

struct ChainJoint {
  std::string name;                    // joint name in the file
  ChainJointType type = ChainJointType::revolute;
  Mat3 rotation = Mat3::Identity();    // orientation of the joint frame in body i-1 at q = 0
  Vec3 origin = Vec3::Zero();          // origin of the joint frame in body i-1 [m]
  Vec3 axis = Vec3::UnitZ();           // unit axis in the joint frame
  double q_min = -std::numeric_limits<double>::infinity();  // [rad] or [m]
  double q_max = std::numeric_limits<double>::infinity();   // [rad] or [m]
  double velocity_limit = std::numeric_limits<double>::infinity();  // |q̇| [rad/s] or [m/s]
  double effort_limit = std::numeric_limits<double>::infinity();    // |τ| [N m] or [N]
  double viscous = 0.0;                // viscous friction τ_f = v q̇ [N m s/rad]
  double coulomb = 0.0;                // Coulomb friction c sign(q̇) [N m]
  double armature = 0.0;               // rotor inertia added to M(i, i) (MJCF armature) [kg m^2]
};

struct ChainBody {
  std::string name;                    // the link that moves with the joint
  std::vector<std::string> welded;     // links folded into this body (their mass included)
  double mass = 0.0;                   // [kg]
  Vec3 com = Vec3::Zero();             // centre of mass in the body (joint) frame [m]
  Mat3 inertia = Mat3::Zero();         // rotational inertia about the COM, body axes [kg m^2]
};

// A primitive collision shape fixed in a body (or the base), as the file gives it. A URDF
// cylinder with a sphere of its radius on each end of its axis is read as one capsule (URDF has
// no capsule element); MJCF capsules are read as they are.
struct ChainShape {
  enum class Kind { sphere, cylinder, box, capsule };
  Kind kind = Kind::sphere;
  int body = -1;                       // -1 = the base, else the body index
  std::string link;                    // the link of the file it belongs to
  Mat3 rotation = Mat3::Identity();    // shape frame in the body frame; cylinder/capsule axis = z
  Vec3 origin = Vec3::Zero();          // shape centre in the body frame [m]
  double radius = 0.0;                 // sphere, cylinder, capsule [m]
  double length = 0.0;                 // cylinder, capsule: length of the axis segment [m]
  Vec3 size = Vec3::Zero();            // box: full edge lengths [m]
};

struct Chain {
  std::string source;                  // the file it was read from (for messages)
  std::string base_link;               // the root link
  std::string tool_link;               // the link whose frame is the tool frame
  int dof = 0;                         // number of joints n, 1 .. kMaxChainJoints
  std::array<ChainJoint, kMaxChainJoints> joints{};
  std::array<ChainBody, kMaxChainJoints> bodies{};
  std::vector<std::string> base_welded;  // links welded to the base (they do not move)
  Mat3 tool_rotation = Mat3::Identity();  // tool frame in the last body frame
  Vec3 tool_origin = Vec3::Zero();        // tool point in the last body frame [m]
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);   // base frame [m/s^2]
  std::vector<ChainShape> shapes;      // collision primitives of every link (empty if none)
};

// The changing part: every field is written by the algorithm named beside it, for the (q, q̇)
// of its last call. Sized once for a chain by makeChainData; then nothing allocates.
struct ChainData {
  int dof = 0;
  // chainKinematics (chain_kinematics.hpp)
  ChainVec q;                                    // joint positions of the last kinematics call
  std::array<Mat3, kMaxChainJoints> R{};         // base_R_body i
  std::array<Vec3, kMaxChainJoints> p{};         // origin of body i in the base frame [m]
  std::array<Vec3, kMaxChainJoints> axis{};      // joint axis i in the base frame (unit)
  std::array<Vec3, kMaxChainJoints> com{};       // COM of body i in the base frame [m]
  Mat3 tool_R = Mat3::Identity();                // base_R_tool
  Vec3 tool_p = Vec3::Zero();                    // tool point in the base frame [m]
  // chainJacobians
  ChainJacobian J;                               // tool-point position Jacobian (3 x n) [m/rad]
  ChainJacobian Jr;                              // tool angular Jacobian (3 x n) [1]
  // chainJdotQd
  Vec3 Jdot_qd = Vec3::Zero();                   // J̇ q̇ of the tool point [m/s^2]
  Vec3 Jrdot_qd = Vec3::Zero();                  // J̇r q̇ of the tool frame [rad/s^2]
  // chainMassMatrix (chain_crba.hpp)
  ChainMat M;                                    // joint-space mass matrix (n x n) [kg m^2]
  // chainBias (chain_rnea.hpp)
  ChainVec bias;                                 // C(q, q̇) q̇ + G(q) [N m]
  // chainForwardDynamics (chain_forward_dynamics.hpp)
  ChainVec qdd;                                  // M⁻¹ (τ − bias − friction) [rad/s^2]
  ChainCholesky llt;                             // Cholesky factor of M (chain_cholesky.hpp)
  // scratch of the recursions (body-frame spatial quantities)
  std::array<Vec3, kMaxChainJoints> w{}, v{}, wd{}, vd{}, f{}, n{};
};

// Workspace for `chain` (sizes every field; the only allocation-free constructor).
ChainData makeChainData(const Chain& chain);

// Checks the chain's own invariants (1 <= dof <= kMaxChainJoints, unit axes, finite numbers,
// positive masses and inertias, ordered limits); throws impnav::Error naming the joint or link.
void checkChain(const Chain& chain);

// Adds a point mass `mass` [kg] at `point` (last body frame) to the last body, e.g. a payload at
// the tool point.
void addPointMassToLastBody(Chain& chain, double mass, const Vec3& point);

}  // namespace impnav
