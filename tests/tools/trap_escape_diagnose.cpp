// Why the whole-arm trap escape fails (docs/trap-escape.md, "Why the Panda fails"): each scene of
// a trap family (bench/trap_families.hpp) run with the escape on, stepped as simulate() steps it
// (chainControl, chainAdvance, applyJointStops), with every episode event written down: its start
// (kind, holder, the bodies and obstacles within the repulsion range R, the joints on a stop),
// each stall (the speed of the episode's point, or the arm limited: near a singularity / a
// joint-limit damper acting), its end (the way free, or the four tangents stalled); and at the end
// of the run the cause of a failure, one of:
//   reached      within the tolerance at the end
//   blow-up      status 3 (not finite)
//   budget       not reached, still in an episode at 25 s or less than 2 s after the last one
//                (the escape had not finished: the run's length, not the scheme, ended it)
//   cap          not reached, max_episodes episodes started and the arm trapped after the last
//   trapped      not reached, the arm slow in impedance mode near an obstacle at the end, fewer
//                than max_episodes episodes (a trap being detected again)
//   wandering    not reached, none of the above (moving in impedance mode at the end)
// and, over the stalls of the failing runs, how many were the arm limited, how many had two or
// more bodies within R of some obstacle, two or more obstacles within R, a joint on its stop.
//
//   cmake --build --preset ci --target impnav_trap_escape_diagnose
//   build/ci/tests/impnav_trap_escape_diagnose ARM FAMILY [SEEDS=10] [FIRST=0] [quiet|all]
//     [ESCAPE=default]   (as impnav_trap_escape_rates': default, or progress and/or release)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "impnav/bench/trap_families.hpp"
#include "impnav/sim/chain_simulate.hpp"

using namespace impnav;
using namespace impnav::bench;

namespace {

struct Near {
  int bodies = 0;     // bodies with a shape within R of some obstacle
  int obstacles = 0;  // obstacles within R of some link
  std::string stops;  // joints on a stop, "j4+ j6-"
};

Near nearOf(const Chain& chain, const ArmRepulsionData& arm, double range, const ChainVec& q) {
  Near n;
  std::vector<bool> body(static_cast<std::size_t>(chain.dof), false), ob(arm.obstacles.size(), false);
  for (std::size_t c = 0; c < arm.contact_count; ++c) {
    const ArmContact& k = arm.contacts[c];
    if (k.self || !(k.distance < range)) continue;
    const int b = chain.shapes[static_cast<std::size_t>(k.shape)].body;
    if (b >= 0) body[static_cast<std::size_t>(b)] = true;
    if (k.other >= 0 && static_cast<std::size_t>(k.other) < ob.size()) ob[static_cast<std::size_t>(k.other)] = true;
  }
  n.bodies = static_cast<int>(std::count(body.begin(), body.end(), true));
  n.obstacles = static_cast<int>(std::count(ob.begin(), ob.end(), true));
  for (int i = 0; i < chain.dof; ++i) {
    const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
    if (q[i] >= j.q_max) n.stops += " j" + std::to_string(i + 1) + "+";
    if (q[i] <= j.q_min) n.stops += " j" + std::to_string(i + 1) + "-";
  }
  return n;
}

// What one run counts; the failing runs' counts are summed.
struct Counts {
  // episodes started: all, of a link, with >= 2 bodies within R, with a joint on its stop
  int starts = 0, link_starts = 0, multi_body_starts = 0, stop_starts = 0;
  // stalls: all, the arm limited, >= 2 bodies within R, >= 2 obstacles, a joint on its stop
  int stalls = 0, limited = 0, multi_body = 0, multi_obstacle = 0, stop = 0;
  int ends_free = 0, ends_stalled = 0;  // episodes ended with the way free / by the stall test
  // link episodes: the held body switched; trap_time windows, of them without progress and
  // without a stall ("fooled"); runs with a fooled window
  int switches = 0, windows = 0, fooled = 0, fooled_runs = 0;
  double stop_time = 0.0, nav_time = 0.0, link_time = 0.0, time = 0.0;  // [s]

