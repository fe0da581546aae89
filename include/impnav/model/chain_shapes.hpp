// The collision shapes of a chain arm (ChainShape, chain.hpp) as geometry shapes
// (geometry/shapes.hpp): each in its body frame once, and posed in the base frame from the
// kinematics state (ChainData) of one step.
//
//   sphere    centre = ChainShape::origin
//   capsule   segment origin ± (length/2) z_shape, z_shape = the shape frame's z axis in the body
//   cylinder  centre origin, axis z_shape, height = length
//   box       centre origin, rotation = the shape frame, size
// A shape of body -1 (the base) is posed by the identity: it never moves.
#pragma once

#include <cstddef>
#include <span>

#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

// The shape in its body frame.
geometry::LinkShape linkShapeOf(const ChainShape& s);

// base_T_body for body (0 .. dof-1; -1 = the base: identity) at the last chainKinematics.
// Inline: it is called per shape per step, and a returned transform read back from another
// function's stores costs more than the copy.
inline geometry::RigidTransform bodyPose(const ChainData& data, int body) {
  if (body < 0) return {};
  return {data.R[static_cast<std::size_t>(body)], data.p[static_cast<std::size_t>(body)]};
}

// Every shape of `chain` (in chain.shapes order) posed in the base frame at the q of the last
// chainKinematics; `link_shapes` are linkShapeOf of each (computed once by the caller), `out`
// has one entry per shape. Allocates nothing.
void poseChainShapes(const Chain& chain, const ChainData& data,
                     std::span<const geometry::LinkShape> link_shapes,
                     std::span<geometry::Shape> out);

}  // namespace impnav
