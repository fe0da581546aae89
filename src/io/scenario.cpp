// Loading and validating scenario files (shared/spec/scenario.md; user docs:
// docs/scenario-format.md).
//
// The YAML is walked along the schema, never the other way round: every mapping is checked for
// unknown and duplicate keys before any of its values is read, every scalar is parsed strictly (no
// quoted numbers, no NaN or infinity, booleans only `true` / `false`), every value is checked
// against its domain, and then the scene as a whole (reachability, joint limits, obstacles over
// the start and over the target's whole path). The first problem found throws
// impnav::Error("<file>: <key path>: <reason> (line L)"); paths index lists from 0.
#include "impnav/io/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/io/yaml_reader.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"

namespace impnav {
namespace {

constexpr double kMaxSteps = 5e7;                       // duration / dt beyond this: error
constexpr std::uintmax_t kMaxFileBytes = 4u << 20;      // a scenario is a few dozen lines
constexpr double kMaxRecordEvery = 1e9;
constexpr std::size_t kMaxNameLength = 200;
constexpr std::size_t kMaxObstacles = 1000;
constexpr double kMaxObstacleExtent = 1e3;              // m: |centre coordinate|, radius
constexpr double kTargetSampleSpacing = 5e-4;           // m between checked target positions
constexpr double kMaxTargetSamples = 2e5;

// ---------------------------------------------------------------------------------------------
// Reading values (the one YAML reader, io/yaml_reader.hpp)

using yaml::describe;
using yaml::Domain;
using yaml::Map;
using yaml::plainNumber;
using yaml::Reader;
using yaml::Value;

template <int N>
std::string pointText(const Vec<N>& x) {
  std::string s = "(";
  for (int i = 0; i < N; ++i) s += fmt::format("{}{:g}", i ? ", " : "", x[i]);
  return s + ")";
}

// An N-vector: exactly N numbers (the arm's task-space dimension, or one per joint).
template <int N>
Vec<N> vector(const Reader& r, const Value& v, std::string_view robot, std::string_view what,
              Domain d = Domain::any) {
  const std::vector<double> xs = r.numbers(v, N, robot, what, d);
  Vec<N> out;
  for (int i = 0; i < N; ++i) out[i] = xs[static_cast<std::size_t>(i)];
  return out;
}

// One number for every joint, or a list of N.
template <int N>
Vec<N> perJoint(const Reader& r, const Value& v, std::string_view robot, Domain d) {
  if (v.node.IsSequence()) return vector<N>(r, v, robot, "numbers (one per joint)", d);
  if (!plainNumber(v.node))
    r.fail(v, fmt::format("expected {} for every joint or a list of {}, got {}",
                          yaml::domainText(d), N, describe(v.node)));
  return Vec<N>::Constant(r.number(v, d));
}

// ---------------------------------------------------------------------------------------------
// The robot

template <int N>
ArmParameters<N> builtinArm() {
  if constexpr (N == 3)
    return elbow3Parameters();
  else
    return planar2Parameters();
}

template <int N>
ArmParameters<N> parseRobot(const Reader& r, const Map& robot, const std::string& model) {
  ArmParameters<N> p = builtinArm<N>();
  const ArmParameters<N> builtin = p;

  if (auto v = robot.get("base_height")) {
    if constexpr (N == 3)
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
        if (N == 3 && i == 0)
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

// ---------------------------------------------------------------------------------------------
// The scene

template <int N>
void parseStart(const Reader& r, const Value& v, const Model<N>& model, Scenario<N>& s) {
  const std::string& robot = model.params.name;
  if (v.node.IsSequence()) {
    s.start_x = vector<N>(r, v, robot, "numbers (the tool point, m)");
    try {
      s.start_q = inverseKinematics(model, s.start_x);
    } catch (const Error& e) {
      r.fail(v, e.what());
    }
    return;
  }
  if (!v.node.IsMap())
    r.fail(v, fmt::format("expected the tool point (a list of {} numbers) or {{joints: [...]}}, "
                          "got {}", N, describe(v.node)));
  const Map start(r, v, {"joints"});
  const Value joints = start.require("joints", fmt::format("{} joint angles in rad", N));
  s.start_q = vector<N>(r, joints, robot, "joint angles (rad)");
  for (int i = 0; i < N; ++i)
    if (!(s.start_q[i] >= model.params.q_min[i] && s.start_q[i] <= model.params.q_max[i]))
      r.fail(joints, fmt::format("q{} = {:g} rad is outside its joint limits [{:g}, {:g}]", i + 1,
                                 s.start_q[i], model.params.q_min[i], model.params.q_max[i]));
  s.start_x = toolPosition(model, s.start_q);
}

// Returns the Value of the target's position and of its motion block (if any), for messages.
template <int N>
std::pair<Value, std::optional<Value>> parseTarget(const Reader& r, const Value& v,
                                                   const std::string& robot, Target<N>& t) {
  if (v.node.IsSequence()) {
    t.motion = TargetMotion::fixed;
    t.position = vector<N>(r, v, robot, "numbers (the target point, m)");
    return {v, std::nullopt};
  }
  if (!v.node.IsMap())
    r.fail(v, fmt::format("expected the target point (a list of {} numbers) or "
                          "{{position: [...], motion: {{...}}}}, got {}", N, describe(v.node)));
  const Map target(r, v, {"position", "motion"});
  const Value position = target.require("position", fmt::format("a list of {} numbers (m)", N));
  t.position = vector<N>(r, position, robot, "numbers (the target point, m)");
  const std::optional<Value> mv = target.get("motion");
  if (!mv) return {position, std::nullopt};

  const Map motion(r, *mv, {"type", "radius", "omega", "velocity"});
  const std::string type =
      r.choice(motion.require("type", "static | line | circle"), {"static", "line", "circle"});
  auto forbid = [&](std::string_view key, std::string_view used_by) {
    if (auto x = motion.get(key))
      r.fail(*x, fmt::format("only for type {}; this motion is {}", used_by, type));
  };
  if (type == "static") {
    t.motion = TargetMotion::fixed;
    forbid("radius", "circle");
    forbid("omega", "circle");
    forbid("velocity", "line");
  } else if (type == "line") {
    t.motion = TargetMotion::line;
    forbid("radius", "circle");
    forbid("omega", "circle");
    const Value velocity =
        motion.require("velocity", fmt::format("a list of {} numbers (m/s)", N));
    t.velocity = vector<N>(r, velocity, robot, "numbers (m/s)");
  } else {
    t.motion = TargetMotion::circle;
    forbid("velocity", "line");
    t.radius = r.number(motion.require("radius", "a number > 0 (m)"), Domain::positive);
    t.omega = r.number(motion.require("omega", "a number (rad/s)"), Domain::any);
  }
  return {position, mv};
}

template <int N>
std::vector<Obstacle<N>> parseObstacles(const Reader& r, const Value& v, const std::string& robot) {
  if (!v.node.IsSequence())
    r.fail(v, fmt::format("expected a list of {{center, radius}}, got {}", describe(v.node)));
  if (v.node.size() > kMaxObstacles)
    r.fail(v, fmt::format("{} obstacles; at most {} are supported", v.node.size(), kMaxObstacles));
  std::vector<Obstacle<N>> out;
  for (const Value& item : r.items(v)) {
    const Map o(r, item, {"center", "radius"});
    Obstacle<N> ob;
    const Value center = o.require("center", fmt::format("a list of {} numbers (m)", N));
    ob.center = vector<N>(r, center, robot, "numbers");
    const Value radius = o.require("radius", "a number > 0 (m)");
    ob.radius = r.number(radius, Domain::positive);
    // Finite is not enough: squared distances to a centre 1e200 m away overflow to infinity.
    if (ob.center.cwiseAbs().maxCoeff() > kMaxObstacleExtent)
      r.fail(center, fmt::format("coordinates beyond ±{:g} m are not supported (the arms reach "
                                 "about a metre), got {}",
                                 kMaxObstacleExtent, pointText<N>(ob.center)));
    if (ob.radius > kMaxObstacleExtent)
      r.fail(radius, fmt::format("must be at most {:g} m, got {:g}", kMaxObstacleExtent, ob.radius));
    out.push_back(ob);
  }
  return out;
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

  if (auto v = c.get("navigation")) {
    const Map m(r, *v, {"gain", "trap_speed", "trap_time"});
    p.navigation.enabled = true;
    p.navigation.gain = r.number(m.require("gain", "a number > 0 (Kc / Ks)"), Domain::positive);
    if (auto x = m.get("trap_speed")) p.navigation.trap_speed = r.number(*x, Domain::positive);
    if (auto x = m.get("trap_time")) p.navigation.trap_time = r.number(*x, Domain::positive);
  }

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

bool safeName(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > kMaxNameLength) return false;
  if (!yaml::validUtf8(name)) return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return c == '/' || c == '\\' || u < 32 || u == 127;
  });
}

// The start and every position the target takes must be reachable, within the joint limits and
// outside every obstacle.
template <int N>
void checkScene(const Reader& r, const Model<N>& model, const Scenario<N>& s, const Value& start,
                const Value& position, const std::optional<Value>& motion) {
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle<N>& o = s.obstacles[i];
    if (contains(o, s.start_x))
      r.fail(start, fmt::format("the start point {} m is inside (or on) obstacles[{}] (center {}, "
                                "radius {:g})", pointText<N>(s.start_x), i,
                                pointText<N>(o.center), o.radius));
  }

