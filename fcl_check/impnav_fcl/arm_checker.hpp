// An independent collision checker of a chain arm's postures on FCL (Debian libfcl-dev), for the
// tests and the cluttered-workspace benchmark's judge (docs/benchmark.md) — never for a
// controller, and never linked into libimpnav (target impnav_fcl_check, fcl_check/CMakeLists.txt).
//
// Independent of impnav's geometry: the FCL shapes are built straight from the file's ChainShape
// (fcl::Capsule / Sphere / Cylinder / Box in the body frame given by chainKinematics, which is
// checked against MuJoCo in tests/model) and from the obstacles' shapes (toFcl), and the
// distances are FCL's (GJK/libccd at distance_tolerance 1e-9; in contact, minus the contact depth
// of fcl::collide — FCL's signed-distance EPA asserts on some capsule pairs, its contact EPA does
// not). A half-space obstacle is FCL's Halfspace for the collision test and a 20 m box whose top
// face is the plane for the distance (FCL has no GJK support function for half-spaces).
//
// For each posture: the smallest distance between any link shape and any obstacle (and which),
// the smallest over the self pairs (default: every pair of shapes on bodies neither equal nor
// adjacent), and whether any pair is in contact. With a finite `range`, a pair whose FCL bounding
// boxes, grown by range, do not overlap is not computed (it is farther than range), and a
// distance beyond range is reported as range: the clearances are then min(exact, range), the
// contact verdict unchanged (boxes apart cannot touch).
#pragma once

#include <fcl/fcl.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <span>
#include <utility>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"
#include "impnav/model/chain_kinematics.hpp"

namespace impnav::fclcheck {

struct FclObject {
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  fcl::Transform3d pose = fcl::Transform3d::Identity();
};

inline Mat3 rotationTakingZTo(const Vec3& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
}

// An obstacle shape for FCL (FCL's capsule and cylinder lie along their local z axis, centred).
// A half-space as FCL's Halfspace (collide) or, for distance queries, as a box of edge `big`
// whose top face is the plane.
inline FclObject toFcl(const geometry::Shape& s, bool halfspace_as_box = true, double big = 20.0) {
  namespace g = geometry;
  using g::ShapeKind;
  FclObject o;
  switch (g::kindOf(s)) {
    case ShapeKind::sphere: {
      const auto& v = std::get<g::Sphere>(s);
      o.geometry = std::make_shared<fcl::Sphered>(v.radius);
      o.pose.translation() = v.center;
      break;
    }
    case ShapeKind::box: {
      const auto& v = std::get<g::Box>(s);
      o.geometry = std::make_shared<fcl::Boxd>(v.size);
      o.pose.linear() = v.rotation;
      o.pose.translation() = v.center;
      break;
    }
    case ShapeKind::capsule: {
      const auto& v = std::get<g::Capsule>(s);
      const Vec3 ab = v.b - v.a;
      o.geometry = std::make_shared<fcl::Capsuled>(v.radius, ab.norm());
      o.pose.linear() = rotationTakingZTo(ab.normalized());
      o.pose.translation() = 0.5 * (v.a + v.b);
      break;
    }
    case ShapeKind::cylinder: {
      const auto& v = std::get<g::Cylinder>(s);
      o.geometry = std::make_shared<fcl::Cylinderd>(v.radius, v.height);
      o.pose.linear() = rotationTakingZTo(v.axis);
      o.pose.translation() = v.center;
      break;
    }
    case ShapeKind::halfspace: {
      const auto& v = std::get<g::HalfSpace>(s);
      if (halfspace_as_box) {
        o.geometry = std::make_shared<fcl::Boxd>(big, big, big);
        o.pose.linear() = rotationTakingZTo(v.normal);
        o.pose.translation() = v.point - 0.5 * big * v.normal;
      } else {
        o.geometry = std::make_shared<fcl::Halfspaced>(v.normal, v.normal.dot(v.point));
      }
      break;
    }
  }
  return o;
}

// A link's collision shape for FCL, in its own frame (ChainShape::origin / rotation place it on
// its body).
inline std::shared_ptr<fcl::CollisionGeometryd> linkGeometry(const ChainShape& s) {
  switch (s.kind) {
    case ChainShape::Kind::sphere: return std::make_shared<fcl::Sphered>(s.radius);
    case ChainShape::Kind::capsule: return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case ChainShape::Kind::cylinder: return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case ChainShape::Kind::box: return std::make_shared<fcl::Boxd>(s.size);
  }
  return std::make_shared<fcl::Sphered>(s.radius);
}

struct ArmStepClearance {
  double obstacles = std::numeric_limits<double>::infinity();  // min link–obstacle [m] (< 0: depth)
  int shape = -1;                                              // its Chain::shapes index
  int obstacle = -1;                                           // its obstacle
  double self = std::numeric_limits<double>::infinity();       // min over the self pairs [m]
  bool collision = false;                                      // FCL collide() on any pair
};

class FclArmChecker {
 public:
  // `obstacles` at t = 0 moving at their velocities; `range` [m] as above (infinity: every pair
  // exact).
  FclArmChecker(const Chain& chain, std::span<const geometry::MovingShape> obstacles,
                double range = std::numeric_limits<double>::infinity())
      : chain_(chain), kin_(makeChainData(chain)), range_(range) {
    for (const ChainShape& s : chain.shapes)
      links_.push_back(std::make_unique<fcl::CollisionObjectd>(linkGeometry(s)));
    for (const geometry::MovingShape& o : obstacles) obstacles_.push_back(makeObstacle(o, 0.0));
    const int n = static_cast<int>(chain.shapes.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (std::abs(chain.shapes[static_cast<std::size_t>(a)].body -
                     chain.shapes[static_cast<std::size_t>(b)].body) > 1)
          self_pairs_.push_back({a, b});
  }
  // Static obstacles.
  FclArmChecker(const Chain& chain, std::span<const geometry::Shape> obstacles,
                double range = std::numeric_limits<double>::infinity())
      : FclArmChecker(chain, std::span<const geometry::MovingShape>(staticShapes(obstacles)), range) {}

  void setSelfPairs(std::vector<std::pair<int, int>> pairs) { self_pairs_ = std::move(pairs); }
  void setSelfPairs(std::span<const ShapePair> pairs) {
    self_pairs_.clear();
    for (const ShapePair& p : pairs) self_pairs_.emplace_back(p.a, p.b);
  }

  // The clearances at posture q and time t [s].
  ArmStepClearance check(const ChainVec& q, double t = 0.0) {
    chainKinematics(chain_, kin_, q);
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const ChainShape& s = chain_.shapes[i];
      Mat3 R = Mat3::Identity();
      Vec3 p = Vec3::Zero();
      if (s.body >= 0) {
        R = kin_.R[static_cast<std::size_t>(s.body)];
        p = kin_.p[static_cast<std::size_t>(s.body)];
      }
      fcl::Transform3d x = fcl::Transform3d::Identity();
      x.linear() = R * s.rotation;
      x.translation() = p + R * s.origin;
      links_[i]->setTransform(x);
      links_[i]->computeAABB();
    }
    ArmStepClearance out;
    for (std::size_t k = 0; k < obstacles_.size(); ++k) {
      Obstacle& o = obstacles_[k];
      if (o.shape.velocity != Vec3::Zero()) o = makeObstacle(o.shape, t);
      for (std::size_t i = 0; i < links_.size(); ++i) {
        const auto [contact, r] = pair(*links_[i], *links_[i], *o.collide, *o.distance);
        out.collision = out.collision || contact;
        if (r < out.obstacles) {
          out.obstacles = r;
          out.shape = static_cast<int>(i);
          out.obstacle = static_cast<int>(k);
        }
      }
    }
    for (const auto& [a, b] : self_pairs_) {
      const fcl::CollisionObjectd& la = *links_[static_cast<std::size_t>(a)];
      const fcl::CollisionObjectd& lb = *links_[static_cast<std::size_t>(b)];
      const auto [contact, r] = pair(la, la, lb, lb);
      out.collision = out.collision || contact;
      out.self = std::min(out.self, r);
    }
    return out;
  }

