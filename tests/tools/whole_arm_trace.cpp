// One crossing scene (tests/support/whole_arm_scenes.hpp) step by step through the scenario path
// (chainControl / chainAdvance, as simulate() runs it): every `every`-th step where a pair is in
// range, the clearances, each pair in range (distance r [m], force f [m/s^2], mass m [kg]), the
// joint speeds, the repulsion torque and the commanded torque against the effort limits (SAT:
// one is over). docs/whole-arm.md ("What fails, and why") reads the failing seeds with it.
//
//   cmake --build --preset ci --target impnav_whole_arm_trace
//   build/ci/tests/impnav_whole_arm_trace SEED [EVERY=20]
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "impnav/model/chain_loader.hpp"
#include "support/whole_arm_scenes.hpp"

using namespace impnav;
using namespace impnav::testsupport;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: impnav_whole_arm_trace SEED [EVERY=20]\n");
    return 2;
  }
  const int seed = std::atoi(argv[1]);
  const int every = argc > 2 ? std::max(1, std::atoi(argv[2])) : 20;
  const auto shared = std::make_shared<const Chain>(loadBundledArm("panda"));
  const Chain& arm = *shared;
  const ArmScene scene = makeArmScene(arm, ArmSceneFamily::crossing, static_cast<std::uint64_t>(seed));
  if (!scene.valid) {
    std::fprintf(stderr, "seed %d: no scene\n", seed);
    return 1;
  }
  const geometry::MovingShape& ob = scene.obstacles[0];
  const auto& sp = std::get<geometry::Sphere>(ob.shape);
  std::printf("seed %d: sphere radius %.3f m at (%.3f %.3f %.3f) m, velocity (%.3f %.3f %.3f) m/s, "
              "timed for %s; path clearance of the fixed core %.4f m\n",
              seed, sp.radius, sp.center.x(), sp.center.y(), sp.center.z(), ob.velocity.x(),
              ob.velocity.y(), ob.velocity.z(), scene.link.c_str(), scene.fixed_core_clearance);
  const ChainScenario sc = armSceneScenario(shared, scene, true);
  ChainLoop l = makeChainLoop(sc);
  ChainStepRecord rec;
  const int steps = static_cast<int>(std::lround(sc.duration / sc.dt));
  double min_clear = 1e9, min_self = 1e9, max_qd = 0.0;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * sc.dt;
    chainControl(sc, l, t, rec);
    const ArmRepulsionData& a = l.arm_data;
    bool sat = false;
    for (int i = 0; i < arm.dof; ++i)
      sat |= std::abs(l.commanded[i]) > arm.joints[static_cast<std::size_t>(i)].effort_limit;
    min_clear = std::min(min_clear, a.clearance);
    min_self = std::min(min_self, a.self_clearance);
    max_qd = std::max(max_qd, l.qd.norm());
    if (k % every == 0 && a.contact_count > 0) {
      std::printf("t %.3f clearance %.4f (%s) self %.4f%s |", t, a.clearance,
                  closestLink(arm, a).c_str(), a.self_clearance, sat ? " SAT" : "");
      for (std::size_t c = 0; c < a.contact_count; ++c) {
        const ArmContact& ct = a.contacts[c];
        std::printf(" %s%s-%s r %.3f f %.2f m %.2f;", ct.self ? "self " : "",
                    arm.shapes[static_cast<std::size_t>(ct.shape)].link.c_str(),
                    ct.self ? arm.shapes[static_cast<std::size_t>(ct.other)].link.c_str() : "obstacle",
                    ct.distance, ct.force, ct.mass);
      }
      std::printf(" |qd| %.2f tool speed %.2f qd", l.qd.norm(), l.control.xdot.norm());
      for (int i = 0; i < arm.dof; ++i) std::printf(" %.2f", l.qd[i]);
      std::printf(" repulsion");
      for (int i = 0; i < arm.dof; ++i) std::printf(" %.1f", l.arm_data.tau[i]);
      std::printf(" commanded/limit");
      for (int i = 0; i < arm.dof; ++i)
        std::printf(" %.0f/%.0f", l.commanded[i], arm.joints[static_cast<std::size_t>(i)].effort_limit);
      std::printf("\n");
    }
    if (k == steps) break;
    chainAdvance(sc, l);
  }
  std::printf("smallest clearance %.4f m, self %.4f m (the controller's), largest |qd| %.2f rad/s\n",
              min_clear, min_self, max_qd);
  return 0;
}
