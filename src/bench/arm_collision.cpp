#include "impnav/bench/arm_collision.hpp"

#include <algorithm>

#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"

namespace impnav::bench {

ArmCollision::ArmCollision(const Chain& chain, std::vector<geometry::Shape> obstacles,
                           std::span<const ChainVec> reference)
    : chain_(chain),
      model_(makeArmRepulsionModel(chain, 0, reference)),
      data_(makeArmRepulsionData(chain, model_)),
      kin_(makeChainData(chain)),
      obstacles_(std::move(obstacles)) {
  for (const geometry::Shape& o : obstacles_) obstacle_bounds_.push_back(geometry::boundOf(o));
}

void ArmCollision::pose(const ChainVec& q) {
  ++queries_;
  chainKinematics(chain_, kin_, q);
  poseArm(chain_, model_, data_, kin_);
}

ArmClearance ArmCollision::clearance(const ChainVec& q, double cutoff) {
  pose(q);
  ArmClearance out;
  out.obstacles = out.self = cutoff;
  for (std::size_t i = 0; i < data_.posed.size(); ++i)
    for (std::size_t k = 0; k < obstacles_.size(); ++k) {
      if (!geometry::mayBeWithin(data_.link_bounds[i], obstacle_bounds_[k], out.obstacles)) continue;
      const double d = geometry::signedDistance(data_.posed[i], obstacles_[k]).distance;
      if (d < out.obstacles) {
        out.obstacles = d;
        out.shape = static_cast<int>(i);
        out.obstacle = static_cast<int>(k);
      }
    }
  for (const ShapePair& p : model_.self_pairs) {
    const auto a = static_cast<std::size_t>(p.a), b = static_cast<std::size_t>(p.b);
    if (!geometry::mayBeWithin(data_.link_bounds[a], data_.link_bounds[b], out.self)) continue;
    out.self = std::min(out.self, geometry::signedDistance(data_.posed[a], data_.posed[b]).distance);
  }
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
