// The benchmark's independent judge (docs/benchmark.md): FCL (Debian libfcl-dev) decides whether
// a recorded posture of the arm collides with the scene or with itself, and how close it came.
// Independent of impnav's geometry: the FCL shapes are built from the file's ChainShape and the
// scene's shapes directly, posed by chainKinematics (checked against MuJoCo in tests/model); the
// verdict is fcl::collide on every pair whose axis-aligned boxes (FCL's own) overlap, the
// clearance fcl::distance on the pairs whose boxes come within kJudgeRange (beyond it the
// clearance is reported as kJudgeRange). Self pairs: those the controller and the planner use
// (ArmCollision::selfPairs, the shapes of non-adjacent bodies that do not touch at the zero or
// the home posture).
#pragma once

#include <fcl/fcl.h>

#include <memory>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"

namespace impnav::clutter {

inline constexpr double kJudgeRange = 0.05;  // [m]

struct JudgedPosture {
  bool collision = false;                 // any pair in contact (FCL collide)
  double clearance = kJudgeRange;         // min link–obstacle distance, capped [m] (< 0: depth)
  double self_clearance = kJudgeRange;    // min self-pair distance, capped [m]
};

class FclJudge {
 public:
  FclJudge(const Chain& chain, const std::vector<geometry::Shape>& obstacles,
           const std::vector<ShapePair>& self_pairs);
  JudgedPosture judge(const ChainVec& q);

 private:
  const Chain& chain_;
  ChainData kin_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> links_, obstacles_;
  std::vector<ShapePair> self_pairs_;
};

}  // namespace impnav::clutter
