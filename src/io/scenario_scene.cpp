// The scene of a scenario: `start`, `target`, `obstacles`, and the check that the whole can start.
#include "scenario_parts.hpp"

#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav::scenario_io {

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
                                                   const std::string& robot, Target<N>& t,
                                                   std::optional<Value>* orientation) {
  if (v.node.IsSequence()) {
    t.motion = TargetMotion::fixed;
    t.position = vector<N>(r, v, robot, "numbers (the target point, m)");
    return {v, std::nullopt};
  }
  if (!v.node.IsMap())
    r.fail(v, fmt::format("expected the target point (a list of {} numbers) or "
                          "{{position: [...], motion: {{...}}}}, got {}", N, describe(v.node)));
  const Map target(r, v, orientation ? std::vector<std::string_view>{"position", "motion", "orientation"}
                                     : std::vector<std::string_view>{"position", "motion"});
  if (orientation) *orientation = target.get("orientation");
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

template void parseStart<2>(const Reader&, const Value&, const Model<2>&, Scenario<2>&);
template void parseStart<3>(const Reader&, const Value&, const Model<3>&, Scenario<3>&);
template std::pair<Value, std::optional<Value>> parseTarget<2>(const Reader&, const Value&,
                                                               const std::string&, Target<2>&,
                                                               std::optional<Value>*);
template std::pair<Value, std::optional<Value>> parseTarget<3>(const Reader&, const Value&,
                                                               const std::string&, Target<3>&,
                                                               std::optional<Value>*);
template std::vector<Obstacle<2>> parseObstacles<2>(const Reader&, const Value&, const std::string&);
template std::vector<Obstacle<3>> parseObstacles<3>(const Reader&, const Value&, const std::string&);
template void checkScene<2>(const Reader&, const Model<2>&, const Scenario<2>&, const Value&,
                            const Value&, const std::optional<Value>&);
template void checkScene<3>(const Reader&, const Model<3>&, const Scenario<3>&, const Value&,
                            const Value&, const std::optional<Value>&);

}  // namespace impnav::scenario_io
