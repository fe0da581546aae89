// An independent collision checker for recorded joint trajectories of a chain arm, on FCL
// (Debian libfcl-dev, linked to the tests only): for each recorded posture, the smallest distance
// between any of the arm's collision shapes and any obstacle, and between any two shapes of
// non-adjacent bodies. Used by the tests to judge "collision-free", never by the controller.
//
// Independent of the controller's sensing: the shapes are built for FCL straight from the
// file's ChainShape (fcl::Capsule / Sphere / Cylinder / Box in the body frame given by
// chainKinematics, which is checked against MuJoCo in tests/model), and the distances are FCL's
// (GJK/libccd at distance_tolerance 1e-9; when penetrating, minus FCL's contact depth).
// A half-space obstacle is FCL's Halfspace for the collision test and a 20 m box whose top face
// is the plane for the distance.
#pragma once

#include <fcl/fcl.h>

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "geometry/fcl_oracle.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"
#include "impnav/model/chain_kinematics.hpp"

namespace impnav::testsupport {

struct ArmStepClearance {
  double obstacles = std::numeric_limits<double>::infinity();  // min link–obstacle [m]
  int shape = -1;                                              // its Chain::shapes index
  double self = std::numeric_limits<double>::infinity();       // min over non-adjacent pairs [m]
  bool collision = false;                                      // FCL collide() on any pair
};

class FclArmChecker {
 public:
  // `self_pairs`: the shape pairs checked for self-collision (default: every pair of shapes on
  // bodies neither equal nor adjacent).
  FclArmChecker(const Chain& chain, std::span<const geometry::MovingShape> obstacles)
      : chain_(chain), obstacles_(obstacles.begin(), obstacles.end()), kin_(makeChainData(chain)) {
    for (const ChainShape& s : chain.shapes) geometries_.push_back(geometryOf(s));
    const int n = static_cast<int>(chain.shapes.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (std::abs(chain.shapes[static_cast<std::size_t>(a)].body -
                     chain.shapes[static_cast<std::size_t>(b)].body) > 1)
          self_pairs_.push_back({a, b});
  }

  void setSelfPairs(std::vector<std::pair<int, int>> pairs) { self_pairs_ = std::move(pairs); }

  // The clearances at posture q and time t [s].
  ArmStepClearance check(const ChainVec& q, double t) {
    chainKinematics(chain_, kin_, q);
    std::vector<fcl::CollisionObjectd> links;
    links.reserve(geometries_.size());
    for (std::size_t i = 0; i < geometries_.size(); ++i) {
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
      links.emplace_back(geometries_[i], x);
    }
    ArmStepClearance out;
    for (const geometry::MovingShape& o : obstacles_) {
      const geometry::Shape now = geometry::shapeAt(o, t);
      const geometry::testsupport::FclObject fd = geometry::testsupport::toFcl(now, true);
      const geometry::testsupport::FclObject fc = geometry::testsupport::toFcl(now, false);
      fcl::CollisionObjectd od(fd.geometry, fd.pose), oc(fc.geometry, fc.pose);
      for (std::size_t i = 0; i < links.size(); ++i) {
        const double r = distance(links[i], od);
        if (r < out.obstacles) {
          out.obstacles = r;
          out.shape = static_cast<int>(i);
        }
        out.collision = out.collision || collide(links[i], oc);
      }
    }
    for (const auto& [a, b] : self_pairs_) {
      const double r =
          distance(links[static_cast<std::size_t>(a)], links[static_cast<std::size_t>(b)]);
      out.self = std::min(out.self, r);
      out.collision = out.collision ||
                      collide(links[static_cast<std::size_t>(a)], links[static_cast<std::size_t>(b)]);
    }
    return out;
  }

 private:
  static std::shared_ptr<fcl::CollisionGeometryd> geometryOf(const ChainShape& s) {
    switch (s.kind) {
      case ChainShape::Kind::sphere: return std::make_shared<fcl::Sphered>(s.radius);
      case ChainShape::Kind::capsule: return std::make_shared<fcl::Capsuled>(s.radius, s.length);
      case ChainShape::Kind::cylinder: return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
      case ChainShape::Kind::box: return std::make_shared<fcl::Boxd>(s.size);
    }
    return std::make_shared<fcl::Sphered>(s.radius);
  }
  // The distance when apart; when FCL's collide() finds contact, minus its penetration depth
  // (FCL's signed-distance EPA asserts on some capsule pairs, its contact EPA does not).
  static double distance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
    fcl::CollisionRequestd creq(1, true);
    fcl::CollisionResultd cres;
    fcl::collide(&a, &b, creq, cres);
    if (cres.isCollision()) {
      double depth = 0.0;
      for (std::size_t i = 0; i < cres.numContacts(); ++i)
        depth = std::max(depth, cres.getContact(i).penetration_depth);
      return -std::max(depth, 1e-12);
    }
    fcl::DistanceRequestd req;
    req.distance_tolerance = 1e-9;
    fcl::DistanceResultd res;
    fcl::distance(&a, &b, req, res);
    return res.min_distance;
  }
  static bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    fcl::collide(&a, &b, req, res);
    return res.isCollision();
  }

  const Chain& chain_;
  std::vector<geometry::MovingShape> obstacles_;
  ChainData kin_;
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries_;
  std::vector<std::pair<int, int>> self_pairs_;
};

}  // namespace impnav::testsupport
