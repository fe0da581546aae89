// Convex collision shapes: the obstacles of a scene and the primitive collision shapes of an arm's
// links.
//
// Every shape is a plain value in one frame (world for obstacles, the link frame for link shapes);
// a link shape is put into the world by the link's rigid transform (posed()), an obstacle that
// moves at a constant velocity by the time (shapeAt()). All lengths in metres, velocities in m/s.
// A Shape is a std::variant: dispatch on a pair is a jump table, nothing is allocated.
//
//   sphere    centre + radius
//   box       centre + full edge lengths + rotation (its columns are the box's axes in the frame)
//   capsule   segment a–b + radius (every point within radius of the segment)
//   cylinder  centre + unit axis + height (full length along the axis) + radius (flat ends)
//   halfspace point + unit normal; the solid is {x : normal · (x − point) <= 0}, the free side is
//             the normal's (a table top, a wall). Obstacles only: a link is never unbounded.
//
// validate() rejects degenerate shapes (zero or negative sizes, zero-length axis or normal,
// zero-length capsule, a non-rotation matrix) with an impnav::Error naming the reason.
#pragma once

#include <string>
#include <type_traits>
#include <variant>

#include "impnav/core/types.hpp"

namespace impnav::geometry {

struct Sphere {
  Vec3 center = Vec3::Zero();  // [m]
  double radius = 0.0;         // [m], > 0
};

struct Box {
  Vec3 center = Vec3::Zero();            // [m]
  Vec3 size = Vec3::Zero();              // full edge lengths along the box's own x, y, z [m], > 0
  Mat3 rotation = Mat3::Identity();      // box axes in the frame (columns), a rotation [-]
};

struct Capsule {
  Vec3 a = Vec3::Zero();  // one end of the core segment [m]
  Vec3 b = Vec3::Zero();  // the other end [m], != a
  double radius = 0.0;    // [m], > 0
};

struct Cylinder {
  Vec3 center = Vec3::Zero();    // midpoint of the axis [m]
  Vec3 axis = Vec3::UnitZ();     // unit axis direction [-]
  double height = 0.0;           // full length along the axis [m], > 0
  double radius = 0.0;           // [m], > 0
};

struct HalfSpace {
  Vec3 point = Vec3::Zero();     // a point of the boundary plane [m]
  Vec3 normal = Vec3::UnitZ();   // unit normal, pointing into free space [-]
};

// Any shape, in the frame it was given in. The order of the alternatives is the ShapeKind order.
using Shape = std::variant<Sphere, Box, Capsule, Cylinder, HalfSpace>;
enum class ShapeKind { sphere = 0, box = 1, capsule = 2, cylinder = 3, halfspace = 4 };

// A link's collision shape, in the link frame.
using LinkShape = std::variant<Sphere, Box, Capsule, Cylinder>;

// A rigid transform x_world = rotation * x_link + translation.
struct RigidTransform {
  Mat3 rotation = Mat3::Identity();     // [-]
  Vec3 translation = Vec3::Zero();      // [m]
  Vec3 apply(const Vec3& x) const { return rotation * x + translation; }
};

// An obstacle: a shape in the world at time 0, moving at a constant velocity (zero: static).
struct MovingShape {
  Shape shape;                          // pose at t = 0, world frame
  Vec3 velocity = Vec3::Zero();         // [m/s]
};

inline ShapeKind kindOf(const Shape& s) { return static_cast<ShapeKind>(s.index()); }
const char* shapeName(ShapeKind kind);  // "sphere", "box", "capsule", "cylinder", "plane"

// The shape moved rigidly: rotation then translation.
Shape transformed(const Shape& s, const RigidTransform& x);
// A link shape in the world, given the link's pose.
Shape posed(const LinkShape& s, const RigidTransform& link_pose);
// A shape translated by d [m].
Shape translated(const Shape& s, const Vec3& d);
// An obstacle's shape at time t [s]: translated by velocity * t.
inline Shape shapeAt(const MovingShape& o, double t) { return translated(o.shape, o.velocity * t); }

// Throws impnav::Error("<what>: <reason>") for a degenerate shape; tol is the size below which a
// length counts as zero [m].
void validate(const Shape& s, const std::string& what, double tol = 1e-9);

}  // namespace impnav::geometry