  // Sample the target's path finely enough that it moves at most ~0.5 mm between two checks
  // (a circle repeats itself: one period is enough); bounded, for absurd inputs.
  double samples = 0.0;
  double horizon = s.duration;
  if (s.target.motion != TargetMotion::fixed) {
    double speed = s.target.velocity.norm();
    if (s.target.motion == TargetMotion::circle) {
      speed = std::abs(s.target.radius * s.target.omega);
      if (s.target.omega != 0.0) horizon = std::min(horizon, 2.0 * kPi / std::abs(s.target.omega));
    }
    samples = std::max(200.0, std::ceil(speed * horizon / kTargetSampleSpacing));
    samples = std::min(samples, kMaxTargetSamples);
  }
  const auto n = static_cast<long>(samples);
  for (long k = 0; k <= n; ++k) {
    const double t = n > 0 ? horizon * static_cast<double>(k) / static_cast<double>(n) : 0.0;
    const Vec<N> x = s.target.positionAt(t);
    // A moving target is reported at its motion (at t = 0 a circle is already `radius` away from
    // `position`), a static one at its position.
    const bool moving = n > 0;
    const Value& where = moving ? *motion : position;
    auto when = [&] {
      return moving ? fmt::format("the moving target {} the work volume at t = {:.4g} s: ",
                                  k == 0 ? "is outside" : "leaves", t)
                    : std::string();
    };
    if (!x.allFinite()) r.fail(where, when() + "its position is not finite");
    try {
      inverseKinematics(model, x);
    } catch (const Error& e) {
      r.fail(where, when() + e.what());
    }
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const Obstacle<N>& o = s.obstacles[i];
      if (contains(o, x))
        r.fail(where,
               fmt::format("the target{} {} m is inside (or on) obstacles[{}] (center {}, radius "
                           "{:g})", moving ? fmt::format(" at t = {:.4g} s", t) : "",
                           pointText<N>(x), i, pointText<N>(o.center), o.radius));
    }
  }
}

