// The rates of whole-arm avoidance over many seeded scenes (tests/support/whole_arm_scenes.hpp):
// per family, how many scenes the generator made, how often the impedance controller alone
// collides (always, by construction), how often the whole-arm repulsion keeps every link clear
// (FCL on the recorded trajectory, self pairs included) and how often it reaches the target;
// every failure listed with its seed. A scene whose obstacle passes through the arm's fixed core
// (a part no joint can move: whole_arm_scenes.hpp, armFixedCore) is unavoidable: it is counted
// apart, and its clearance compared with the core's depth (no controller can do better). docs/whole-arm.md has the numbers. The whole-arm runs go
// through the scenario path (armSceneScenario: a ChainScenario run by simulate(), as a scenario
// file would), their recorded joint trajectories judged by FCL.
//
//   cmake --build --preset ci --target impnav_whole_arm_rates
//   build/ci/tests/impnav_whole_arm_rates [SEEDS=50] [FIRST_SEED=0] [OPTIONS=clip] [FAMILY]
// OPTIONS: clip (the defaults), or any of rescale, fade, damped, nav, long joined by '+': rescale =
// controller.saturation rescale (Cartesian Rescaling instead of the actuators' clip), fade /
// damped = ArmRepulsionParams::fade_singular true (the default) / false (the damped mass for
// pairs the joints can barely move, the law before); nav = the trap escape on
// (controller.navigation, gain 1 m/s^2, as the trap families' scenarios: bench/trap_families.hpp)
// and the run 25 s long as theirs (a trap is declared after 2 s at rest, the escape takes
// seconds); long = the run 25 s long without the escape (what the longer time alone gives);
// every (with nav) = the link episode's force on every body within R of the holder
// (ArmNavigationParams::every_held_link); stops / free = the controller's model with / without
// the joint stops (ChainScenario::stop_model, control/joint_stops.hpp; else its default);
// stacked = ArmRepulsionParams::coupling stacked (several pairs in range as one task; summed,
// the default, otherwise);
// limits = the joint-limit repulsion on (ChainScenario::joint_limit_repulsion with its default
// gains, control/joint_limit_repulsion.hpp; off by default); progress (with nav) = a stall is
// also an episode's point without net progress (ArmNavigationParams::stall_by_progress);
// FAMILY: bar, shelf, table or crossing alone.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "impnav/model/chain_loader.hpp"
#include "support/whole_arm_scenes.hpp"

using namespace impnav;
using namespace impnav::testsupport;

int main(int argc, char** argv) {
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 50;
  const int first = argc > 2 ? std::atoi(argv[2]) : 0;
  const std::string options = argc > 3 ? argv[3] : "clip";
  const bool rescale = options.find("rescale") != std::string::npos;
  const bool fade = options.find("fade") != std::string::npos;
  const bool damped = options.find("damped") != std::string::npos;
  const bool nav = options.find("nav") != std::string::npos;
  const bool longer = nav || options.find("long") != std::string::npos;
  constexpr double kEscapeDuration = 25.0;  // [s], the trap families' (bench/trap_families.cpp)
  const std::string only = argc > 4 ? argv[4] : "";
  const auto shared = std::make_shared<const Chain>(loadBundledArm("panda"));
  const Chain& arm = *shared;
  std::printf("| family | scenes | impedance alone collides | unavoidable (through the fixed core) | "
              "whole arm: clear (of the avoidable) | reached (5 mm) | "
              "final error median / max [m] | min clearance, avoidable [m] | "
              "reached and clear | trap detected |\n"
              "|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> failures;
  for (ArmSceneFamily f : {ArmSceneFamily::bar, ArmSceneFamily::shelf, ArmSceneFamily::table,
                           ArmSceneFamily::crossing}) {
    if (!only.empty() && only != toString(f)) continue;
    int made = 0, collided = 0, clear = 0, reached = 0, unavoidable = 0, reached_clear = 0;
    int trapped = 0;
    std::vector<double> errors;
    double min_clear = 1e9;
    for (int s = first; s < first + seeds; ++s) {
      const ArmScene sc = makeArmScene(arm, f, static_cast<std::uint64_t>(s));
      if (!sc.valid) {
        failures.push_back(std::string(toString(f)) + " seed " + std::to_string(s) +
                           ": no scene (50 draws broke a condition)");
        continue;
      }
      ++made;
      collided += sc.baseline_clearance < 0.0;
      ChainScenario scenario = armSceneScenario(shared, sc, true);
      if (rescale) scenario.controller.saturation = Saturation::rescale;
      if (options.find("stops") != std::string::npos) scenario.stop_model = true;
      if (options.find("free") != std::string::npos) scenario.stop_model = false;
      if (fade || damped) scenario.repulsion.fade_singular = fade;
      if (options.find("stacked") != std::string::npos)
        scenario.repulsion.coupling = PairCoupling::stacked;
      if (options.find("limits") != std::string::npos) scenario.joint_limit_repulsion.enabled = true;
      if (options.find("progress") != std::string::npos)
        scenario.navigation_stall_by_progress = true;
      if (longer) scenario.duration = kEscapeDuration;
      if (nav) {
        scenario.navigation = NavigationParams{};
        scenario.navigation.gain = 1.0;
        scenario.navigation.enabled = true;
        scenario.navigation_every_held_link = options.find("every") != std::string::npos;
      }
      const ArmScenarioOutcome run = runArmScenario(scenario);
      const ArmLoopOutcome& o = run.loop;
      const bool ok = o.finite && o.min_clearance > 0.0 && o.min_self_clearance > 0.0;
      unavoidable += sc.unavoidable();
      if (!sc.unavoidable()) {
        clear += ok;
        min_clear = std::min(min_clear, o.min_clearance);
      }
      reached += o.reached;
      reached_clear += o.reached && ok;
      trapped += run.trap_detected;
      errors.push_back(o.final_error);
      if (!ok || !o.reached || sc.unavoidable()) {
        char line[500], core[120] = "", navs[80] = "";
        if (nav)
          std::snprintf(navs, sizeof navs, ", %s, navigation %.1f s",
                        run.trap_detected ? "trap" : "no trap", run.navigation_time);
        if (sc.unavoidable())
          std::snprintf(core, sizeof core, "UNAVOIDABLE (path %.4f m into the fixed core) ",
                        -sc.fixed_core_clearance);
        std::snprintf(line, sizeof line,
                      "%s seed %d: %s%s%s clearance %.4f m (%s), self %.4f m, final error %.4f m%s",
                      toString(f), s, core, ok ? "" : "COLLIDED ", o.reached ? "" : "not reached;",
                      o.min_clearance, o.closest_link.c_str(), o.min_self_clearance, o.final_error,
                      navs);
        failures.emplace_back(line);
      }
    }
    std::sort(errors.begin(), errors.end());
    const double median = errors.empty() ? 0.0 : errors[errors.size() / 2];
    const double worst = errors.empty() ? 0.0 : errors.back();
    std::printf("| %s | %d | %d | %d | %d of %d | %d | %.4f / %.4f | %.4f | %d | %d |\n",
                toString(f), made, collided, unavoidable, clear, made - unavoidable, reached, median,
                worst, min_clear, reached_clear, trapped);
    std::fflush(stdout);
  }
  std::printf("\nfailures:\n");
  for (const std::string& s : failures) std::printf("- %s\n", s.c_str());
  return 0;
}