  Counts& operator+=(const Counts& o) {
    starts += o.starts, link_starts += o.link_starts, multi_body_starts += o.multi_body_starts;
    stop_starts += o.stop_starts, stalls += o.stalls, limited += o.limited;
    multi_body += o.multi_body, multi_obstacle += o.multi_obstacle, stop += o.stop;
    ends_free += o.ends_free, ends_stalled += o.ends_stalled, switches += o.switches;
    windows += o.windows, fooled += o.fooled, fooled_runs += o.fooled_runs;
    stop_time += o.stop_time, nav_time += o.nav_time, link_time += o.link_time, time += o.time;
    return *this;
  }
};

std::string describe(const Near& n) {
  return std::to_string(n.bodies) + " bodies/" + std::to_string(n.obstacles) + " obstacles within R" +
         (n.stops.empty() ? "" : ", on stop:" + n.stops);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: impnav_trap_escape_diagnose ARM FAMILY [SEEDS=10] [FIRST=0] [quiet|all] [default|progress,release]\n");
    return 2;
  }
  const TrapArm arm = makeTrapArm(argv[1]);
  const TrapFamily family = trapFamilyFrom(argv[2]);
  const int seeds = argc > 3 ? std::atoi(argv[3]) : 10;
  const int first = argc > 4 ? std::atoi(argv[4]) : 0;
  const bool quiet = argc > 5 && std::string(argv[5]) == "quiet";
  const std::string escape = argc > 6 ? argv[6] : "default";
  const bool by_progress = escape.find("progress") != std::string::npos;
  const bool attraction = escape.find("release") == std::string::npos;
  std::map<std::string, int> causes;
  Counts failing;  // summed over the runs that do not reach
  for (int seed = first; seed < first + seeds; ++seed) {
    const TrapScene scene = makeTrapScene(arm, family, static_cast<std::uint64_t>(seed));
    if (!scene.valid) continue;
    ChainScenario sc = withEscape(scene.scenario, true);
    sc.navigation_stall_by_progress = by_progress;
    sc.navigation_link_attraction = attraction;
    const Chain& chain = *sc.chain;
    ChainLoop l = makeChainLoop(sc);
    ChainStepRecord rec;
    const long steps = std::lround(sc.duration / sc.dt);
    const double R = sc.repulsion.obstacles.range;
    std::vector<std::string> log;
    Counts n;
    n.time = sc.duration;
    int status = 0;
    double last_end = -1e9, slow_near = 0.0;
    double min_self = 1e9, min_self_t = 0.0;
    std::string min_self_pair;
    double err_5s_before_end = 0.0;
    int held_body = -1;
    // the stall test's windows in link episodes: a material point of the held body at the window's
    // start; after trap_time, its net displacement; "fooled": less than trap_speed x trap_time
    // (no progress) while the speed test declared no stall in the window
    int window_body = -1, window_reversals = 0;
    double window_t = 0.0;
    Vec3 window_local = Vec3::Zero(), window_p = Vec3::Zero();
    for (long k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) * sc.dt;
      struct {
        NavigationState<3> nav;
        int reversals;
      } const before{l.navigation.nav, l.navigation.reversals};
      chainControl(sc, l, t, rec);
      const ArmNavigationState& nv = l.navigation;
      const Near nr = nearOf(chain, l.arm_data, R, l.q);
      const double err = (l.control.x - sc.target.positionAt(t)).norm();
      if (!nr.stops.empty()) n.stop_time += sc.dt;
      if (l.arm_data.self_clearance < min_self) {
        min_self = l.arm_data.self_clearance;
        min_self_t = t;
        const ShapePair& sp = l.arm_data.closest_self_pair;
        min_self_pair = chain.shapes[static_cast<std::size_t>(sp.a)].link + "-" +
                        chain.shapes[static_cast<std::size_t>(sp.b)].link + (nr.stops.empty() ? "" : ", on stop:" + nr.stops);
      }
      const bool navigating = nv.nav.mode == ControlMode::navigation;
      if (navigating) n.nav_time += sc.dt;
      if (std::abs(t - (sc.duration - 5.0)) < 0.5 * sc.dt) err_5s_before_end = err;
      if (navigating && nv.kind == ArmTrap::link && nv.shape >= 0) {
        n.link_time += sc.dt;
        const int b = chain.shapes[static_cast<std::size_t>(nv.shape)].body;
        n.switches += held_body >= 0 && b != held_body;
        held_body = b;
        const ChainData& kd = l.control.model;
        const double T = sc.navigation.trap_time;
        if (window_body >= 0 && t - window_t >= T - 0.5 * sc.dt) {
          const auto wb = static_cast<std::size_t>(window_body);
          const Vec3 now = kd.p[wb] + kd.R[wb] * window_local;
          ++n.windows;
          n.fooled += (now - window_p).norm() < sc.navigation.trap_speed * T && nv.reversals == window_reversals;
          window_body = -1;
        }
        if (window_body < 0) {
          const auto bb = static_cast<std::size_t>(b);
          window_body = b;
          window_t = t;
          window_reversals = nv.reversals;
          window_local = Vec3::Zero();  // the body's origin: a material point of it
          window_p = kd.p[bb];
        }
      } else {
        held_body = -1;
        window_body = -1;
      }
      char buf[256];
      if (nv.nav.episodes > before.nav.episodes) {
        ++n.starts;
        n.link_starts += nv.kind == ArmTrap::link;
        n.multi_body_starts += nr.bodies >= 2;
        n.stop_starts += !nr.stops.empty();
        std::snprintf(buf, sizeof buf, "%6.2f start %d %s holder %d%s, error %.3f, %s", t, nv.nav.episodes,
                      toString(nv.kind), nv.obstacle, nv.strict ? " (recurs)" : "", err, describe(nr).c_str());
        log.emplace_back(buf);
      } else if (navigating && nv.reversals > before.reversals) {
        ++n.stalls;
        const bool limited = l.control.singular || l.control.limits_active;
        n.limited += limited;
        n.multi_body += nr.bodies >= 2;
        n.multi_obstacle += nr.obstacles >= 2;
        n.stop += !nr.stops.empty();
        std::snprintf(buf, sizeof buf, "%6.2f stall %d%s%s, error %.3f, %s", t, nv.reversals,
                      limited ? " (limited:" : "",
                      limited ? (l.control.singular ? " singular)" : " joint-limit damper)") : "", err,
                      describe(nr).c_str());
        log.emplace_back(buf);
      }
      if (before.nav.mode == ControlMode::navigation && !navigating) {
        const bool freed = nv.last_freed;
        n.ends_free += freed;
        n.ends_stalled += !freed;
        last_end = t;
        // the stall that ended it is not counted by reversals (it stays at 3): count it here
        if (!freed) {
          ++n.stalls;
          const bool limited = l.control.singular || l.control.limits_active;
          n.limited += limited;
          n.multi_body += nr.bodies >= 2;
          n.multi_obstacle += nr.obstacles >= 2;
          n.stop += !nr.stops.empty();
        }
        std::snprintf(buf, sizeof buf, "%6.2f end %s, error %.3f, %s", t,
                      freed ? "(way free)" : "(4 tangents stalled)", err, describe(nr).c_str());
        log.emplace_back(buf);
      }
      slow_near = !navigating && nr.bodies > 0 && l.control.xdot.norm() < sc.navigation.trap_speed
                      ? slow_near + sc.dt
                      : 0.0;
      if (k == steps) break;
      chainAdvance(sc, l);
      if (!l.q.allFinite() || !l.qd.allFinite()) {
        status = 3;
        break;
      }
      if (sc.joint_stops) applyJointStops(chain, l.plant, l.q, l.qd);
    }
    const double err = (l.control.x - sc.target.positionAt(sc.duration)).norm();
    const ArmNavigationState& nv = l.navigation;
    const bool navigating = nv.nav.mode == ControlMode::navigation;
    std::string cause;
    if (status == 3) cause = "blow-up";
    else if (err <= sc.tolerance) cause = "reached";
    else if ((navigating || sc.duration - last_end < 2.0) && err_5s_before_end - err > 0.02)
      cause = "budget";  // progressing: the error fell by more than 2 cm in the last 5 s
    else if (navigating && nv.kind == ArmTrap::link) cause = "held-link-episode";
    else if (navigating) cause = "held-tool-episode";
    else if (sc.duration - last_end < 2.0) cause = "just-ended";
    else if (nv.nav.episodes >= l.nav_params.max_episodes) cause = "cap";
    else if (slow_near > 0.5) cause = "trapped";
    else cause = "wandering";
    ++causes[cause];
    n.fooled_runs = n.fooled > 0;
    if (cause != "reached") failing += n;
    std::printf("%s %s %d: %s, error %.3f, episodes %d (%d link), stalls %d (limited %d, >=2 bodies %d, "
                ">=2 obstacles %d, stop %d), ends free %d / stalled %d, navigating %.1f s, on a stop %.1f s, "
                "held body switched %d times in %.1f s of link episodes, windows without progress and without a stall %d of %d, error 5 s before the end %.3f, final clearance (controller) %.4f, smallest self %.4f at %.2f s (%s)\n",
                argv[1], argv[2], seed, cause.c_str(), err, n.starts, n.link_starts, n.stalls, n.limited,
                n.multi_body, n.multi_obstacle, n.stop, n.ends_free, n.ends_stalled, n.nav_time, n.stop_time, n.switches, n.link_time, n.fooled, n.windows, err_5s_before_end, l.arm_data.clearance, min_self, min_self_t,
                min_self_pair.c_str());
    if (!quiet)
      for (const std::string& e : log) std::printf("    %s\n", e.c_str());
  }
  std::printf("\ncauses:");
  for (const auto& [c, n] : causes) std::printf(" %s %d", c.c_str(), n);
  std::printf("\nover the failing runs: episodes %d (link %d, >=2 bodies within R at the start %d, a joint "
              "on its stop %d), ends free %d / stalled %d; stalls %d: arm limited %d, >=2 bodies within R "
              "%d, >=2 obstacles %d, a joint on its stop %d; time navigating %.0f%%, a joint on its stop %.0f%%; the held body switched %.1f times a second in link episodes; trap_time windows of link episodes without progress (the held body's origin moved less than trap_speed x trap_time) and without a stall %d of %d, in %d runs\n",
              failing.starts, failing.link_starts, failing.multi_body_starts, failing.stop_starts, failing.ends_free, failing.ends_stalled, failing.stalls,
              failing.limited, failing.multi_body, failing.multi_obstacle, failing.stop,
              failing.time > 0 ? 100.0 * failing.nav_time / failing.time : 0.0,
              failing.time > 0 ? 100.0 * failing.stop_time / failing.time : 0.0,
              failing.link_time > 0 ? failing.switches / failing.link_time : 0.0, failing.fooled, failing.windows,
              failing.fooled_runs);
  return 0;
}