template <int N>
Scenario<N> buildScenario(const Reader& r, const Map& top, const Map& robot,
                          const std::string& model_name, const std::string& origin) {
  Scenario<N> s;
  s.source = origin;

  if (auto v = top.get("name")) {
    s.name = r.text(*v);
    if (!safeName(s.name))
      r.fail(*v, fmt::format("\"{}\" is not a safe folder name: it must be 1 to {} characters, "
                             "without '/', '\\' or control characters, and not \".\" or \"..\"",
                             printableExcerpt(s.name), kMaxNameLength));
  } else {
    s.name = std::filesystem::path(origin).stem().string();
    if (!safeName(s.name))
      r.fail(top.self().mark, "name", "name",
             fmt::format("the default (the file's stem, \"{}\") is not a safe folder name; set "
                         "name", printableExcerpt(s.name)));
  }
  if (auto v = top.get("description")) s.description = r.text(*v);

  s.arm = parseRobot<N>(r, robot, model_name);
  Model<N> model;
  try {
    model = buildModel(s.arm);
  } catch (const Error& e) {
    r.fail(robot.self(), e.what());
  }

  // Blocks whose values do not depend on the others first, then the scene.
  if (auto v = top.get("obstacles")) s.obstacles = parseObstacles<N>(r, *v, model_name);

  if (auto v = top.get("controller")) {
    const Map c(r, *v, {"type", "stiffness", "damping", "repulsion", "joint_limit_damping",
                        "saturation", "navigation", "compensation", "singularity"});
    s.controller = parseController(r, c);
  }

  std::optional<Value> dt_value;
  if (auto v = top.get("simulation")) {
    const Map m(r, *v, {"dt", "duration", "integrator", "record_every"});
    if (auto x = m.get("dt")) {
      s.dt = r.number(*x, Domain::positive);
      dt_value = x;
    }
    if (auto x = m.get("duration")) s.duration = r.number(*x, Domain::positive);
    if (auto x = m.get("integrator"))
      s.integrator = *parseIntegrator(r.choice(*x, {"euler", "semi_implicit", "rk4"}));
    if (auto x = m.get("record_every"))
      s.record_every = r.integer(*x, 1, kMaxRecordEvery);
    const Value where = dt_value ? *dt_value : m.self();
    const std::string path = dt_value ? where.path : "simulation.dt";
    if (s.dt > s.duration)
      r.fail(where.mark, path, path,
             fmt::format("dt = {:g} s is larger than the duration {:g} s", s.dt, s.duration));
    if (s.duration / s.dt > kMaxSteps)
      r.fail(where.mark, path, path,
             fmt::format("duration / dt = {:.3g} steps is more than the {:g} allowed (the run "
                         "would exhaust memory and time); raise dt or shorten the duration",
                         s.duration / s.dt, kMaxSteps));
  }

  if (auto v = top.get("success")) {
    const Map m(r, *v, {"tolerance"});
    if (auto x = m.get("tolerance")) s.tolerance = r.number(*x, Domain::positive);
  }

  const Value start = top.require("start", fmt::format("the tool point (a list of {} numbers) or "
                                                       "{{joints: [...]}}", N));
  parseStart<N>(r, start, model, s);
  const Value target = top.require("target", fmt::format("the target point (a list of {} "
                                                         "numbers) or {{position, motion}}", N));
  const auto [position, motion] = parseTarget<N>(r, target, model_name, s.target);

  checkScene<N>(r, model, s, start, position, motion);
  return s;
}

