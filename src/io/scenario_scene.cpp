// The scene of a scenario: `start`, `target`, `obstacles`, and the check that the whole can start.
#include "scenario_parts.hpp"

#include "impnav/geometry/shapes.hpp"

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

namespace {

// Every key an obstacle may have (arms from files); a thesis arm's sphere uses center, radius.
const std::vector<std::string_view> kObstacleKeys = {"shape",  "center", "radius", "size",
                                                      "orientation", "from", "to", "axis",
                                                      "height", "point", "normal", "velocity"};

constexpr double kMaxObstacleSpeed = 100.0;  // m/s
constexpr double kMinLength = 1e-9;           // m: a size, a height, an axis below this is zero

std::string obstacleListText(const Value& v) {
  return fmt::format("expected a list of obstacles ({{center, radius}} or {{shape: ..., ...}}), "
                     "got {}", describe(v.node));
}

void checkObstacleCount(const Reader& r, const Value& v) {
  if (!v.node.IsSequence()) r.fail(v, obstacleListText(v));
  if (v.node.size() > kMaxObstacles)
    r.fail(v, fmt::format("{} obstacles; at most {} are supported", v.node.size(), kMaxObstacles));
}

// A point of the scene: 3 finite numbers within ±kMaxObstacleExtent.
Vec3 scenePoint(const Reader& r, const Value& v, const std::string& robot) {
  const Vec3 x = vector<3>(r, v, robot, "numbers (m)");
  if (x.cwiseAbs().maxCoeff() > kMaxObstacleExtent)
    r.fail(v, fmt::format("coordinates beyond ±{:g} m are not supported (the arms reach about a "
                          "metre), got {}",
                          kMaxObstacleExtent, pointText<3>(x)));
  return x;
}

// A length > 0 and at most kMaxObstacleExtent [m].
double sceneLength(const Reader& r, const Value& v) {
  const double x = r.number(v, Domain::positive);
  if (x < kMinLength) r.fail(v, fmt::format("must be at least {:g} m, got {:g}", kMinLength, x));
  if (x > kMaxObstacleExtent)
    r.fail(v, fmt::format("must be at most {:g} m, got {:g}", kMaxObstacleExtent, x));
  return x;
}

// A direction (a cylinder's axis, a plane's normal): non-zero, returned as a unit vector.
Vec3 sceneDirection(const Reader& r, const Value& v, const std::string& robot,
                    std::string_view what) {
  const Vec3 d = vector<3>(r, v, robot, "numbers");
  const double n = d.norm();
  if (!(n > kMinLength) || !std::isfinite(n))
    r.fail(v, fmt::format("the {} must not be zero, got {}", what, pointText<3>(d)));
  return d / n;
}

// The keys a shape has (besides shape and velocity), for "not a key of a box" messages.
std::vector<std::string_view> shapeKeys(std::string_view shape) {
  if (shape == "sphere") return {"center", "radius"};
  if (shape == "box") return {"center", "size", "orientation"};
  if (shape == "capsule") return {"from", "to", "radius"};
  if (shape == "cylinder") return {"center", "axis", "height", "radius"};
  return {"point", "normal"};
}

std::string keysText(const std::vector<std::string_view>& keys) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i)
    out += fmt::format("{}{}", i == 0 ? "" : (i + 1 == keys.size() ? " and " : ", "), keys[i]);
  return out;
}

}  // namespace

