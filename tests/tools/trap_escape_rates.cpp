// The rates of the whole-arm trap escape over the seeded trap families (bench/trap_families.hpp,
// docs/trap-escape.md): per arm and family, each scene run through the scenario path (simulate on
// its ChainScenario) without and with the escape (controller.navigation). Without: "trapped" =
// a trap was detected and the tool did not reach its target. With: "reached untouched" = the
// final error within the tolerance and the independent FCL checker (tests/support/
// fcl_arm_checker.hpp) finds every link–obstacle and self-pair distance positive on every recorded
// posture (every 5th step, 100 Hz). Every failure is listed with its seed and why. The last
// column: the runs with the escape whose joints went beyond the file's velocity limits at some
// step (RunMetrics::joint_speed_limit_steps > 0), and the family's largest max_i |q̇_i| / v_max,i.
//
//   cmake --build --preset ci --target impnav_trap_escape_rates
//   build/ci/tests/impnav_trap_escape_rates [SEEDS=50] [FIRST=0] [ARMS=panda,elbow3 | panda,ur5e,elbow3]
//     [FAMILIES=all] [SATURATION=none]   (none | rescale: controller.saturation of every run,
//     docs/schemes.md) [LINKS=closest]   (closest | every: the link episode's force on the
//     closest held link only, the default, or on every body within R of the holder:
//     ArmNavigationParams::every_held_link) [STOPS=default]   (model | free | default: the
//     controller's model with the joint stops, or every joint taken as free, or
//     ChainScenario::stop_model's default; control/joint_stops.hpp)
//     [COUPLING=summed]   (summed | stacked: the whole-arm repulsion's
//     ArmRepulsionParams::coupling, control/arm_repulsion.hpp)
//     [ESCAPE=default]   (default, or a comma list of:
//     progress — a stall is also an episode's point without net progress over trap_time
//     (ArmNavigationParams::stall_by_progress); release — a link episode turns the tool's
//     attraction off (ArmNavigationParams::link_attraction off))
//     [LIMITS=default]   (default | repulsion | repulsion=RANGE | none: the joint-limit
//     repulsion (ChainScenario::joint_limit_repulsion, control/joint_limit_repulsion.hpp) with
//     its default gains, or with the range Rq = RANGE [rad] and the gains of the same stopping
//     argument (jointLimitRepulsionStopping at 2.61 rad/s), off, or the scenario's default)
//   build/ci/tests/impnav_trap_escape_rates --yaml DIR ARM FAMILY SEED   (the scene as two
//     scenario files, DIR/<name>_escape.yaml and DIR/<name>_plain.yaml, for `impnav run`)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "impnav/bench/trap_families.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/fcl_arm_checker.hpp"
#include "support/trap_scene_yaml.hpp"

using namespace impnav;
using namespace impnav::bench;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string w;
  while (std::getline(in, w, ',')) out.push_back(w);
  return out;
}

struct Judged {
  bool reached = false;
  double final_error = 0.0;
  double clearance = 0.0;        // FCL, link–obstacle, min over the recorded rows [m]
  double self = 0.0;             // FCL, self pairs [m]
  std::string link;              // closest link at the minimum
  bool trap = false;
  double navigation_time = 0.0;
  double max_rot_nav = 0.0;
  int status = 0;
  double speed_ratio = 0.0;      // peak max_i |q̇_i| / v_max,i (RunMetrics::max_joint_speed_ratio)
  long speed_steps = 0;          // steps above the velocity limits
};

