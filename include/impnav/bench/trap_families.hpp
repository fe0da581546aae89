// Seeded trap families for the whole-arm trap escape (control/arm_navigation.hpp,
// docs/trap-escape.md): scenes where the impedance controller with whole-arm repulsion stops
// short of its target, for the bundled Panda and UR5e and for the thesis elbow arm as a URDF with
// capsule links (robots/elbow3.urdf). Each scene is made from its seed alone, as a ChainScenario (the
// scenario path, as a file would give it) with the navigation off; withEscape turns it on.
//
// Every scene: a start posture (the arm's nominal start — the Panda reaching out, its tool 0.56 m
// from the base axis, 0.43 m high; the UR5e reaching out, its flange 0.58 m from the base axis,
// 0.44 m high, pointing down; elbow3 at (−0.6, 0.9, −1.3) — each joint moved by up to ±0.15 rad)
// and
// a target tool point, then the family's obstacles. Lengths scale with the arm (`scale`: 1 for
// the Panda and the UR5e, 0.7 for elbow3, whose reach is 0.6 m). The frame of the straight tool path: d the
// unit direction start tool → target, h = unit(z × d) (horizontal, across), v = d × h.
//   box    a sideways move (joint 1 turned by 0.8–1.2 rad, the others by ±0.15); a box across
//          the path at 45–60 % of its way, a vertical edge toward the start (turned 30–60° about
//          z from the path), 0.20–0.34 wide and high, 0.06–0.12 deep
//   bin    the same move; a bin (three walls 2–3 cm thick: a back wall across the path and two
//          side walls along it, inner width 0.20–0.30, depth 0.12–0.20, height 0.20–0.34)
//          open toward the start, its back wall at 55–65 % of the way: a concave trap
//   shelf  the tool moves down (0.22–0.32) and out (0.05–0.15 away from the base axis); a
//          horizontal board (2 cm, 0.30–0.45 square) over the target, its underside 3–6 cm above
//          the highest point of the target posture's tool body, shifted 0–8 cm away from the base;
//          when that board's top is above the drawn start's tool point (an arm whose tool body
//          stands high above its tool point: the Panda's hand and wrist, ~0.34 m), the start is
//          raised (IK from the drawn start) to 5 cm above the board's top: the start above it
//   bar    the sideways move; a long bar (capsule, radius 1.5–3 cm, 0.4–0.7 long) across the
//          forearm's sweep where it has gone 50–70 % of its way (the baseline: the impedance
//          alone, no obstacle), perpendicular to the sweep and to the forearm; the tool's straight
//          path stays `tool_margin` clear of it (the tool's way is free)
//   gap    the sideways move; a wall of two boxes across the path at 45–60 % of its way (each
//          0.15–0.30 wide, 0.30–0.44 high, 4–8 cm thick) leaving a slot 40–80 % as wide as the
//          thinnest shape of the hand/wrist (`link_width`), turned −45..45° about the path; the
//          tool's straight path goes through the slot (its line of sight is free)
// Conditions (else the seed's stream draws again, up to kTrapDraws times; then valid = false):
// the start and the target's IK posture ≥ 3 cm (× scale) from every obstacle, self pairs ≥ 5 mm;
// box, bin, shelf: the straight tool path blocked; bar, gap: free.
// Scenario: K = B = 4, repulsion Ko = 3000 (Panda, UR5e) / 5000 (elbow3, the thesis'), R = 0.05,
// Bo = 10, self-collision on, navigation Ks = 1 (the thesis' SNS gain) with the default
// trap_speed, trap_time; dt 2 ms, Euler, 25 s, tolerance 5 mm, every 5th step recorded.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "impnav/model/chain.hpp"
#include "impnav/sim/chain_scenario.hpp"

namespace impnav::bench {

enum class TrapFamily { box, bin, shelf, bar, gap };
inline constexpr int kTrapFamilyCount = 5;
inline constexpr int kTrapDraws = 100;

const char* toString(TrapFamily f);
// "box" ... "gap"; throws impnav::Error naming the word and the families otherwise.
TrapFamily trapFamilyFrom(const std::string& word);

// An arm with what the families need of it.
struct TrapArm {
  std::string name;                    // "panda" | "ur5e" | "elbow3"
  std::string file;                    // the URDF it was read from
  std::shared_ptr<const Chain> chain;
  ChainVec start;                      // the nominal start posture [rad]
  ChainVec reference;                  // the self pairs' reference posture (robot.home) [rad]
  int forearm_body = 0;                // the body whose sweep the bar crosses
  double scale = 1.0;                  // lengths of the scenes [-]
  double swing_min = 0.8, swing_max = 1.2;  // the sideways move: joint 1 turned by [rad]
  double tool_margin = 0.0;            // bar: tool path ↔ bar [m] (the hand's reach past the tool)
  double link_width = 0.0;             // gap: the thinnest hand/wrist shape's width [m]
  double repulsion_gain = 3000.0;      // Ko [1/(m s^2)]
};

// The bundled Panda (robots/panda.urdf), the bundled UR5e (robots/ur5e.urdf) or the thesis elbow arm (robots/elbow3.urdf, found next
// to the sources like the bundled arms); throws impnav::Error otherwise.
TrapArm makeTrapArm(const std::string& name);

struct TrapScene {
  TrapFamily family = TrapFamily::box;
  std::uint64_t seed = 0;
  bool valid = false;
  int draws = 0;
  ChainScenario scenario;              // navigation off
  double start_clearance = 0.0;        // [m]
  double target_clearance = 0.0;       // at the target's IK posture [m]
};

TrapScene makeTrapScene(const TrapArm& arm, TrapFamily family, std::uint64_t seed);

// The scene's scenario with the escape on (controller.navigation {gain: Ks}) or off.
ChainScenario withEscape(const ChainScenario& s, bool on);

}  // namespace impnav::bench