template <int N>
std::vector<Obstacle<N>> parseObstacles(const Reader& r, const Value& v, const std::string& robot) {
  if (!v.node.IsSequence())
    r.fail(v, fmt::format("expected a list of {{center, radius}}, got {}", describe(v.node)));
  if (v.node.size() > kMaxObstacles)
    r.fail(v, fmt::format("{} obstacles; at most {} are supported", v.node.size(), kMaxObstacles));
  std::vector<Obstacle<N>> out;
  for (const Value& item : r.items(v)) {
    const Map o(r, item, kObstacleKeys);
    // The thesis arms sense spheres at rest (thesis 4.2): other shapes are for arms from files.
    if (auto x = o.get("shape")) {
      const std::string shape =
          r.choice(*x, {"sphere", "box", "capsule", "cylinder", "plane"});
      if (shape != "sphere")
        r.fail(*x, fmt::format("{} takes sphere obstacles only ({{center, radius}}); a {} is for "
                               "arms from files (robot: {{model: panda | ur5e}} or {{file: ...}})",
                               robot, shape));
    }
    for (std::string_view key : kObstacleKeys) {
      if (key == "shape" || key == "center" || key == "radius") continue;
      if (auto x = o.get(key))
        r.fail(*x, fmt::format("{} takes spheres at rest {{center, radius}} only; {} is for "
                               "arms from files (robot: {{model: panda | ur5e}} or {{file: ...}})",
                               robot, key == "velocity" ? "a moving obstacle" : "this key"));
    }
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

std::vector<ChainObstacle> parseShapeObstacles(const Reader& r, const Value& v,
                                               const std::string& robot) {
  checkObstacleCount(r, v);
  std::vector<ChainObstacle> out;
  int index = 0;
  for (const Value& item : r.items(v)) {
    const Map o(r, item, kObstacleKeys);
    std::string shape = "sphere";
    if (auto x = o.get("shape")) shape = r.choice(*x, {"sphere", "box", "capsule", "cylinder", "plane"});
    const std::vector<std::string_view> own = shapeKeys(shape);
    for (const std::string& key : o.keys()) {
      if (key == "shape" || key == "velocity") continue;
      if (std::find(own.begin(), own.end(), key) == own.end())
        r.fail(*o.get(key), fmt::format("not a key of a {} (a {} has {})", shape, shape,
                                        keysText(own)));
    }
    geometry::Shape s;
    if (shape == "sphere") {
      geometry::Sphere g;
      g.center = scenePoint(r, o.require("center", "a list of 3 numbers (m)"), robot);
      g.radius = sceneLength(r, o.require("radius", "a number > 0 (m)"));
      s = g;
    } else if (shape == "box") {
      geometry::Box g;
      g.center = scenePoint(r, o.require("center", "a list of 3 numbers (m)"), robot);
      const Value size = o.require("size", "3 full edge lengths > 0 (m)");
      g.size = vector<3>(r, size, robot, "edge lengths (m)");
      if (!(g.size.minCoeff() >= kMinLength))
        r.fail(size, fmt::format("every edge length must be > 0 (at least {:g} m), got {}",
                                 kMinLength, pointText<3>(g.size)));
      if (g.size.maxCoeff() > kMaxObstacleExtent)
        r.fail(size, fmt::format("edges beyond {:g} m are not supported, got {}",
                                 kMaxObstacleExtent, pointText<3>(g.size)));
      if (auto x = o.get("orientation")) g.rotation = parseOrientation(r, *x).toRotationMatrix();
      s = g;
    } else if (shape == "capsule") {
      geometry::Capsule g;
      g.a = scenePoint(r, o.require("from", "a list of 3 numbers (m): one end of the axis"), robot);
      const Value to = o.require("to", "a list of 3 numbers (m): the other end of the axis");
      g.b = scenePoint(r, to, robot);
      if (!((g.b - g.a).norm() >= kMinLength))
        r.fail(to, fmt::format("must differ from `from` {} (a zero-length capsule is a sphere: "
                               "write shape: sphere)",
                               pointText<3>(g.a)));
      g.radius = sceneLength(r, o.require("radius", "a number > 0 (m)"));
      s = g;
    } else if (shape == "cylinder") {
      geometry::Cylinder g;
      g.center = scenePoint(r, o.require("center", "a list of 3 numbers (m)"), robot);
      g.axis = sceneDirection(r, o.require("axis", "a list of 3 numbers, not all zero"), robot,
                              "axis");
      g.height = sceneLength(r, o.require("height", "a number > 0 (m): the full length"));
      g.radius = sceneLength(r, o.require("radius", "a number > 0 (m)"));
      s = g;
    } else {
      geometry::HalfSpace g;
      g.point = scenePoint(r, o.require("point", "a list of 3 numbers (m): a point of the plane"),
                           robot);
      g.normal = sceneDirection(
          r, o.require("normal", "a list of 3 numbers, not all zero (toward free space)"), robot,
          "normal");
      s = g;
    }
    Vec3 velocity = Vec3::Zero();
    if (auto x = o.get("velocity")) {
      velocity = vector<3>(r, *x, robot, "numbers (m/s)");
      if (!(velocity.norm() <= kMaxObstacleSpeed))
        r.fail(*x, fmt::format("speeds beyond {:g} m/s are not supported, got {:g} m/s",
                               kMaxObstacleSpeed, velocity.norm()));
    }
    try {
      geometry::validate(s, item.path);  // the checks above cover it; a last guard
    } catch (const Error& e) {
      r.fail(item, e.what());
    }
    out.push_back(chainObstacle(s, index++, velocity));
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
