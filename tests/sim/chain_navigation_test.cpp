// Trap detection and escape on the chain path (src/sim/chain_simulate.cpp's navigation block,
// control/arm_navigation.hpp), judged on the recorded joints by the independent FCL checker
// (tests/support/fcl_arm_checker.hpp):
//   - a tool trap (the thesis elbow arm as robots/elbow3.urdf before a bin open toward it):
//     trapped without the escape; with it the tool goes round, reaches, and no link ever
//     penetrates (FCL on every recorded posture);
//   - a trap of a link only (the elbow held by a bar while the tool's way is free) is detected,
//     and escaped without touching;
//   - a trap that opens while the arm waits (a rising bin), one that closes in front of it (a
//     rising shutter);
//   - a Panda escape with a joint resting on its stop (trap scene box 24) touches nothing;
//   - an arm held at several links at once (a trap family's bar scene) escapes: every held body
//     gets its own tangent;
//   - a link episode whose speed test is fooled by a vibrating held point stalls by its lack of
//     progress (stall_by_progress) and escapes (a bar scene chosen by the default scheme's run);
//   - a Panda shelf escape with the joints repelled from their limits (joint_limit_repulsion)
//     reaches no stop and touches nothing;
//   - steps in navigation allocate nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "impnav/bench/trap_families.hpp"
#include "impnav/control/flags.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_inverse_kinematics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/alloc_counter.hpp"
#include "support/fcl_arm_checker.hpp"

