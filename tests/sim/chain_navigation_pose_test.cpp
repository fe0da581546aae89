// The orientation is held while navigating (issue 12 item 4; src/sim/chain_simulate.cpp's
// navigationStep with a 6-D pose target): the Panda's bin traps (bench/trap_families.hpp, the
// family of docs/trap-escape.md: a bin open toward the start, its back wall across the tool's
// straight path), a target that keeps the start orientation, navigation on.
//
// The bound. With the exact model the 6-D impedance gives [ẍ; ω̇] = F + J6 M⁻¹ τ_d, where τ_d is
// every torque applied beside the pose task's own (τ_task + τ_bias + τ_null): the whole-arm
// repulsion, a held link's navigation force, the joint-limit dampers, the actuators' clip
// (J6 M⁻¹ τ_null = 0 and J6 M⁻¹ J6ᵀ Λ = I hold while Λ is not damped: λ² = 0). A tool episode
// changes only the position part of F. So the rotation error e (R_d = the start orientation, e(0)
// = 0, at rest) obeys, for small angles, ë + Bo ė + Ko e = −a(t), a = Jr M⁻¹ τ_d, and with
// critical damping (Bo² = 4 Ko) the impulse response t e^(−Bo t/2) is ≥ 0 with integral 1/Ko:
//     θ(t) ≤ max_{s ≤ t} |a(s)| / Ko.
// Allowed on top: 2 % of it, for the loop's hold of τ over a step (ωn dt = 10 · 0.002) and the
// rotation group's curvature (θ²/12 < 1 % below 0.33 rad), and the loop's integration error
// alone: the largest θ − 1.02 A/Ko of the same move without the bin (2e-5 to 5e-5 rad; Euler at
// 2 ms, before any contact the trapped runs show the same). Runs with a damped Λ (the `singular`
// flag) break the decoupling the bound rests on and are not judged by it.
// The teeth: the same scenes with a 3-D target (no orientation part) turn the tool far beyond
// the bound while navigating.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "impnav/bench/trap_families.hpp"
#include "impnav/control/flags.hpp"
#include "impnav/core/rotation.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/sim/chain_simulate.hpp"

namespace impnav {
namespace {

// One run stepped by hand (as simulate() does), with what the bound needs at every step.
struct PoseNavRun {
  bool trap = false;           // a trap was detected
  bool tool_episode = false, link_episode = false;  // episodes of each kind happened
  bool reached = false;        // the final error within the tolerance
  double nav_time = 0.0;       // in navigation mode [s]
  double max_rot = 0.0;        // θ: the tool's rotation from its start orientation, max [rad]
  double max_rot_nav = 0.0;    // the same while navigating [rad]
  double max_dist = 0.0;       // A = max |a|, a = Jr M⁻¹ τ_d (the file's header) [rad/s^2]
  double worst_excess = -1e9;  // max over t of θ(t) − 1.02 A(t)/Ko, A(t) = max_{s≤t} |a(s)| [rad]
  int singular = 0;            // steps with a damped Λ
  double final_err = 0.0;      // [m]
};

// The scene with a 6-D target holding the start orientation (Ko, Bo), or as given (3-D).
PoseNavRun runPose(ChainScenario s, bool orientation, double Ko, double Bo) {
  ChainData k0 = makeChainData(*s.chain);
  chainKinematics(*s.chain, k0, s.start_q);
  const Mat3 R0 = k0.tool_R;
  if (orientation) {
    s.target_orientation = Eigen::Quaterniond(R0);
    s.controller.orientation = {Ko, Bo};
  }
  ChainLoop loop = makeChainLoop(s);
  ChainStepRecord rec;
  rec.q = rec.qd = rec.tau = ChainVec::Zero(s.dof());
  PoseNavRun out;
  ChainVec a = ChainVec::Zero(s.dof());
  const long steps = static_cast<long>(s.duration / s.dt);
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * s.dt;
    chainControl(s, loop, t, rec);
    const ChainImpedanceData& c = loop.control;
    a = loop.tau - (c.tau_task + c.tau_bias + c.tau_null);  // τ_d
    c.model.llt.solveInPlace(a);                              // M⁻¹ τ_d
    const Vec3 aw = c.model.Jr * a;
    out.max_dist = std::max(out.max_dist, aw.norm());
    const double theta = rotationAngle(R0, c.model.tool_R);
    out.max_rot = std::max(out.max_rot, theta);
    out.worst_excess = std::max(out.worst_excess, theta - 1.02 * out.max_dist / Ko);
    if (rec.mode == ControlMode::navigation) {
      out.nav_time += s.dt;
      out.max_rot_nav = std::max(out.max_rot_nav, theta);
      if (loop.navigation.kind == ArmTrap::tool) out.tool_episode = true;
      if (loop.navigation.kind == ArmTrap::link) out.link_episode = true;
    }
    out.singular += (rec.flags & kFlagSingular) != 0;
    out.final_err = (rec.x - rec.target).norm();
    if (k == steps) break;
    chainAdvance(s, loop);
    if (s.joint_stops) applyJointStops(*s.chain, loop.plant, loop.q, loop.qd);
  }
  out.trap = loop.navigation.nav.trap_detected;
  out.reached = out.final_err <= s.tolerance;
  return out;
}

TEST(ChainNavigationPose, TheOrientationIsHeldWhileNavigatingRoundABin) {
  const double Ko = 100.0, Bo = 20.0;  // critically damped: Bo² = 4 Ko
  const bench::TrapArm arm = bench::makeTrapArm("panda");
  int judged = 0, escaped = 0;
  for (int seed = 0; seed < 12; ++seed) {
    const bench::TrapScene sc = bench::makeTrapScene(arm, bench::TrapFamily::bin, seed);
    if (!sc.valid) continue;
    const ChainScenario s = bench::withEscape(sc.scenario, true);
    const PoseNavRun held = runPose(s, true, Ko, Bo);
    if (held.singular > 0) continue;  // Λ damped: outside the bound's assumptions
    ++judged;
    // the loop's own integration error: the same move without the bin
    ChainScenario bare = s;
    bare.obstacles.clear();
    const double floor = std::max(0.0, runPose(bare, true, Ko, Bo).worst_excess);
    EXPECT_LT(floor, 1e-4);
    EXPECT_LE(held.worst_excess, floor) << "seed " << seed << ": rotation beyond the disturbance's bound";
    if (!(held.trap && held.tool_episode && held.reached)) continue;
    ++escaped;
    // without the orientation part the same escape turns the tool beyond that bound
    const PoseNavRun free = runPose(s, false, Ko, Bo);
    ASSERT_TRUE(free.trap) << "seed " << seed;
    EXPECT_GT(free.max_rot_nav, 1.02 * held.max_dist / Ko + floor) << "seed " << seed;
    EXPECT_LT(held.max_rot_nav, free.max_rot_nav) << "seed " << seed;
    std::printf("bin seed %d: navigating %.1f s, rotation <= %.3f rad (bound %.3f); "
                "without the orientation part %.3f rad\n",
                seed, held.nav_time, held.max_rot_nav, 1.02 * held.max_dist / Ko + floor,
                free.max_rot_nav);
  }
  EXPECT_GE(judged, 6);   // of the 12 seeds (measured: 7 without a damped step: 2, 3, 5-8, 11)
  EXPECT_GE(escaped, 3);  // trapped, a tool episode, then reached (measured: 4: 3, 5, 7, 11)
}

}  // namespace
}  // namespace impnav
