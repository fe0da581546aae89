#include "impnav/model/chain_shapes.hpp"

#include <algorithm>
#include <cstddef>

namespace impnav {

geometry::LinkShape linkShapeOf(const ChainShape& s) {
  const Vec3 z = s.rotation.col(2);
  switch (s.kind) {
    case ChainShape::Kind::sphere: return geometry::Sphere{s.origin, s.radius};
    case ChainShape::Kind::capsule:
      return geometry::Capsule{s.origin - 0.5 * s.length * z, s.origin + 0.5 * s.length * z,
                               s.radius};
    case ChainShape::Kind::cylinder:
      return geometry::Cylinder{s.origin, z, s.length, s.radius};
    case ChainShape::Kind::box: return geometry::Box{s.origin, s.size, s.rotation};
  }
  return geometry::Sphere{s.origin, s.radius};
}

void poseChainShapes(const Chain& chain, const ChainData& data,
                     std::span<const geometry::LinkShape> link_shapes,
                     std::span<geometry::Shape> out) {
  const std::size_t n = std::min({chain.shapes.size(), link_shapes.size(), out.size()});
  for (std::size_t i = 0; i < n; ++i)
    out[i] = geometry::posed(link_shapes[i], bodyPose(data, chain.shapes[i].body));
}

}  // namespace impnav