Judged judge(const ChainScenario& sc, bool fcl) {
  const ChainSimResult r = simulate(sc);
  Judged j;
  j.status = r.metrics.status;
  j.final_error = r.metrics.final_error;
  j.reached = r.metrics.status == 0 && r.metrics.final_error <= sc.tolerance;
  j.trap = r.metrics.trap_detected;
  j.navigation_time = r.metrics.navigation_time;
  j.speed_ratio = r.metrics.max_joint_speed_ratio.value_or(0.0);
  j.speed_steps = r.metrics.joint_speed_limit_steps;
  j.clearance = j.self = 1e9;
  if (!fcl) return j;
  const std::vector<geometry::MovingShape> obstacles = movingShapes(sc.obstacles);
  const ArmRepulsionModel model = makeArmRepulsionModel(
      *sc.chain, obstacles.size(), std::span<const ChainVec>(&sc.home, 1), selfPairNear(sc));
  testsupport::FclArmChecker checker(*sc.chain, obstacles);
  std::vector<std::pair<int, int>> pairs;
  for (const ShapePair& p : model.self_pairs) pairs.emplace_back(p.a, p.b);
  checker.setSelfPairs(pairs);
  for (const ChainStepRecord& row : r.records) {
    const testsupport::ArmStepClearance c = checker.check(row.q, row.t);
    if (c.obstacles < j.clearance) {
      j.clearance = c.obstacles;
      if (c.shape >= 0) j.link = sc.chain->shapes[static_cast<std::size_t>(c.shape)].link;
    }
    j.self = std::min(j.self, c.self);
  }
  return j;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "--yaml") {
    if (argc != 6) {
      std::fprintf(stderr, "usage: --yaml DIR ARM FAMILY SEED\n");
      return 2;
    }
    const TrapArm arm = makeTrapArm(argv[3]);
    const TrapScene sc = makeTrapScene(arm, trapFamilyFrom(argv[4]), std::strtoull(argv[5], nullptr, 10));
    if (!sc.valid) {
      std::fprintf(stderr, "no valid scene for that seed\n");
      return 1;
    }
    for (bool on : {true, false}) {
      ChainScenario s = withEscape(sc.scenario, on);
      s.name += on ? "_escape" : "_plain";
      std::ofstream(std::string(argv[2]) + "/" + s.name + ".yaml") << testsupport::yamlOfTrapScene(arm, s);
    }
    return 0;
  }
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  const int first = argc > 2 ? std::atoi(argv[2]) : 0;
  const std::vector<std::string> arms = split(argc > 3 ? argv[3] : "panda,elbow3");
  std::vector<TrapFamily> families;
  if (argc > 4 && std::string(argv[4]) != "all")
    for (const std::string& w : split(argv[4])) families.push_back(trapFamilyFrom(w));
  else
    for (int i = 0; i < kTrapFamilyCount; ++i) families.push_back(static_cast<TrapFamily>(i));
  if (argc > 5 && std::string(argv[5]) != "none" && std::string(argv[5]) != "rescale") {
    std::fprintf(stderr, "SATURATION must be none or rescale, got %s\n", argv[5]);
    return 2;
  }
  const Saturation saturation =
      argc > 5 && std::string(argv[5]) == "rescale" ? Saturation::rescale : Saturation::none;
  if (argc > 6 && std::string(argv[6]) != "closest" && std::string(argv[6]) != "every") {
    std::fprintf(stderr, "LINKS must be closest or every, got %s\n", argv[6]);
    return 2;
  }
  const bool every = argc > 6 && std::string(argv[6]) == "every";
  const std::string stops = argc > 7 ? argv[7] : "default";
  if (stops != "model" && stops != "free" && stops != "default") {
    std::fprintf(stderr, "STOPS must be model, free or default, got %s\n", stops.c_str());
    return 2;
  }
  const bool stop_model = stops == "default" ? ChainScenario{}.stop_model : stops == "model";
  if (argc > 8 && std::string(argv[8]) != "summed" && std::string(argv[8]) != "stacked") {
    std::fprintf(stderr, "COUPLING must be summed or stacked, got %s\n", argv[8]);
    return 2;
  }
  const PairCoupling coupling =
      argc > 8 && std::string(argv[8]) == "stacked" ? PairCoupling::stacked : PairCoupling::summed;
  bool progress = false, attraction = true;
  for (const std::string& w : split(argc > 9 ? argv[9] : "default")) {
    if (w == "progress") progress = true;
    else if (w == "release") attraction = false;
    else if (w != "default") {
      std::fprintf(stderr, "ESCAPE must be default or a list of progress, release; got %s\n", w.c_str());
      return 2;
    }
  }
  std::string limits = argc > 10 ? argv[10] : "default";
  double limits_range = kJointLimitRepulsionRange;
  if (limits.rfind("repulsion=", 0) == 0) {
    limits_range = std::atof(limits.c_str() + 10);
    limits = "repulsion";
  }
  if ((limits != "default" && limits != "repulsion" && limits != "none") || !(limits_range > 0.0)) {
    std::fprintf(stderr, "LIMITS must be default, repulsion[=RANGE] or none, got %s\n",
                 limits.c_str());
    return 2;
  }
  const auto withSaturation = [&](ChainScenario s) {
    if (limits == "repulsion")
      s.joint_limit_repulsion = jointLimitRepulsionStopping(kJointLimitRepulsionSpeed, limits_range);
    else if (limits == "none")
      s.joint_limit_repulsion.enabled = false;
    s.controller.saturation = saturation;
    s.navigation_every_held_link = every;
    s.stop_model = stop_model;
    s.repulsion.coupling = coupling;
    s.navigation_stall_by_progress = progress;
    s.navigation_link_attraction = attraction;
    return s;
  };

  std::printf("| arm | family | scenes | without escape: trapped (detected, not reached) | "
              "with: reached untouched | with: reached | with: collided (FCL) | "
              "median navigation time [s] | min clearance with [m] | "
              "with: over the joint velocity limits (peak max |qd_i|/v_max,i) |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> failures;
  for (const std::string& name : arms) {
    const TrapArm arm = makeTrapArm(name);
    for (TrapFamily f : families) {
      int made = 0, trapped = 0, ok = 0, reached = 0, collided = 0, over_speed = 0;
      double peak_speed = 0.0;
      std::vector<double> nav_times;
      double min_clear = 1e9;
      for (int seed = first; seed < first + seeds; ++seed) {
        const TrapScene sc = makeTrapScene(arm, f, static_cast<std::uint64_t>(seed));
        if (!sc.valid) {
          failures.push_back(fmt::format("{} {} seed {}: no scene ({} draws broke a condition)",
                                         name, toString(f), seed, kTrapDraws));
          continue;
        }
        ++made;
        const Judged plain = judge(withSaturation(withEscape(sc.scenario, false)), false);
        const bool was_trapped = plain.trap && !plain.reached;
        trapped += was_trapped;
        const Judged esc = judge(withSaturation(withEscape(sc.scenario, true)), true);
        const bool clear = esc.clearance > 0.0 && esc.self > 0.0;
        reached += esc.reached;
        collided += !clear;
        ok += esc.reached && clear;
        over_speed += esc.speed_steps > 0;
        peak_speed = std::max(peak_speed, esc.speed_ratio);
        min_clear = std::min(min_clear, esc.clearance);
        nav_times.push_back(esc.navigation_time);
        if (!was_trapped || !(esc.reached && clear))
          failures.push_back(fmt::format(
              "{} {} seed {}: without: {}{} (error {:.3f} m); with: {}{} error {:.3f} m, "
              "clearance {:.4f} m ({}), self {:.4f} m, navigation {:.1f} s{}",
              name, toString(f), seed, plain.trap ? "trap detected" : "no trap",
              plain.reached ? ", reached" : "", plain.final_error,
              esc.reached ? "reached" : "NOT reached", clear ? "" : ", COLLIDED", esc.final_error,
              esc.clearance, esc.link, esc.self, esc.navigation_time,
              esc.status ? fmt::format(", status {}", esc.status) : ""));
      }
      std::sort(nav_times.begin(), nav_times.end());
      std::printf("| %s | %s | %d | %d | %d | %d | %d | %.1f | %.4f | %d (%.2f) |\n", name.c_str(),
                  toString(f), made, trapped, ok, reached, collided,
                  nav_times.empty() ? 0.0 : nav_times[nav_times.size() / 2], min_clear,
                  over_speed, peak_speed);
      std::fflush(stdout);
    }
  }
  std::printf("\nfailures and exceptions:\n");
  for (const std::string& s : failures) std::printf("- %s\n", s.c_str());
  return 0;
}
