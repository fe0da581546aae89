// One crossing scene (tests/support/whole_arm_scenes.hpp) step by step through the scenario path
// (chainControl / chainAdvance, as simulate() runs it): every `every`-th step where a pair is in
// range, the clearances, each pair in range (distance r [m], force f [m/s^2], mass m [kg]), the
// joint speeds, the repulsion torque and the commanded torque against the effort limits (SAT:
// one is over). docs/whole-arm.md ("What fails, and why") reads the failing seeds with it.
//
//   cmake --build --preset ci --target impnav_whole_arm_trace
//   build/ci/tests/impnav_whole_arm_trace SEED [EVERY=20] [OPTIONS]
// OPTIONS, joined by '+': stacked (ArmRepulsionParams::coupling stacked), pairs (after each
// printed step, per pair in range: what each part of the command gives its separating
// acceleration g_iᵀ M⁻¹ τ_part — the pair's own repulsion a_i m_i f_i, the other pairs'
// repulsion, the impedance (task, null space, joint limits) — the plant's g_iᵀ q̈ (the clipped
// torque), the measured r̈ (second difference of the pair's distance over the last three steps),
// and the largest coupling cos_ij = gᵢᵀ M⁻¹ gⱼ / √(aᵢ aⱼ) to another pair in range),
// family=bar|shelf|table|crossing (default crossing), scene (print the scene at full precision:
// start joints, target, sphere).
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "impnav/model/chain_loader.hpp"
#include "support/pair_accelerations.hpp"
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
  const std::string options = argc > 3 ? argv[3] : "";
  const bool pairs = options.find("pairs") != std::string::npos;
  ArmSceneFamily family = ArmSceneFamily::crossing;
  for (ArmSceneFamily f : {ArmSceneFamily::bar, ArmSceneFamily::shelf, ArmSceneFamily::table})
    if (options.find(std::string("family=") + toString(f)) != std::string::npos) family = f;
  const auto shared = std::make_shared<const Chain>(loadBundledArm("panda"));
  const Chain& arm = *shared;
  const ArmScene scene = makeArmScene(arm, family, static_cast<std::uint64_t>(seed));
  if (!scene.valid) {
    std::fprintf(stderr, "seed %d: no scene\n", seed);
    return 1;
  }
  const geometry::MovingShape& ob = scene.obstacles[0];
  if (const auto* sp = std::get_if<geometry::Sphere>(&ob.shape))
    std::printf("seed %d: sphere radius %.3f m at (%.3f %.3f %.3f) m, velocity (%.3f %.3f %.3f) m/s, "
                "timed for %s; path clearance of the fixed core %.4f m\n",
                seed, sp->radius, sp->center.x(), sp->center.y(), sp->center.z(), ob.velocity.x(),
                ob.velocity.y(), ob.velocity.z(), scene.link.c_str(), scene.fixed_core_clearance);
  if (options.find("scene") != std::string::npos) {  // the scene at full precision
    std::printf("q0");
    for (int i = 0; i < arm.dof; ++i) std::printf(" %.17g", scene.q0[i]);
    std::printf("\ntarget %.17g %.17g %.17g\n", scene.target.x(), scene.target.y(), scene.target.z());
    if (const auto* sp = std::get_if<geometry::Sphere>(&ob.shape))
      std::printf("sphere %.17g %.17g %.17g radius %.17g velocity %.17g %.17g %.17g\n",
                  sp->center.x(), sp->center.y(), sp->center.z(), sp->radius, ob.velocity.x(),
                  ob.velocity.y(), ob.velocity.z());
  }
  ChainScenario sc = armSceneScenario(shared, scene, true);
  if (options.find("stacked") != std::string::npos) sc.repulsion.coupling = PairCoupling::stacked;
  PairHistory history;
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
    const bool printed = pairs && k % every == 0 && a.contact_count > 0;
    if (k == steps) break;
    // the parts' separating accelerations need this step's M⁻¹ (chainAdvance keeps the factor)
    ChainVec rep = a.tau, imp = l.control.tau_task + l.control.tau_null + l.control.tau_limits;
    l.control.model.llt.solveInPlace(rep);
    l.control.model.llt.solveInPlace(imp);
    chainAdvance(sc, l);
    printPairAccelerations(arm, a, rep, imp, ChainVec::Zero(arm.dof), l.qdd, history, k, sc.dt,
                           printed);
  }
  std::printf("smallest clearance %.4f m, self %.4f m (the controller's), largest |qd| %.2f rad/s\n",
              min_clear, min_self, max_qd);
  return 0;
}
