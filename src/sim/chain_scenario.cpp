#include "impnav/sim/chain_scenario.hpp"

#include <fmt/format.h>

namespace impnav {

ChainObstacle chainObstacle(const geometry::Shape& shape, int index, const Vec3& velocity) {
  ChainObstacle o;
  o.shape = {shape, velocity};
  o.index = index;
  o.label = fmt::format("obstacles[{}]", index);
  return o;
}

std::vector<geometry::MovingShape> movingShapes(const std::vector<ChainObstacle>& obstacles) {
  std::vector<geometry::MovingShape> out;
  out.reserve(obstacles.size());
  for (const ChainObstacle& o : obstacles) out.push_back(o.shape);
  return out;
}

double selfPairNear(const ChainScenario& s) {
  return s.repulsion.self.enabled ? 2.0 * s.repulsion.self.range : 0.0;
}

}  // namespace impnav
