#include "fcl_judge.hpp"

#include <algorithm>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_kinematics.hpp"

namespace impnav::clutter {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> linkGeometry(const ChainShape& s) {
  switch (s.kind) {
    case ChainShape::Kind::sphere: return std::make_shared<fcl::Sphered>(s.radius);
    case ChainShape::Kind::capsule: return std::make_shared<fcl::Capsuled>(s.radius, s.length);
    case ChainShape::Kind::cylinder: return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
    case ChainShape::Kind::box: return std::make_shared<fcl::Boxd>(s.size);
  }
  return std::make_shared<fcl::Sphered>(s.radius);
}

// FCL's capsule and cylinder lie along their local z axis, centred.
fcl::Transform3d alongAxis(const Vec3& centre, const Vec3& axis) {
  fcl::Transform3d x = fcl::Transform3d::Identity();
  x.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis.normalized()).toRotationMatrix();
  x.translation() = centre;
  return x;
}

std::unique_ptr<fcl::CollisionObjectd> obstacleObject(const geometry::Shape& s) {
  fcl::Transform3d x = fcl::Transform3d::Identity();
  std::shared_ptr<fcl::CollisionGeometryd> g;
  if (const auto* b = std::get_if<geometry::Box>(&s)) {
    g = std::make_shared<fcl::Boxd>(b->size);
    x.linear() = b->rotation;
    x.translation() = b->center;
  } else if (const auto* c = std::get_if<geometry::Capsule>(&s)) {
    g = std::make_shared<fcl::Capsuled>(c->radius, (c->b - c->a).norm());
    x = alongAxis(0.5 * (c->a + c->b), c->b - c->a);
  } else if (const auto* p = std::get_if<geometry::Sphere>(&s)) {
    g = std::make_shared<fcl::Sphered>(p->radius);
    x.translation() = p->center;
  } else if (const auto* y = std::get_if<geometry::Cylinder>(&s)) {
    g = std::make_shared<fcl::Cylinderd>(y->radius, y->height);
    x = alongAxis(y->center, y->axis);
  } else {
    throw Error("the FCL judge takes no half-spaces (the benchmark's scenes have none)");
  }
  auto o = std::make_unique<fcl::CollisionObjectd>(g, x);
  o->computeAABB();
  return o;
}

bool near(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b, double margin) {
  fcl::AABBd box = a.getAABB();
  if (margin > 0.0) box.expand(fcl::Vector3d::Constant(margin));
  return box.overlap(b.getAABB());
}

// (in contact, signed distance capped at kJudgeRange) of a pair whose boxes come near.
std::pair<bool, double> pairDistance(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  if (!near(a, b, kJudgeRange)) return {false, kJudgeRange};
  if (near(a, b, 0.0)) {
    fcl::CollisionRequestd creq(1, true);
    fcl::CollisionResultd cres;
    fcl::collide(&a, &b, creq, cres);
    if (cres.isCollision()) {
      double depth = 0.0;
      for (std::size_t i = 0; i < cres.numContacts(); ++i)
        depth = std::max(depth, cres.getContact(i).penetration_depth);
      return {true, -depth};
    }
  }
  fcl::DistanceRequestd req;
  req.distance_tolerance = 1e-6;
  fcl::DistanceResultd res;
  fcl::distance(&a, &b, req, res);
  return {false, std::min(res.min_distance, kJudgeRange)};
}

}  // namespace

FclJudge::FclJudge(const Chain& chain, const std::vector<geometry::Shape>& obstacles,
                   const std::vector<ShapePair>& self_pairs)
    : chain_(chain), kin_(makeChainData(chain)), self_pairs_(self_pairs) {
  for (const ChainShape& s : chain.shapes)
    links_.push_back(std::make_unique<fcl::CollisionObjectd>(linkGeometry(s)));
  for (const geometry::Shape& o : obstacles) obstacles_.push_back(obstacleObject(o));
}

JudgedPosture FclJudge::judge(const ChainVec& q) {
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
  JudgedPosture out;
  for (const auto& link : links_)
    for (const auto& obstacle : obstacles_) {
      const auto [contact, d] = pairDistance(*link, *obstacle);
      out.collision = out.collision || contact;
      out.clearance = std::min(out.clearance, d);
    }
  for (const ShapePair& sp : self_pairs_) {
    const auto [contact, d] = pairDistance(*links_[static_cast<std::size_t>(sp.a)],
                                           *links_[static_cast<std::size_t>(sp.b)]);
    out.collision = out.collision || contact;
    out.self_clearance = std::min(out.self_clearance, d);
  }
  return out;
}

}  // namespace impnav::clutter
