// The `robot` section of a scenario: a built-in arm and the file's overrides.
#include "scenario_parts.hpp"

namespace impnav::scenario_io {

namespace {

// The built-in arm of that name (robot.model), whose number of joints the caller chose by it.
template <int N>
ArmParameters<N> builtinArm(const std::string& model) {
  if constexpr (N == 3) {
    if (model == "elbow3") return elbow3Parameters();
  } else if constexpr (N == 2) {
    if (model == "planar2") return planar2Parameters();
  }
  throw Error(fmt::format("robot.model: no built-in arm '{}' with {} joints", model, N));
}

}  // namespace

template <int N>
ArmParameters<N> parseRobot(const Reader& r, const Map& robot, const std::string& model) {
  ArmParameters<N> p = builtinArm<N>(model);
  const ArmParameters<N> builtin = p;

  if (auto v = robot.get("base_height")) {
    if (p.kind == ArmKind::elbow3)
      p.base_height = r.number(*v, Domain::nonnegative);
    else
      r.fail(*v, "only elbow3 has a base height (L1); planar2's link lengths are "
                 "robot.links[i].length");
  }

  if (auto v = robot.get("links")) {
    if (!v->node.IsSequence())
      r.fail(*v, fmt::format("expected a list of {} links for {}, got {}", N, model,
                             describe(v->node)));
    if (v->node.size() != static_cast<std::size_t>(N))
      r.fail(*v, fmt::format("expected {} links for {}, got {}", N, model, v->node.size()));
    const std::vector<Value> links = r.items(*v);
    for (int i = 0; i < N; ++i) {
      const Map link(r, links[i], {"length", "mass", "com", "inertia"});
      LinkParameters& l = p.links[i];
      const LinkParameters& d = builtin.links[i];
      if (auto x = link.get("length")) {
        if (p.kind == ArmKind::elbow3 && i == 0)
          r.fail(*x, "elbow3's first link is the vertical base link; its height is "
                     "robot.base_height");
        l.length = r.number(*x, Domain::positive);
        // The centre of mass keeps its place relative to the link (planar2: at the end;
        // elbow3: the middle) unless given.
        if (!link.has("com") && d.length > 0.0) l.com = d.com / d.length * l.length;
      }
      if (auto x = link.get("mass")) l.mass = r.number(*x, Domain::positive);
      if (auto x = link.get("com")) l.com = r.number(*x, Domain::any);
      if (auto x = link.get("inertia"))
        l.inertia = vector<3>(r, *x, model, "numbers [ixx, iyy, izz]", Domain::nonnegative);
    }
  }

  if (auto v = robot.get("gravity")) {
    const Vec<N> g = vector<N>(r, *v, model, "numbers");
    p.gravity = Vec3::Zero();
    p.gravity.template head<N>() = g;
  }
  if (auto v = robot.get("payload")) p.payload = r.number(*v, Domain::nonnegative);

  if (auto v = robot.get("friction")) {
    const Map friction(r, *v, {"viscous", "coulomb"});
    if (auto x = friction.get("viscous"))
      p.viscous = perJoint<N>(r, *x, model, Domain::nonnegative);
    if (auto x = friction.get("coulomb"))
      p.coulomb = perJoint<N>(r, *x, model, Domain::nonnegative);
  }

  if (auto v = robot.get("joint_limits")) {
    if (!v->node.IsSequence())
      r.fail(*v, fmt::format("expected a list of {} [min, max] pairs for {}, got {}", N, model,
                             describe(v->node)));
    if (v->node.size() != static_cast<std::size_t>(N))
      r.fail(*v, fmt::format("expected {} [min, max] pairs (one per joint) for {}, got {}", N,
                             model, v->node.size()));
    const std::vector<Value> pairs = r.items(*v);
    for (int i = 0; i < N; ++i) {
      const Vec<2> lim = vector<2>(r, pairs[i], model, "numbers [min, max] in rad");
      if (!(lim[0] < lim[1]))
        r.fail(pairs[i], fmt::format("min must be < max, got [{:g}, {:g}]", lim[0], lim[1]));
      p.q_min[i] = lim[0];
      p.q_max[i] = lim[1];
    }
  }

  if (auto v = robot.get("torque_limits")) {
    if (v->node.IsSequence()) {
      if (v->node.size() != static_cast<std::size_t>(N))
        r.fail(*v, fmt::format("expected {} torque limits (one per joint) for {}, got {}", N,
                               model, v->node.size()));
      const std::vector<Value> xs = r.items(*v);
      for (int i = 0; i < N; ++i) {
        if (xs[i].node.IsNull()) continue;  // null: this joint is unlimited
        if (!plainNumber(xs[i].node))
          r.fail(xs[i], fmt::format("must be a number > 0 (N m) or null for an unlimited joint, "
                                    "got {}", describe(xs[i].node)));
        p.tau_max[i] = r.number(xs[i], Domain::positive);
      }
    } else {
      if (!plainNumber(v->node))
        r.fail(*v, fmt::format("expected a number > 0 for every joint or a list of {} (a number "
                               "or null each), got {}", N, describe(v->node)));
      p.tau_max = Vec<N>::Constant(r.number(*v, Domain::positive));
    }
  }

  try {
    checkParameters(p);
  } catch (const Error& e) {
    // The model names the field at fault as data (Error::key(), e.g. "links[1].length"):
    // point at the robot key that holds it.
    const std::string key = e.key().empty() ? "robot" : "robot." + e.key();
    YAML::Mark mark = robot.self().mark;
    for (std::string_view k : {"links", "joint_limits", "torque_limits", "friction", "gravity",
                               "payload", "base_height"})
      if (auto v = robot.get(k); v && key.rfind(v->path, 0) == 0) mark = v->mark;
    r.fail(mark, key, key, e.what());
  }
  return p;
}

template ArmParameters<2> parseRobot<2>(const Reader&, const Map&, const std::string&);
template ArmParameters<3> parseRobot<3>(const Reader&, const Map&, const std::string&);

}  // namespace impnav::scenario_io
