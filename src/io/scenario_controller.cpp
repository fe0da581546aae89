// The `controller` section of a scenario.
#include "scenario_parts.hpp"

namespace impnav::scenario_io {

NavigationParams parseNavigation(const Reader& r, const Map& m) {
  NavigationParams n;
  n.enabled = true;
  n.gain = r.number(m.require("gain", "a number > 0 (Kc / Ks)"), Domain::positive);
  if (auto x = m.get("trap_speed")) n.trap_speed = r.number(*x, Domain::positive);
  if (auto x = m.get("trap_time")) n.trap_time = r.number(*x, Domain::positive);
  return n;
}

ControllerParams parseController(const Reader& r, const Map& c) {
  ControllerParams p;
  if (auto v = c.get("type"))
    p.type = r.choice(*v, {"impedance", "joint_pd"}) == "joint_pd" ? ControllerType::joint_pd
                                                                     : ControllerType::impedance;
  if (auto v = c.get("stiffness")) p.stiffness = r.number(*v, Domain::positive);
  if (auto v = c.get("damping")) p.damping = r.number(*v, Domain::nonnegative);
  if (auto v = c.get("joint_limit_damping"))
    p.joint_limit_damping = r.number(*v, Domain::nonnegative);
  if (auto v = c.get("saturation"))
    p.saturation = r.choice(*v, {"none", "rescale"}) == "rescale" ? Saturation::rescale
                                                                   : Saturation::none;

  if (auto v = c.get("repulsion")) {
    const Map m(r, *v, {"gain", "range", "damping"});
    p.repulsion.enabled = true;
    p.repulsion.gain = r.number(m.require("gain", "a number >= 0 (Ko)"), Domain::nonnegative);
    p.repulsion.range = r.number(m.require("range", "a number > 0 (R, m)"), Domain::positive);
    if (auto x = m.get("damping")) p.repulsion.damping = r.number(*x, Domain::nonnegative);
  }

  if (auto v = c.get("navigation"))
    p.navigation = parseNavigation(r, Map(r, *v, {"gain", "trap_speed", "trap_time"}));

  if (auto v = c.get("compensation")) {
    const Map m(r, *v, {"inertia", "coriolis", "gravity", "friction"});
    if (auto x = m.get("inertia")) {
      if (x->node.IsScalar() && x->node.Scalar() == "none") {
        p.compensation.inertia_identity = true;
      } else if (plainNumber(x->node)) {
        p.compensation.inertia_scale = r.number(*x, Domain::positive);
      } else {
        r.fail(*x, fmt::format("must be a number > 0 (the scale of the controller's inertia "
                               "model) or \"none\", got {}", describe(x->node)));
      }
    }
    if (auto x = m.get("coriolis")) p.compensation.coriolis = r.boolean(*x);
    if (auto x = m.get("gravity")) p.compensation.gravity = r.boolean(*x);
    if (auto x = m.get("friction")) p.compensation.friction = r.boolean(*x);
  }

  if (auto v = c.get("singularity")) {
    const Map m(r, *v, {"threshold", "damping", "escape"});
    if (auto x = m.get("threshold")) p.singularity.threshold = r.number(*x, Domain::positive);
    if (auto x = m.get("damping")) p.singularity.max_damping = r.number(*x, Domain::positive);
    if (auto x = m.get("escape")) p.singularity.escape = r.boolean(*x);
  }

  // Combinations that would silently do nothing: the PD baseline ignores repulsion and
  // navigation, and a trap is only detected inside an obstacle's range of repulsion.
  if (p.type == ControllerType::joint_pd) {
    for (std::string_view key : {"navigation", "repulsion"})
      if (auto v = c.get(key))
        r.fail(*v, fmt::format("the joint-space PD baseline (controller.type: joint_pd) has no "
                               "{}; remove this block or use type: impedance", key));
  }
  if (p.navigation.enabled && !p.repulsion.enabled)
    r.fail(*c.get("navigation"), "needs controller.repulsion: a trap is an equilibrium inside an "
                                 "obstacle's range of repulsion");
  return p;
}

}  // namespace impnav::scenario_io
