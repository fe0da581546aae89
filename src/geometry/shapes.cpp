#include "impnav/geometry/shapes.hpp"

#include <cmath>

#include "impnav/core/error.hpp"

namespace impnav::geometry {

const char* shapeName(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere: return "sphere";
    case ShapeKind::box: return "box";
    case ShapeKind::capsule: return "capsule";
    case ShapeKind::cylinder: return "cylinder";
    case ShapeKind::halfspace: return "plane";
  }
  return "?";
}

namespace {

// One shape moved rigidly: rotation then translation.
struct Transform {
  const RigidTransform& x;
  Shape operator()(const Sphere& v) const { return Sphere{x.apply(v.center), v.radius}; }
  Shape operator()(const Box& v) const {
    return Box{x.apply(v.center), v.size, x.rotation * v.rotation};
  }
  Shape operator()(const Capsule& v) const { return Capsule{x.apply(v.a), x.apply(v.b), v.radius}; }
  Shape operator()(const Cylinder& v) const {
    return Cylinder{x.apply(v.center), x.rotation * v.axis, v.height, v.radius};
  }
  Shape operator()(const HalfSpace& v) const {
    return HalfSpace{x.apply(v.point), x.rotation * v.normal};
  }
};

}  // namespace

Shape transformed(const Shape& s, const RigidTransform& x) { return std::visit(Transform{x}, s); }

// Directly from the link shape's alternative (no intermediate Shape).
Shape posed(const LinkShape& s, const RigidTransform& link_pose) {
  return std::visit(Transform{link_pose}, s);
}

Shape translated(const Shape& s, const Vec3& d) {
  Shape out = s;
  std::visit(
      [&](auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, Capsule>) {
          v.a += d;
          v.b += d;
        } else if constexpr (std::is_same_v<T, HalfSpace>) {
          v.point += d;
        } else {
          v.center += d;
        }
      },
      out);
  return out;
}

namespace {

[[noreturn]] void fail(const std::string& what, const std::string& reason) {
  throw Error(what + ": " + reason);
}

void finite(const std::string& what, const char* key, const Vec3& v) {
  if (!v.allFinite()) fail(what, std::string(key) + " must be finite");
}

void positive(const std::string& what, const char* key, double v, double tol) {
  if (!std::isfinite(v) || !(v > tol)) fail(what, std::string(key) + " must be > 0 (got " +
                                                      std::to_string(v) + ")");
}

}  // namespace

void validate(const Shape& s, const std::string& what, double tol) {
  struct Visitor {
    const std::string& what;
    double tol;
    void operator()(const Sphere& v) const {
      finite(what, "center", v.center);
      positive(what, "radius", v.radius, tol);
    }
    void operator()(const Box& v) const {
      finite(what, "center", v.center);
      for (int i = 0; i < 3; ++i) positive(what, "size", v.size[i], tol);
      if (!v.rotation.allFinite() ||
          !(v.rotation.transpose() * v.rotation).isApprox(Mat3::Identity(), 1e-9) ||
          !(v.rotation.determinant() > 0.0))
        fail(what, "orientation must be a rotation");
    }
    void operator()(const Capsule& v) const {
      finite(what, "from", v.a);
      finite(what, "to", v.b);
      positive(what, "radius", v.radius, tol);
      if (!((v.b - v.a).norm() > tol)) fail(what, "from and to must differ (zero-length capsule)");
    }
    void operator()(const Cylinder& v) const {
      finite(what, "center", v.center);
      finite(what, "axis", v.axis);
      if (std::abs(v.axis.norm() - 1.0) > 1e-9) fail(what, "axis must be a unit vector");
      positive(what, "height", v.height, tol);
      positive(what, "radius", v.radius, tol);
    }
    void operator()(const HalfSpace& v) const {
      finite(what, "point", v.point);
      finite(what, "normal", v.normal);
      if (std::abs(v.normal.norm() - 1.0) > 1e-9) fail(what, "normal must be a unit vector");
    }
  };
  std::visit(Visitor{what, tol}, s);
}

}  // namespace impnav::geometry
