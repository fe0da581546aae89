// The tree of links and joints a robot file describes, and the one algorithm that turns it into
// a Chain (chain.hpp): checks every number, picks the root -> tool path, folds fixed joints and
// welds every link off the path (docs/arms-from-files.md). Both loaders (chain_loader.hpp) fill a
// LinkTree from their parser's data structures and call buildChain, so URDF and MJCF arms go
// through the same checks and the same folding.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "impnav/core/types.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

struct TreeLink {
  std::string name;
  double mass = 0.0;                  // [kg]
  Vec3 com = Vec3::Zero();            // centre of mass in the link frame [m]
  Mat3 inertia = Mat3::Zero();        // about the COM, link axes [kg m^2]
  std::vector<ChainShape> shapes;     // collision primitives in the link frame (body unset)
};

enum class TreeJointType { fixed, revolute, continuous, prismatic, floating, planar, ball };

struct TreeJoint {
  std::string name;
  TreeJointType type = TreeJointType::fixed;
  std::string parent, child;          // link names
  Mat3 rotation = Mat3::Identity();   // child link frame in the parent link frame at q = 0
  Vec3 origin = Vec3::Zero();         // [m]
  Vec3 axis = Vec3::UnitX();          // in the child link frame (any length > 0; normalised)
  double lower = -std::numeric_limits<double>::infinity();   // [rad] or [m]
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity(); // [rad/s] or [m/s]
  double effort = std::numeric_limits<double>::infinity();   // [N m] or [N]
  double damping = 0.0;               // viscous friction [N m s/rad]
  double friction = 0.0;              // Coulomb friction [N m]
  double armature = 0.0;              // [kg m^2]
};

struct LinkTree {
  std::string source;                 // file name, first in every message
  std::vector<TreeLink> links;
  std::vector<TreeJoint> joints;
  std::optional<Vec3> gravity;        // as the file gives it (MJCF <option gravity>), if it does
};

struct ChainOptions {
  std::string tool;                   // tool link; empty = the tree's one end link
  std::optional<Vec3> gravity;        // overrides the file's; default (0, 0, -9.81) [m/s^2]
};

inline constexpr double kMaxLength = 1000.0;  // [m] larger coordinates are refused as absurd
inline constexpr double kMaxMass = 1e6;       // [kg]

// Throws impnav::Error "SOURCE: link|joint 'NAME': reason" for the first problem found.
Chain buildChain(const LinkTree& tree, const ChainOptions& options = {});

}  // namespace impnav