 private:
  struct Obstacle {
    geometry::MovingShape shape;
    std::unique_ptr<fcl::CollisionObjectd> collide, distance;  // (the same shape but a half-space)
  };

  static std::vector<geometry::MovingShape> staticShapes(std::span<const geometry::Shape> shapes) {
    std::vector<geometry::MovingShape> out;
    for (const geometry::Shape& s : shapes) out.push_back({s, Vec3::Zero()});
    return out;
  }

  static Obstacle makeObstacle(const geometry::MovingShape& m, double t) {
    const geometry::Shape now = geometry::shapeAt(m, t);
    auto object = [](const FclObject& f) {
      auto o = std::make_unique<fcl::CollisionObjectd>(f.geometry, f.pose);
      o->computeAABB();
      return o;
    };
    return {m, object(toFcl(now, false)), object(toFcl(now, true))};
  }

  // (in contact, distance) of a pair: a, b for collide; da, db for distance.
  std::pair<bool, double> pair(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& da,
                               const fcl::CollisionObjectd& b, const fcl::CollisionObjectd& db) const {
    if (std::isfinite(range_)) {
      fcl::AABBd grown = da.getAABB();
      grown.expand(fcl::Vector3d::Constant(range_));
      if (!grown.overlap(db.getAABB())) return {false, range_};
    }
    if (a.getAABB().overlap(b.getAABB())) {
      fcl::CollisionRequestd creq(1, true);
      fcl::CollisionResultd cres;
      fcl::collide(&a, &b, creq, cres);
      if (cres.isCollision()) {
        double depth = 0.0;
        for (std::size_t i = 0; i < cres.numContacts(); ++i)
          depth = std::max(depth, cres.getContact(i).penetration_depth);
        return {true, -std::max(depth, 1e-12)};
      }
    }
    fcl::DistanceRequestd req;
    req.distance_tolerance = 1e-9;
    fcl::DistanceResultd res;
    fcl::distance(&da, &db, req, res);
    return {false, std::min(res.min_distance, range_)};
  }

  const Chain& chain_;
  ChainData kin_;
  double range_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> links_;
  std::vector<Obstacle> obstacles_;
  std::vector<std::pair<int, int>> self_pairs_;
};

}  // namespace impnav::fclcheck
