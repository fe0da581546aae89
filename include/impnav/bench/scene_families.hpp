// Seeded scene families of the cluttered-workspace benchmark (docs/benchmark.md), in the spirit
// of MotionBenchMaker's (Chamzas et al. 2022): for a bundled arm (Panda, UR5e) and a family, the
// problem of each index is made from its seed alone — the scene (static boxes and capsules), a
// collision-free start posture and a reachable, collision-free target tool point (with the IK
// posture that reaches it, checked by the collision checker, arm_collision.hpp).
//
// Frame: the arm's base frame, z up; every scene is built in a frame turned about z so that its
// x axis points where the arm's home tool point is (the arm's "front"). Heights are measured from
// the shoulder (the origin of body 1 at home), distances from the base axis. No floor: the arm
// stands on a pedestal. Families (sizes in m):
//   shelf   a shelf of 2 x 2 cubbies (back, sides, 3 boards, a divider; panels 2 cm; cubbies
//           0.26–0.32 high, 0.35–0.45 wide), open face toward the arm at 0.40–0.56; the target
//           inside a cubby, 50–75 % of the depth from the back
//   cage    a cube of 0.40–0.48 at 0.64–0.72 with floor and roof plates, a back plate, 4 corner
//           posts, an extra post in the front face (off centre) and a bar across one side
//           (capsules, radius 1.5 cm); the target inside
//   boxes   a table (top 0.15–0.30 below the shoulder) with 3–6 boxes on it; the target 6–15 cm
//           above the table, at least 6 cm from every box
//   bars    2–4 horizontal bars (capsules, radius 1.5–3 cm) and one vertical bar between the
//           home and a target low in front
//   under   a table (top near shoulder height, near edge 0.38–0.48 from the base) with two legs;
//           the target 12–25 cm under the table top
// Target postures: IK first from a seed that aims the hand (the wrist, `BenchArm::wrist`, solved
// for a point short of the target on the line from the base axis), then the start, the home and
// three seeded postures.
// Start: the home posture, each joint moved by up to ±0.15 rad, ≥ 3 cm from every obstacle, self
// pairs ≥ 5 mm. Target: its IK posture (chainInverseKinematics from the start, the home and
// seeded postures) ≥ 1.5 cm from every obstacle, self pairs ≥ 5 mm. A draw that breaks a
// condition is redrawn from the same seed's stream (up to kMaxDraws scenes).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"

namespace impnav::bench {

enum class SceneFamily { shelf, cage, boxes, bars, under };
inline constexpr int kFamilyCount = 5;
inline constexpr int kMaxDraws = 1000;  // the Panda cage needs ~45 on average (one draw in ~50 has a free target posture)

const char* toString(SceneFamily f);
// "shelf" ... "under"; throws impnav::Error naming the word and the families otherwise.
SceneFamily sceneFamilyFrom(const std::string& word);

// A bundled arm with what the benchmark needs of it.
struct BenchArm {
  std::string name;                    // "panda" | "ur5e"
  std::shared_ptr<const Chain> chain;
  ChainVec home;                       // the home posture [rad]
  double front_yaw = 0.0;              // direction of the home tool point about z [rad]
  double shoulder_z = 0.0;             // height of body 1's origin at home [m]
  Chain wrist;                         // the chain up to the wrist (IK seeds that aim the hand)
  double wrist_offset = 0.0;           // the wrist point's distance from the tool at home [m]
};

// "panda" or "ur5e" (bundled); throws impnav::Error otherwise.
BenchArm makeBenchArm(const std::string& name);

struct BenchProblem {
  std::string arm;
  SceneFamily family = SceneFamily::shelf;
  int index = 0;
  std::uint64_t seed = 0;
  bool valid = false;                  // false: kMaxDraws draws broke a condition
  int draws = 0;                       // scene draws used
  std::vector<geometry::Shape> obstacles;   // static, base frame
  ChainVec start_q;                    // [rad]
  Vec3 target = Vec3::Zero();          // tool point [m]
  ChainVec target_q;                   // an IK posture reaching it (collision-free) [rad]
  double start_clearance = 0.0;        // impnav's checker [m]
  double target_clearance = 0.0;       // at target_q [m]
};

// The seed of problem `index` of a family for an arm (a fixed hash of the three).
std::uint64_t problemSeed(const std::string& arm, SceneFamily family, int index);

// The problem of that seed (deterministic: the same on every machine and thread).
BenchProblem makeProblem(const BenchArm& arm, SceneFamily family, int index);

}  // namespace impnav::bench