namespace impnav {
namespace {

const std::filesystem::path kElbow3 = std::filesystem::path(IMPNAV_SOURCE_DIR) / "robots/elbow3.urdf";

std::shared_ptr<const Chain> elbow3() {
  static const auto c = std::make_shared<const Chain>(loadChainFile(kElbow3));
  return c;
}


// The thesis' SNS scene (fig4_5_5: K = B = 4, R = 0.05, Ko = 5000, Bo = 10, Ks = 1, Euler at
// 4 ms) on the elbow arm from its file, start and target 0.25 m either side of the obstacle.
ChainScenario elbow3Scene(const std::vector<geometry::Shape>& obstacles, bool escape,
                          const Vec3& start = Vec3(0.40, 0.25, 0.25),
                          const Vec3& target = Vec3(0.40, -0.25, 0.25)) {
  ChainScenario s;
  s.name = "elbow3_trap";
  s.robot = "elbow3";
  s.chain = elbow3();
  s.home = Vec3(0.5, 0.6, -1.2);
  const ChainIkResult ik = chainInverseKinematics(*s.chain, start, s.home);
  EXPECT_TRUE(ik.converged);
  s.start_q = ik.q;
  s.start_x = start;
  s.target.position = target;
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    s.obstacles.push_back(chainObstacle(obstacles[k], static_cast<int>(k)));
  s.repulsion.obstacles = {true, 5000.0, 0.05, 10.0};
  s.repulsion.self.enabled = true;
  s.navigation.enabled = escape;
  s.navigation.gain = 1.0;
  s.dt = 0.004;
  s.duration = 20.0;
  s.tolerance = 0.002;
  return s;
}

struct Judged {
  ChainSimResult run;
  double fcl_min = 1e9;       // link–obstacle, over the recorded rows [m]
  double fcl_self = 1e9;
  int navigation_rows = 0;
  int trap_rows = 0;
};

// self_pairs: judge the scenario's self pairs (those the controller repels, as the trap rates
// program does: an arm's adjacent shapes always touch), else every pair.
Judged runAndJudge(const ChainScenario& s, bool self_pairs = false) {
  Judged j;
  j.run = simulate(s);
  const std::vector<geometry::MovingShape> obstacles = movingShapes(s.obstacles);
  testsupport::FclArmChecker checker(*s.chain, obstacles);
  if (self_pairs) {
    const ArmRepulsionModel model = makeArmRepulsionModel(
        *s.chain, obstacles.size(), std::span<const ChainVec>(&s.home, 1), selfPairNear(s));
    std::vector<std::pair<int, int>> pairs;
    for (const ShapePair& p : model.self_pairs) pairs.emplace_back(p.a, p.b);
    checker.setSelfPairs(pairs);
  }
  for (const ChainStepRecord& r : j.run.records) {
    const testsupport::ArmStepClearance c = checker.check(r.q, r.t);
    j.fcl_min = std::min(j.fcl_min, c.obstacles);
    j.fcl_self = std::min(j.fcl_self, c.self);
    j.navigation_rows += r.mode == ControlMode::navigation;
    j.trap_rows += (r.flags & kFlagTrap) != 0;
  }
  return j;
}

// Step k of a loop stepped by hand, as simulate() steps it (sim/chain_simulate.cpp): the
// control, the plant, the joint stops.
void step(const ChainScenario& s, ChainLoop& loop, ChainStepRecord& rec, long k) {
  chainControl(s, loop, static_cast<double>(k) * s.dt, rec);
  chainAdvance(s, loop);
  applyJointStops(*s.chain, loop.plant, loop.q, loop.qd);
}

// The heap allocations of the 200 steps from step k.
std::size_t allocationsOf200Steps(const ChainScenario& s, ChainLoop& loop, ChainStepRecord& rec,
                                  long k) {
  return testsupport::countAllocations([&] {
    for (const long k0 = k; k < k0 + 200; ++k) step(s, loop, rec, k);
  });
}

// A bin (three walls 2 cm thick, 20 cm high) open toward the start, its back wall across the
// line start → target: a concave trap (a box face or edge alone is not one for this arm: the
// whole-arm repulsion on the forearm turns it aside).
std::vector<geometry::Shape> bin() {
  return {geometry::Box{Vec3(0.40, -0.01, 0.25), Vec3(0.24, 0.02, 0.2), Mat3::Identity()},
          geometry::Box{Vec3(0.29, 0.06, 0.25), Vec3(0.02, 0.14, 0.2), Mat3::Identity()},
          geometry::Box{Vec3(0.51, 0.06, 0.25), Vec3(0.02, 0.14, 0.2), Mat3::Identity()}};
}

// The elbow arm swings its tool sideways; a vertical bar stands where the elbow passes (at the
// elbow's distance from the base axis, from 12 cm below to 12 cm above it), 12 cm from the
// tool's straight path: only the arm is held, not the tool.
ChainScenario elbowBarScene(bool escape) {
  const Vec3 start(0.30, 0.30, 0.30), target(0.30, -0.30, 0.30);
  ChainScenario s = elbow3Scene({}, escape, start, target);
  ChainData kin = makeChainData(*s.chain);
  chainKinematics(*s.chain, kin, s.start_q);
  const Vec3 elbow = kin.p[2];
  const double r = std::hypot(elbow.x(), elbow.y());
  const geometry::Capsule bar{Vec3(r, 0.0, elbow.z() - 0.12), Vec3(r, 0.0, elbow.z() + 0.12), 0.02};
  return elbow3Scene({bar}, escape, start, target);
}

TEST(ChainNavigation, ABinTrapsTheToolWhichEscapesWithoutAnyLinkTouching) {
  const Judged plain = runAndJudge(elbow3Scene(bin(), false));
  EXPECT_TRUE(plain.run.metrics.trap_detected);
  EXPECT_FALSE(plain.run.metrics.reached);
  EXPECT_GT(plain.run.metrics.final_error, 0.2);
  EXPECT_EQ(plain.navigation_rows, 0);
  EXPECT_EQ(plain.trap_rows, 1);  // reported once while it lasts

  const Judged esc = runAndJudge(elbow3Scene(bin(), true));
  EXPECT_TRUE(esc.run.metrics.trap_detected);
  EXPECT_TRUE(esc.run.metrics.reached);
  EXPECT_LT(esc.run.metrics.final_error, 0.002);
  EXPECT_GT(esc.navigation_rows, 0);
  EXPECT_GT(esc.run.metrics.navigation_time, 0.0);
  // the independent checker: no link penetrates, at any recorded posture, self pairs included
  EXPECT_GT(esc.fcl_min, 0.0);
  EXPECT_GT(esc.fcl_self, 0.0);
  EXPECT_GT(*esc.run.metrics.min_clearance, 0.0);
}

TEST(ChainNavigation, AnArmHeldByItsElbowIsTrappedAndEscapes) {
  const ChainScenario s = elbowBarScene(false);
  const geometry::Shape bar = s.obstacles[0].shape.shape;
  const Vec3 target = s.target.position;
  // the tool's way is free (by more than the repulsion range)
  ASSERT_GT(geometry::signedDistance(geometry::Capsule{s.start_x, target, 0.0}, bar).distance, 0.1);
  ChainLoop loop = makeChainLoop(s);
  ChainStepRecord rec;
  bool trapped = false;
  ArmTrap kind = ArmTrap::none;
  for (long k = 0; static_cast<double>(k) * s.dt < s.duration && !trapped; ++k) {
    chainControl(s, loop, static_cast<double>(k) * s.dt, rec);
    if (loop.navigation.trap_now) {
      trapped = true;
      kind = loop.navigation.last_trap;
      // the tool point itself is out of the bar's range, its line of sight free; a link is in it
      EXPECT_GT(surfacePoint(bar, rec.x).distance, s.repulsion.obstacles.range);
      EXPECT_FALSE(segmentBlocked(bar, rec.x, target));
      EXPECT_LT(loop.arm_data.clearance, s.repulsion.obstacles.range);
      EXPECT_GT((rec.x - target).norm(), 0.1);
    }
    chainAdvance(s, loop);
    applyJointStops(*s.chain, loop.plant, loop.q, loop.qd);
  }
  EXPECT_TRUE(trapped);
  EXPECT_EQ(kind, ArmTrap::link);
  // without the escape it stays there; with it the arm goes round and no link touches
  const Judged plain = runAndJudge(s);
  EXPECT_FALSE(plain.run.metrics.reached);
  EXPECT_GT(plain.run.metrics.final_error, 0.2);
  const Judged esc = runAndJudge(elbowBarScene(true));
  EXPECT_TRUE(esc.run.metrics.reached);
  EXPECT_GT(esc.navigation_rows, 0);
  EXPECT_GT(esc.fcl_min, 0.0);
  EXPECT_GT(esc.fcl_self, 0.0);
}

// The bin of the first test rising at 3 cm/s: the trap opens while the arm waits. With and
// without the escape the trap is detected, then the tool reaches its target, and no link touches
// the moving walls (FCL at each row's time).
TEST(ChainNavigation, ATrapThatOpensWhileTheArmWaits) {
  for (bool escape : {false, true}) {
    ChainScenario s = elbow3Scene(bin(), escape);
    for (ChainObstacle& o : s.obstacles) o.shape.velocity = Vec3(0.0, 0.0, 0.03);
    const Judged j = runAndJudge(s);
    EXPECT_TRUE(j.run.metrics.trap_detected) << escape;
    EXPECT_TRUE(j.run.metrics.reached) << escape;
    EXPECT_LT(j.run.metrics.final_error, 0.002) << escape;
    EXPECT_GT(j.fcl_min, 0.0) << escape;
    EXPECT_GT(j.fcl_self, 0.0) << escape;
  }
}

// A trap that closes in front of the arm: a shutter (a wall 16 cm wide, 2 cm thick, 8 m tall,
// across the way where the bin's back wall is) rises at 0.3 m/s, its top 8 cm below the tool's
// straight path at t = 0: the line of sight is free at the start and the shutter where it is
// then (held still) is no trap — the tool reaches, untouched; it has closed at 0.27 s and stays
// across the way for the whole run. The trap is detected after it closed; without the escape the
// tool does not reach, with it the tool goes round the shutter's edge and reaches, no link
// touching it (FCL at each row's time, the shutter where it is then).
TEST(ChainNavigation, ATrapThatClosesInFrontOfTheArm) {
  const double top0 = 0.25 - 0.08, height = 8.0, rise = 0.3;  // [m], [m], [m/s]
  const geometry::Box shutter{Vec3(0.40, -0.01, top0 - 0.5 * height), Vec3(0.16, 0.02, height),
                              Mat3::Identity()};
  const double closed_at = (0.25 - top0) / rise;  // its top at the path's height [s]

  const Judged still = runAndJudge(elbow3Scene({shutter}, false));
  EXPECT_TRUE(still.run.metrics.reached);
  EXPECT_FALSE(still.run.metrics.trap_detected);
  EXPECT_GT(still.fcl_min, 0.0);
  for (bool escape : {false, true}) {
    ChainScenario s = elbow3Scene({shutter}, escape);
    s.obstacles[0].shape.velocity = Vec3(0.0, 0.0, rise);
    EXPECT_FALSE(segmentBlocked(shutter, s.start_x, s.target.position));  // free at t = 0
    const Judged j = runAndJudge(s);
    double first_trap = -1.0;
    for (const ChainStepRecord& r : j.run.records)
      if ((r.flags & kFlagTrap) != 0 && first_trap < 0.0) first_trap = r.t;
    EXPECT_TRUE(j.run.metrics.trap_detected) << escape;
    EXPECT_GT(first_trap, closed_at) << escape;
    EXPECT_GT(j.fcl_min, 0.0) << escape;
    EXPECT_GT(j.fcl_self, 0.0) << escape;
    if (escape) {
      EXPECT_TRUE(j.run.metrics.reached);
      EXPECT_LT(j.run.metrics.final_error, 0.002);
      EXPECT_GT(j.navigation_rows, 0);
    } else {
      EXPECT_FALSE(j.run.metrics.reached);
      EXPECT_GT(j.run.metrics.final_error, 0.2);
    }
  }
}

// Panda trap scene box 24 (bench/trap_families.hpp) with the escape: in its link episode joint 2
// rests on its upper stop while the arm slides along the box. With the stop that zeroed joint
// 2's rate alone, each step raised the kinetic energy (11 W at 17.6 s) and link 5 went 159 mm
// into the box (docs/trap-escape.md, "Collisions"); with the plastic impulse no link touches
// (the independent checker on every recorded posture).
TEST(ChainNavigation, APandaEscapeWithAJointOnItsStopTouchesNothing) {
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  const bench::TrapScene scene = bench::makeTrapScene(arm, bench::TrapFamily::box, 24);
  ASSERT_TRUE(scene.valid);
  // the scene this test is about (made by gcc; another compiler may round the draws otherwise,
  // as with crossing seed 22 of the whole-arm scenes): its box's centre
  const auto* box = std::get_if<geometry::Box>(&scene.scenario.obstacles.at(0).shape.shape);
  ASSERT_NE(box, nullptr);
  if ((box->center - Vec3(0.37526205126590018, -0.28103563831984024, 0.44746290850379278)).norm() > 1e-9)
    GTEST_SKIP() << "this build draws another scene from box seed 24";
  // the checker with the controller's self pairs (as impnav_trap_escape_rates judges them)
  const Judged j = runAndJudge(bench::withEscape(scene.scenario, true), true);
  EXPECT_EQ(j.run.metrics.status, 0);
  EXPECT_GT(j.run.metrics.joint_stop_steps, 0);
  EXPECT_GT(j.navigation_rows, 0);
  EXPECT_GT(j.fcl_min, 0.0);
  EXPECT_GT(j.fcl_self, 0.0);
}

// Panda trap scene shelf 0 (bench/trap_families.hpp) with the escape: by default joint 6 reaches
// its lower stop in impedance mode after the tool episode, the controller's model takes it as
// free, and link 7 goes 41 mm into the board (docs/trap-escape.md, "Collisions"). With the
// joint-limit repulsion (control/joint_limit_repulsion.hpp, default gains) no joint reaches its
// stop and no link touches (FCL on every recorded posture, the controller's self pairs); the
// steps with the law acting allocate nothing.
TEST(ChainNavigation, APandaShelfEscapeWithTheJointsRepelledFromTheirLimitsTouchesNothing) {
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  const bench::TrapScene scene = bench::makeTrapScene(arm, bench::TrapFamily::shelf, 0);
  ASSERT_TRUE(scene.valid);
  // the scene this test is about (made by gcc; clang 14 rounds the draws otherwise and makes
  // another scene from shelf seed 0, in which the law leaves link 7 4.1 mm inside the board —
  // one of the shelf collisions the law does not remove, docs/trap-escape.md): its board's centre
  const auto* board = std::get_if<geometry::Box>(&scene.scenario.obstacles.at(0).shape.shape);
  ASSERT_NE(board, nullptr);
  if ((board->center - Vec3(0.69047622912339635, -0.020542707629792906, 0.71211694560168148)).norm() > 1e-9)
    GTEST_SKIP() << "this build draws another scene from shelf seed 0";
  ChainScenario s = bench::withEscape(scene.scenario, true);
  const Judged before = runAndJudge(s, true);
  s.joint_limit_repulsion.enabled = true;
  const Judged j = runAndJudge(s, true);
  // the scene as it is today (on the build that drew it): the default run collides
  EXPECT_LT(before.fcl_min, 0.0);
  EXPECT_GT(before.run.metrics.joint_stop_steps, 0);
  EXPECT_EQ(j.run.metrics.status, 0);
  EXPECT_EQ(j.run.metrics.joint_stop_steps, 0);
  EXPECT_GT(j.fcl_min, 0.0);
  EXPECT_GT(j.fcl_self, 0.0);
  // the steps while the law acts on a joint allocate nothing
  ChainLoop loop = makeChainLoop(s);
  ChainStepRecord rec;
  long k = 0;
  for (; static_cast<double>(k) * s.dt < s.duration && loop.joint_limits.active == 0; ++k)
    step(s, loop, rec, k);
  ASSERT_GT(loop.joint_limits.active, 0);
  EXPECT_EQ(allocationsOf200Steps(s, loop, rec, k), 0u);
}

// The controller's model of the joint stops (ChainScenario::stop_model, control/joint_stops.hpp):
// a Panda trap scene with joint 4 on its lower stop and the last torque pushing it outward: the
// step locks it (in the impedance, the repulsion and the navigation) and allocates nothing, and
// so do the steps that follow (the stops, the lock released or kept).
TEST(ChainNavigation, StepsWithAJointLockedOnItsStopAllocateNothing) {
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  const bench::TrapScene scene = bench::makeTrapScene(arm, bench::TrapFamily::shelf, 0);
  ASSERT_TRUE(scene.valid);
  ChainScenario s = bench::withEscape(scene.scenario, true);
  s.stop_model = true;
  ChainLoop loop = makeChainLoop(s);
  const ChainJoint& j4 = s.chain->joints[3];
  loop.q[3] = j4.q_min;
  loop.qd.setZero();
  chainImpedanceModel(*s.chain, loop.control, loop.q, loop.qd);
  loop.tau = loop.control.model.bias;
  loop.tau[3] -= 40.0;  // pushing joint 4 into its lower stop
  ChainStepRecord rec;
  const std::size_t first = testsupport::countAllocations([&] { step(s, loop, rec, 0); });
  EXPECT_EQ(first, 0u);
  EXPECT_TRUE(loop.control.locked);
  EXPECT_TRUE(loop.lock.locked[3]);
  EXPECT_EQ(allocationsOf200Steps(s, loop, rec, 1), 0u);
  // the free model (the default) at the same state locks nothing
  ChainScenario free = s;
  free.stop_model = false;
  ChainLoop l2 = makeChainLoop(free);
  l2.q = loop.q;
  l2.q[3] = j4.q_min;
  l2.qd.setZero();
  l2.tau = loop.tau;
  chainControl(free, l2, 0.0, rec);
  EXPECT_FALSE(l2.control.locked);
}

// An arm held at several links at once: the trap family `bar` (bench/trap_families.hpp) on the
// Panda, seed 2 — a bar across the forearm's way, the tool's way free. With the link force on the
// closest link alone (the default) the arm stays held (not reached at 25 s, 0.2 m short). With
// `every_held_link` two or more bodies are within R of the bar at once in its link episode and
// each gets its own tangent V1_b × N0: it reaches its target and no link touches (FCL on every
// recorded posture, self pairs included); the steps with several held bodies allocate nothing.
TEST(ChainNavigation, AnArmHeldAtSeveralLinksEscapesWithATangentForEach) {
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  const bench::TrapScene scene = bench::makeTrapScene(arm, bench::TrapFamily::bar, 2);
  ASSERT_TRUE(scene.valid);
  const Judged closest = runAndJudge(bench::withEscape(scene.scenario, true));
  EXPECT_TRUE(closest.run.metrics.trap_detected);
  EXPECT_GT(closest.run.metrics.final_error, 0.1);

  ChainScenario s = bench::withEscape(scene.scenario, true);
  s.navigation_every_held_link = true;
  ChainLoop loop = makeChainLoop(s);
  ChainStepRecord rec;
  int most_held = 0;
  long k = 0;
  for (; static_cast<double>(k) * s.dt < s.duration && most_held < 2; ++k) {
    step(s, loop, rec, k);  // the plant's step leaves the navigation state as the control set it
    if (loop.navigation.nav.mode == ControlMode::navigation) {
      EXPECT_EQ(loop.navigation.kind, ArmTrap::link);
      most_held = std::max(most_held, loop.navigation.held_bodies);
    }
  }
  ASSERT_GE(most_held, 2);
  EXPECT_EQ(allocationsOf200Steps(s, loop, rec, k), 0u);

  const Judged esc = runAndJudge(s, true);
  EXPECT_TRUE(esc.run.metrics.trap_detected);
  EXPECT_EQ(esc.run.metrics.status, 0);
  EXPECT_LE(esc.run.metrics.final_error, s.tolerance);
  EXPECT_GT(esc.navigation_rows, 0);
  EXPECT_GT(esc.fcl_min, 0.0);
  EXPECT_GT(esc.fcl_self, 0.0);
}

// A link episode whose stall test is fooled (docs/trap-escape.md, "Why the Panda fails"): the
// held point vibrates round where it is, its speed peaks above trap_speed again and again, so the
// speed test alone (the default) never declares a stall and the episode goes on without progress
// until the run ends. The scene is the first Panda bar scene (trap family, seeds from 0) whose
// run with the default scheme stays in one link episode for 15 s or more without a stall and ends
// short of its target: a condition on the old scheme's run only. With the progress test
// (ArmNavigationParams::stall_by_progress: less than trap_speed × trap_time of net motion of the
// held point, as a point of its body, over trap_time is a stall too) the episode turns to its
// other tangents and the arm reaches its target, no link touching (FCL on every recorded posture,
// the controller's self pairs); its steps with the progress window allocate nothing.
TEST(ChainNavigation, ALinkEpisodeFooledByAVibrationStallsByItsProgressAndEscapes) {
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  int chosen = -1;
  bench::TrapScene scene;
  for (int seed = 0; seed < 50 && chosen < 0; ++seed) {
    scene = bench::makeTrapScene(arm, bench::TrapFamily::bar, static_cast<std::uint64_t>(seed));
    if (!scene.valid) continue;
    const ChainScenario old = bench::withEscape(scene.scenario, true);
    ASSERT_FALSE(old.navigation_stall_by_progress);
    ChainLoop loop = makeChainLoop(old);
    ChainStepRecord rec;
    double unstalled = 0.0, longest = 0.0;
    int reversals = 0, episodes = 0;
    const long steps = std::lround(old.duration / old.dt);
    for (long k = 0; k < steps; ++k) {
      step(old, loop, rec, k);
      const ArmNavigationState& nv = loop.navigation;
      const bool link = nv.nav.mode == ControlMode::navigation && nv.kind == ArmTrap::link;
      const bool event = nv.nav.episodes != episodes || nv.reversals != reversals;
      unstalled = link && !event ? unstalled + old.dt : 0.0;
      longest = std::max(longest, unstalled);
      episodes = nv.nav.episodes;
      reversals = nv.reversals;
    }
    const double error = (loop.control.x - old.target.positionAt(old.duration)).norm();
    if (longest >= 15.0 && error > old.tolerance) chosen = seed;
  }
  ASSERT_GE(chosen, 0) << "no bar scene where the speed test alone is fooled";
  RecordProperty("seed", chosen);

  ChainScenario s = bench::withEscape(scene.scenario, true);
  s.navigation_stall_by_progress = true;
  const Judged esc = runAndJudge(s, true);
  EXPECT_TRUE(esc.run.metrics.trap_detected);
  EXPECT_EQ(esc.run.metrics.status, 0);
  EXPECT_LE(esc.run.metrics.final_error, s.tolerance) << "seed " << chosen;
  EXPECT_GT(esc.navigation_rows, 0);
  EXPECT_GT(esc.fcl_min, 0.0);
  EXPECT_GT(esc.fcl_self, 0.0);

  ChainLoop loop = makeChainLoop(s);
  ChainStepRecord rec;
  long k = 0;
  for (; static_cast<double>(k) * s.dt < s.duration &&
         !(loop.navigation.nav.mode == ControlMode::navigation && loop.navigation.kind == ArmTrap::link);
       ++k)
    step(s, loop, rec, k);
  ASSERT_EQ(loop.navigation.kind, ArmTrap::link);
  EXPECT_EQ(allocationsOf200Steps(s, loop, rec, k), 0u);
  EXPECT_EQ(loop.navigation.nav.mode, ControlMode::navigation);
  EXPECT_GE(loop.navigation.window_body, 0);  // the progress window follows a body's point
}

// Steps in both kinds of episode (the bin: a tool episode; the held elbow: a link episode)
// allocate nothing.
TEST(ChainNavigation, StepsInNavigationAllocateNothing) {
  for (int scene = 0; scene < 2; ++scene) {
    const ChainScenario s = scene == 0 ? elbow3Scene(bin(), true) : elbowBarScene(true);
    ChainLoop loop = makeChainLoop(s);
    ChainStepRecord rec;
    rec.q = rec.qd = rec.tau = ChainVec::Zero(3);
    long k = 0;
    for (; static_cast<double>(k) * s.dt < s.duration &&
           loop.navigation.nav.mode != ControlMode::navigation;
         ++k)
      step(s, loop, rec, k);
    ASSERT_EQ(loop.navigation.nav.mode, ControlMode::navigation);
    EXPECT_EQ(loop.navigation.kind, scene == 0 ? ArmTrap::tool : ArmTrap::link);
    EXPECT_EQ(allocationsOf200Steps(s, loop, rec, k), 0u);
    EXPECT_EQ(rec.mode, ControlMode::navigation);
  }
}

}  // namespace
}  // namespace impnav
