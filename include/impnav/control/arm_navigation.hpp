// Trap detection and escape for arms from files (sim/chain_scenario.hpp): Surface Navigation
// (thesis 4.5.2, navigation.hpp) around obstacles of every shape (sphere, box, capsule, cylinder,
// plane; static or moving), for the whole arm, with whole-arm repulsion (arm_repulsion.hpp)
// acting all the time so that no link touches.
//
// Shapes, not sphere centres. For an obstacle B and a point x (geometry/distance.hpp):
//   surfacePoint(B, x): the closest point p of B's surface, the signed distance d and the
//   outward unit normal V1 = (x − p)/|x − p| (the direction that increases d at rate 1; inside B,
//   the direction of the shortest way out).
//   The line of sight a→b is blocked by B when the segment a–b meets B (signed distance of the
//   segment, a capsule of radius 0, to B <= 0): blockingObstacle returns the blocking obstacle
//   nearest a, or −1.
//
// Trap (whole arm): the tool speed |ẋ| stays below `trap_speed` for `trap_time` while the tool is
// away from the target (|x_d − x| > tolerance, the scenario's success tolerance) and some link
// shape is within the repulsion range R of an obstacle. Two kinds:
//   tool trap   the line of sight x→x_d is blocked: the blocker is the obstacle it meets first;
//   link trap   the line of sight is free but a link is held: the holder is the obstacle of the
//               closest link–obstacle pair (an elbow or forearm on a bar, a hand in a gap).
// Without `controller.navigation` a trap is only detected and reported (once while it lasts), as
// for the thesis arms; with it an episode of navigation starts (mode `navigation`):
//
//   tool episode (the thesis' SNS, on the shapes): attraction off, the tool gets
//     F = Ks Vs/|Vs| − K max(0, d − R) V1 − B ẋ,  Vs = V1 × N0,
//     V1 = outward normal at the tool of the obstacle closest to it (as the thesis: the closest
//     obstacle, so that with a fixed axis the tangents of neighbours alternate along their seams),
//     d the tool's distance to it,
//     N0 fixed at the start: the shortest way round (episodeAxis: of the thesis' tangent
//     V2 × V1-based and its turns by 45° about V1, the one the shape reaches least far along);
//   the middle term (the impedance's own stiffness K, only while the tool is beyond the range
//   and no link is within it) keeps the arm at the edge of the range instead of drifting off
//   along the tangent — a wall follower — so that it goes round the shape, not out to the edge
//   of the workspace;
//   the first two given to the impedance law as a target x + F_s/K at rest (so that
//   K (x_d' − x) − B ẋ = F exactly):
//   the orientation part of a 6-D pose task, the null space and the joint-limit dampers act as
//   always. It ends when the line of sight is free.
//   link episode: the attraction stays on (the tool's way is free), and the held link gets a
//     tangential force along Vs = V1 × N0 at its closest point p to the holder (V1 the holder's
//     outward normal there, N0 chosen at the start as above), in the decoupled form of the
//     repulsion (arm_repulsion.hpp): τ = g m Ks, g = Jpᵀ Vs/|Vs|, m = 1/(gᵀ M⁻¹ g + λ²).
//     With `every_held_link` (off by default: docs/trap-escape.md has why) every other body b
//     with a shape within R of the holder gets its own such force too, at its own closest point
//     p_b to the holder along its own tangent V1_b × N0 (V1_b the holder's outward normal at p_b,
//     the same axis N0), each decoupled and at the full gain: τ = Ks Σ_b g_b m_b. An arm held at
//     several links at once (a forearm and a wrist on a bar) then moves them all round the holder
//     about N0, instead of pulling the closest one round while the others stay pressed on it.
//     The links slide round the holder's surface (over a bar, along a board to its edge, out of a
//     gap). The held point p is the closest point of any link shape to the holder at each step;
//     the episode ends when no link is within R of the holder, p's line of sight is free (the
//     segment p → p + (x_d − x): the point carried along the tool's remaining way, misses the
//     holder) and the tool's is free too.
// Every link's repulsion keeps acting in both kinds (the thesis switched the tool's off: a point
// on a tangent cannot hit what it goes round, a whole arm can).
//
// Not oscillating for ever: the sense N0 of an episode is fixed; a stall while navigating (the
// tool, or in a link episode the held point, slower than trap_speed for trap_time) reverses it
// (thesis 4.5: "seek a feasible path on the other side"); a second stall turns the axis a right
// angle about V1 (N0 ← V1 × N0: the tangent across the first one, over the obstacle instead of
// round it — a bar held across a link has its way out along the bar, not round it); a third
// reverses that; a fourth ends the episode. So the four tangent directions are tried once each.
// Reaching a singularity or a joint limit on the tangent (the impedance's inverse damped, a
// joint-limit damper acting: the way is not feasible for the arm) counts as a stall at once.
// With `stall_by_progress` (off by default: docs/trap-escape.md has why) no progress is a stall
// too: the episode's point — the tool point, or in a link episode the held point taken as a point
// fixed in its body — moved less than trap_speed × trap_time net over a window of trap_time
// (windows restart at every start and change of direction). A held point that vibrates round
// where it is peaks above trap_speed again and again and resets the speed test, not this one.
// Without `link_attraction` (on by default) a link episode gives the tool a target at rest where
// it is (only its damping acts), as a tool episode turns the attraction off.
// The sense is remembered: a new episode on the same obstacle starts with the sense the last one
// ended with.
// A trap that recurs at the same place: when a trap is declared with the tool within R of where
// the last one was declared, and the last episode ended because its way was free, that end test
// was fooled there (the tool point sees the target through a slot narrower than the hand: the
// arm comes back to the same trap). The new episode then ends only when, besides its own test,
// the tool body's shapes carried along the tool's remaining way x_d − x miss every obstacle
// (bodySweepFree: the hand's line of sight, not the point's); it stays so while the trap keeps
// recurring there. At most `max_episodes` episodes are started in a run; after that traps are only
// reported. So every run has at most max_episodes × 3 changes of direction.
//
// All state is in ArmNavigationState, sized once (makeArmNavigationState): the step allocates
// nothing and does no I/O.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/joint_stops.hpp"
#include "impnav/control/navigation.hpp"
#include "impnav/control/params.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"