AnyScenario parse(const std::string& yaml_text, const std::string& origin) {
  const Reader r(origin);
  const YAML::Node root = yaml::loadOneDocument(
      r, yaml_text, "a scenario", "the scenario is empty; it needs at least robot, start and target");
  const Map top(r, r.root(root),
                {"name", "description", "robot", "start", "target", "obstacles", "controller",
                 "simulation", "success"});
  const Value robot_value = top.require("robot", "a mapping with model: elbow3 | planar2");
  const Map robot(r, robot_value,
                  {"model", "base_height", "links", "gravity", "payload", "friction",
                   "joint_limits", "torque_limits"});
  const std::string model =
      r.choice(robot.require("model", "elbow3 | planar2"), {"elbow3", "planar2"});
  if (model == "elbow3") return buildScenario<3>(r, top, robot, model, origin);
  return buildScenario<2>(r, top, robot, model, origin);
}

}  // namespace

AnyScenario parseScenario(const std::string& yaml_text, const std::string& origin) {
  try {
    return parse(yaml_text, origin);
  } catch (const YAML::Exception& e) {
    // Not expected (values are read through the checks above); still a message, never a crash.
    throw Error(fmt::format("{}: cannot read the YAML: {}", origin, e.what()));
  }
}

AnyScenario loadScenario(const std::filesystem::path& file) {
  return parseScenario(yaml::readInputFile(file, "scenario file", kMaxFileBytes), file.string());
}

}  // namespace impnav
