// A trap-family scene (bench/trap_families.hpp) as a scenario file, for `impnav run` and for the
// tests that a scenario's keys reach the ChainScenario they describe
// (tests/io/scenario_chain_options_test.cpp; tests/tools/trap_escape_rates.cpp --yaml). Written
// with 17 significant digits, so that loading it gives the scene's numbers exactly. The
// whole-arm options (controller.joint_stops, controller.repulsion.coupling,
// controller.navigation.stall / held_links / link_attraction, controller.joint_limit_repulsion)
// are written when they are not at their defaults. Free of GoogleTest.
#pragma once

#include <string>
#include <variant>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "impnav/bench/trap_families.hpp"
#include "impnav/sim/chain_scenario.hpp"

namespace impnav::testsupport {

inline std::string yamlVec3(const Vec3& v) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", v.x(), v.y(), v.z());
}

inline std::string yamlOfTrapScene(const bench::TrapArm& arm, const ChainScenario& s) {
  std::string y = fmt::format("# {} (bench/trap_families.hpp), written by "
                              "impnav_trap_escape_rates --yaml\n",
                              s.name);
  std::string home;
  for (int i = 0; i < s.home.size(); ++i) home += fmt::format("{}{:.17g}", i ? ", " : "", s.home[i]);
  if (arm.name == "panda" || arm.name == "ur5e")
    y += fmt::format("name: {}\nrobot: {{model: {}, home: [{}]}}\n", s.name, arm.name, home);
  else
    y += fmt::format("name: {}\nrobot: {{file: {}, home: [{}]}}\n", s.name, arm.file, home);
  y += "start: {joints: [";
  for (int i = 0; i < s.start_q.size(); ++i)
    y += fmt::format("{}{:.17g}", i ? ", " : "", s.start_q[i]);
  y += "]}\n";
  y += fmt::format("target: {}\nobstacles:\n", yamlVec3(s.target.position));
  for (const ChainObstacle& o : s.obstacles) {
    if (const auto* b = std::get_if<geometry::Box>(&o.shape.shape)) {
      const Eigen::Quaterniond q(b->rotation);
      y += fmt::format("  - {{shape: box, center: {}, size: {}, orientation: {{quaternion: "
                       "[{:.17g}, {:.17g}, {:.17g}, {:.17g}]}}}}\n",
                       yamlVec3(b->center), yamlVec3(b->size), q.w(), q.x(), q.y(), q.z());
    } else if (const auto* c = std::get_if<geometry::Capsule>(&o.shape.shape)) {
      y += fmt::format("  - {{shape: capsule, from: {}, to: {}, radius: {:.17g}}}\n",
                       yamlVec3(c->a), yamlVec3(c->b), c->radius);
    }
  }
  const RepulsionParams& rp = s.repulsion.obstacles;
  y += fmt::format("controller:\n  stiffness: {}\n  damping: {}\n  repulsion: {{gain: {}, "
                   "range: {}, damping: {}{}}}\n",
                   s.controller.stiffness, s.controller.damping, rp.gain, rp.range, rp.damping,
                   s.repulsion.coupling == PairCoupling::stacked ? ", coupling: stacked" : "");
  if (s.stop_model) y += "  joint_stops: true\n";
  if (s.joint_limit_repulsion.enabled) {
    const RepulsionParams& jl = s.joint_limit_repulsion;
    y += fmt::format("  joint_limit_repulsion: {{gain: {:.17g}, range: {:.17g}, damping: {:.17g}}}\n",
                     jl.gain, jl.range, jl.damping);
  }
  if (s.navigation.enabled)
    y += fmt::format("  navigation: {{gain: {}{}{}{}}}\n", s.navigation.gain,
                     s.navigation_stall_by_progress ? ", stall: progress" : "",
                     s.navigation_every_held_link ? ", held_links: every" : "",
                     s.navigation_link_attraction ? "" : ", link_attraction: false");
  y += fmt::format("simulation: {{dt: {}, duration: {}, integrator: euler, record_every: {}}}\n",
                   s.dt, s.duration, s.record_every);
  y += fmt::format("success: {{tolerance: {}}}\n", s.tolerance);
  return y;
}

}  // namespace impnav::testsupport