namespace impnav {

// The closest surface point of an obstacle to a point x.
struct SurfacePoint {
  double distance = 0.0;           // signed, x to the shape [m] (< 0: x inside)
  Vec3 point = Vec3::Zero();       // on the shape's surface [m]
  Vec3 outward = Vec3::UnitX();    // unit, from the surface toward x (out of the shape) [-]
};

SurfacePoint surfacePoint(const geometry::Shape& obstacle, const Vec3& x);

// True when the segment a–b meets the shape (signed distance <= 0).
bool segmentBlocked(const geometry::Shape& obstacle, const Vec3& a, const Vec3& b);

// The index of the obstacle that blocks the segment a→b nearest to a (smallest distance from a),
// or −1 when every obstacle misses it.
int blockingObstacle(std::span<const geometry::Shape> obstacles, const Vec3& a, const Vec3& b);

// How far a shape reaches beyond the point p along the unit direction t: max over its points y
// of t · (y − p) [m] (its support function at t, less t · p).
double extentAlong(const geometry::Shape& shape, const Vec3& p, const Vec3& t);
// The same over the obstacles `which` (indices into `obstacles`): their largest.
double extentAlong(std::span<const geometry::Shape> obstacles, std::span<const int> which,
                   const Vec3& p, const Vec3& t);

// The axis N0 of a new episode at the obstacles' point p (outward normal V1 there; V2 the target's
// direction): of eight tangents t — the thesis' one (V2's part along the surface; navigationAxis'
// rule when V2 is straight behind) and its turns by 45° about V1 — the one along which the
// obstacles `which` (those holding the arm) reach least beyond p: the shortest way round (the
// nearest edge of a board, over the walls of a bin, round a bar rather than along it); ties
// (within 1 mm) go to the earlier. Returned as N0 = t × V1 (so V1 × N0 = t).
Vec3 episodeAxis(std::span<const geometry::Shape> obstacles, std::span<const int> which,
                 const Vec3& p, const Vec3& outward, const Vec3& to_target);

// True when every shape of `body` (posed in `posed`, the link shapes in the base frame) translated
// along d by any fraction in [0, 1] misses every obstacle (signed distance > 0), sampled at steps
// no longer than half the thinnest of those shapes (its radius, or half its smallest box edge;
// at least 1 mm). Allocates nothing.
bool bodySweepFree(const Chain& chain, std::span<const geometry::Shape> posed, int body,
                   std::span<const geometry::Shape> obstacles, const Vec3& d);

enum class ArmTrap { none, tool, link };
const char* toString(ArmTrap kind);

struct ArmNavigationParams {
  NavigationParams law;            // controller.navigation: Ks [m/s^2], trap_speed [m/s],
                                   // trap_time [s]; enabled = escape (else detection only)
  double range = 0.0;              // R of controller.repulsion [m]: "near" an obstacle
  double tolerance = 0.002;        // success.tolerance [m]: beyond it the tool is away
  double stiffness = 4.0;          // K of the impedance [1/s^2] (the tool force as a target)
  double singular_threshold = 1e-3;  // ε, λmax² of the link force's mass (arm_repulsion.hpp)
  double max_damping2 = 1e-3;
  int max_episodes = 8;            // episodes started in a run at most
  bool every_held_link = false;    // link episodes: a tangent for every body within R of the
                                   // holder, not only the closest one's
  bool stall_by_progress = false;  // a stall is also less than trap_speed × trap_time of net
                                   // motion of the episode's point over trap_time (off by
                                   // default: docs/trap-escape.md has why)
  bool link_attraction = true;     // link episodes: the tool's attraction stays on (false: the
                                   // tool's target is at rest where it is, as in a tool episode)
};

struct ArmNavigationState {
  NavigationState<3> nav;          // mode, slow_time, axis N0, trap_detected, episodes
  ArmTrap kind = ArmTrap::none;    // of the current episode
  int obstacle = -1;               // its blocker / holder (index into the obstacles)
  int shape = -1;                  // link episodes: the held shape of this step (Chain::shapes)
  int reversals = 0;               // changes of direction in this episode (0..3)
  bool was_limited = false;        // the arm was at a singularity / joint limit last step
  std::vector<int> cluster;        // scratch: the obstacles of an episode's axis choice
  int last_obstacle = -1;          // the remembered sense: the last episode's obstacle ...
  Vec3 last_axis = Vec3::UnitZ();  // ... and the axis it ended with
  ArmTrap last_trap = ArmTrap::none;  // the kind of the last trap detected
  Vec3 trap_x = Vec3::Zero();      // the tool point where the last trap was declared [m] ...
  bool has_trap_x = false;         // ... once one was
  bool last_freed = false;         // the last episode ended because its way was free
  bool strict = false;             // this episode's end also needs bodySweepFree (a recurrence)
  int recurrences = 0;             // traps declared that recurred (strict episodes started)
  // The step's outputs:
  bool trap_now = false;           // a trap was detected at this step
  Vec3 tool_force = Vec3::Zero();  // tool episodes: Ks Vs/|Vs| [m/s^2]
  bool tool_target = false;        // the tool's target is x + tool_force / K at rest (a tool
                                   // episode; a link episode without link_attraction)
  ChainVec tau;                    // link episodes: the link force's torque [N m] (n)
  int held_bodies = 0;             // link episodes: the bodies given a tangent at this step
  Vec3 held_point = Vec3::Zero();  // link episodes: the held point of this step [m]
  // The progress window of the stall test: the episode's point at its start (-2: the tool
  // point; else a body and the point fixed in it), and the time since [s].
  int window_body = -1;            // -1: no window yet
  Vec3 window_local = Vec3::Zero();  // in the body's frame [m]
  Vec3 window_start = Vec3::Zero();  // in the base frame [m]
  double window_time = 0.0;
  // scratch
  ChainJacobian J;                 // 3 x n
  ChainVec g, Minv_g;              // n
  std::vector<double> body_distance;  // per body: its closest shape's distance to the holder [m]
  std::vector<Vec3> body_point;    // ... that shape's closest point [m]
  std::vector<Vec3> body_normal;   // ... and the unit normal from it toward the holder
};

ArmNavigationState makeArmNavigationState(const Chain& chain, std::size_t max_obstacles);

// One step: trap detection, episode start / end / reversal, and the escape's force for the state
// whose kinematics and M factor are `kin` (ChainImpedanceData::model) and whose repulsion
// contacts and obstacles at the step's time are `arm` (armRepulsionTorque at this state).
// x, ẋ: tool point and velocity; xd: target point; qd: joint rates; arm_limited: the impedance's
// inverse was damped (near a singularity) or a joint-limit damper acted at this step.
// Sets s.nav.mode and s.trap_now; in a tool episode s.tool_force, in a link episode s.tau (else
// zero). With `lock` (control/joint_stops.hpp) holding joints, the link force's g has their
// entries zeroed and its mass is that of the arm with them held. Allocates nothing.
void armNavigationStep(const Chain& chain, const ArmNavigationParams& p, ArmNavigationState& s,
                       const ChainData& kin, const ArmRepulsionData& arm,
                       std::size_t obstacle_count, const ChainVec& qd, const Vec3& x,
                       const Vec3& xdot, const Vec3& xd, bool arm_limited, double dt,
                       const JointLock* lock = nullptr);

}  // namespace impnav
