#include "impnav/bench/arm_collision.hpp"

#include <algorithm>

#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"

namespace impnav::bench {

ArmCollision::ArmCollision(const Chain& chain, std::vector<geometry::Shape> obstacles,
                           std::span<const ChainVec> reference)
    : chain_(chain),
      model_(makeArmRepulsionModel(chain, obstacles.size(), reference)),
      data_(makeArmRepulsionData(chain, model_)),
      kin_(makeChainData(chain)),
      obstacles_(std::move(obstacles)) {
  for (const geometry::Shape& o : obstacles_) {
    obstacle_bounds_.push_back(geometry::boundOf(o));
    moving_.push_back({o, Vec3::Zero()});
  }
}

void ArmCollision::pose(const ChainVec& q) {
  ++queries_;
  chainKinematics(chain_, kin_, q);
  poseArm(chain_, model_, data_, kin_);
}

ArmClearance ArmCollision::clearance(const ChainVec& q) {
  pose(q);
  armClearance(model_, data_, moving_, 0.0);
  ArmClearance out;
  out.obstacles = data_.clearance;
  out.self = data_.self_clearance;
  out.shape = data_.closest_shape;
  out.obstacle = data_.closest_obstacle;
  return out;
}

bool ArmCollision::isFree(const ChainVec& q, double obstacle_margin, double self_margin) {
  pose(q);
  for (std::size_t i = 0; i < data_.posed.size(); ++i)
    for (std::size_t k = 0; k < obstacles_.size(); ++k) {
      if (!geometry::mayBeWithin(data_.link_bounds[i], obstacle_bounds_[k], obstacle_margin)) continue;
      if (geometry::signedDistance(data_.posed[i], obstacles_[k]).distance <= obstacle_margin)
        return false;
    }
  for (const ShapePair& p : model_.self_pairs) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    if (!geometry::mayBeWithin(data_.link_bounds[a], data_.link_bounds[b], self_margin)) continue;
    if (geometry::signedDistance(data_.posed[a], data_.posed[b]).distance <= self_margin) return false;
  }
  return true;
}

}  // namespace impnav::bench
