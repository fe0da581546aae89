// A scenario of an arm from a file: `robot: {model: panda | ur5e}` (the bundled robots/<name>.urdf)
// or `robot: {file: PATH, tool: LINK}`, with `home`, `gravity`, `payload`, `joint_stops`; the
// start (joints or a tool point solved by numerical IK), the target (with an optional
// orientation), obstacles of every shape (scenario_scene.cpp), the whole-arm repulsion, the chain impedance controller's keys, the simulation and the
// success criteria (docs/scenario-format.md, docs/arms-from-files.md).
#include <filesystem>
#include <memory>

#include <Eigen/Geometry>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_inverse_kinematics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "scenario_parts.hpp"

namespace impnav::scenario_io {
namespace {

namespace fs = std::filesystem;

constexpr double kUnitTolerance = 1e-3;  // |‖quaternion‖ − 1| accepted (then normalised)
constexpr double kMaxPayload = 1e3;      // [kg]
constexpr int kTargetChecks = 200;       // positions of a moving target checked for reach

ChainVec chainVector(const Reader& r, const Value& v, int n, const std::string& robot,
                     std::string_view what, Domain d = Domain::any) {
  const std::vector<double> xs = r.numbers(v, static_cast<std::size_t>(n), robot, what, d);
  ChainVec out(n);
  for (int i = 0; i < n; ++i) out[i] = xs[static_cast<std::size_t>(i)];
  return out;
}

// A posture of n joints within the chain's limits, else a failure naming the joint.
ChainVec posture(const Reader& r, const Value& v, const Chain& chain, const std::string& robot) {
  const ChainVec q = chainVector(r, v, chain.dof, robot, "joint positions (rad)");
  for (int i = 0; i < chain.dof; ++i) {
    const ChainJoint& j = chain.joints[i];
    if (!(q[i] >= j.q_min && q[i] <= j.q_max))
      r.fail(v, fmt::format("q{} = {:g} rad is outside the limits of joint '{}' [{:g}, {:g}]",
                            i + 1, q[i], j.name, j.q_min, j.q_max));
  }
  return q;
}

std::string jointKeysText(std::string_view key) {
  return fmt::format("{} is only for the thesis arms (elbow3, planar2): an arm from a file takes "
                     "its links, limits and friction from the file",
                     key);
}

struct LoadedArm {
  std::shared_ptr<const Chain> chain;
  std::string name, file;
};

LoadedArm loadArm(const Reader& r, const Map& robot, const std::string& origin) {
  for (std::string_view key : {"base_height", "links", "friction", "joint_limits", "torque_limits"})
    if (auto v = robot.get(key)) r.fail(*v, jointKeysText(key));
  ChainOptions options;
  if (auto v = robot.get("tool")) {
    options.tool = r.text(*v);
    if (options.tool.empty()) r.fail(*v, "expected the name of a link, got an empty text");
  }
  if (auto v = robot.get("gravity")) options.gravity = vector<3>(r, *v, "an arm from a file", "numbers (m/s^2)");

  LoadedArm arm;
  Chain chain;
  if (auto v = robot.get("file")) {
    const std::string given = r.text(*v);
    if (given.empty()) r.fail(*v, "expected the path of a URDF or MJCF file, got an empty text");
    fs::path file(given);
    if (file.is_relative()) file = fs::path(origin).parent_path() / file;
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (!fs::exists(st))
      r.fail(*v, fmt::format("{}: no such file (a relative path is relative to the scenario file)",
                             file.string()));
    if (!fs::is_regular_file(st)) r.fail(*v, fmt::format("{}: not a regular file", file.string()));
    try {
      chain = loadChainFile(file, options);
    } catch (const Error& e) {
      r.fail(*v, e.what());
    }
    arm.name = file.stem().string();
    arm.file = file.string();
  } else {
    const Value model = *robot.get("model");
    const std::string name = r.text(model);
    try {
      arm.file = bundledArmFile(name).string();
      chain = loadBundledArm(name, options);
    } catch (const Error& e) {
      r.fail(options.tool.empty() ? model : *robot.get("tool"), e.what());
    }
    arm.name = name;
  }
  if (auto v = robot.get("payload")) {
    const double mass = r.number(*v, Domain::nonnegative);
    if (mass > kMaxPayload)
      r.fail(*v, fmt::format("must be at most {:g} kg, got {:g}", kMaxPayload, mass));
    if (mass > 0.0) addPointMassToLastBody(chain, mass, chain.tool_origin);
  }
  arm.chain = std::make_shared<const Chain>(std::move(chain));
  return arm;
}

// The keys of `controller.repulsion` and `controller.navigation` for an arm from a file: the
// thesis arms' and the whole-arm options (parseChainOptions).
const std::vector<std::string_view> kChainRepulsionKeys = {"gain", "range", "damping", "coupling"};
const std::vector<std::string_view> kChainNavigationKeys = {
    "gain", "trap_speed", "trap_time", "stall", "held_links", "link_attraction"};

// The whole-arm options the thesis arms do not have, all off by default (docs/scenario-format.md,
// "Arms from files"; docs/whole-arm.md, docs/trap-escape.md):
//   controller.joint_stops: true | false       the controller's model has the plant's joint
//                                              stops (ChainScenario::stop_model)
//   controller.repulsion.coupling: summed | stacked            (ArmRepulsionParams::coupling)
//   controller.navigation.stall: speed | progress   (ArmNavigationParams::stall_by_progress)
//   controller.navigation.held_links: closest | every  (ArmNavigationParams::every_held_link)
//   controller.navigation.link_attraction: true | false  (ArmNavigationParams::link_attraction)
void parseChainOptions(const Reader& r, const Map& c, ChainScenario& s) {
  if (auto v = c.get("joint_stops")) {
    s.stop_model = r.boolean(*v);
    if (s.stop_model && !s.joint_stops)
      r.fail(*v, "needs robot.joint_stops: true (the controller models the plant's joint stops; "
                 "with robot.joint_stops: false the plant has none)");
  }
  if (auto v = c.get("repulsion")) {
    const Map m(r, *v, kChainRepulsionKeys);
    if (auto x = m.get("coupling"))
      s.repulsion.coupling = r.choice(*x, {"summed", "stacked"}) == "stacked"
                                 ? PairCoupling::stacked
                                 : PairCoupling::summed;
  }
  if (auto v = c.get("navigation")) {
    const Map m(r, *v, kChainNavigationKeys);
    if (auto x = m.get("stall"))
      s.navigation_stall_by_progress = r.choice(*x, {"speed", "progress"}) == "progress";
    if (auto x = m.get("held_links"))
      s.navigation_every_held_link = r.choice(*x, {"closest", "every"}) == "every";
    if (auto x = m.get("link_attraction")) s.navigation_link_attraction = r.boolean(*x);
  }
}

// `controller` of an arm from a file: the chain impedance's keys.
void parseChainController(const Reader& r, const Map& c, const Chain& chain,
                          const std::string& robot, ChainScenario& s) {
  ChainImpedanceParams& p = s.controller;
  if (auto v = c.get("singularity"))
    r.fail(*v, "not available for arms from files yet (the chain impedance controller has "
               "stiffness, damping, joint_limit_damping, nullspace, orientation, compensation, "
               "saturation, repulsion, self_collision, navigation, joint_stops, "
               "joint_limit_repulsion)");
  // Cartesian Rescaling (the thesis' key): the whole 3-D or 6-D command, its null space and the
  // repulsion scaled together within the joints' effort limits.
  if (auto v = c.get("saturation"))
    p.saturation = r.choice(*v, {"none", "rescale"}) == "rescale" ? Saturation::rescale
                                                                   : Saturation::none;
  // Whole-arm repulsion: the thesis' keys and meanings, on every link's collision shapes.
  const bool shapes = !chain.shapes.empty();
  auto noShapes = [&](const Value& v) {
    r.fail(v, fmt::format("needs the arm's collision geometry (<collision> spheres, boxes, "
                          "cylinders in its file); {} has none",
                          robot));
  };
  if (auto v = c.get("repulsion")) {
    const Map m(r, *v, kChainRepulsionKeys);
    RepulsionParams& law = s.repulsion.obstacles;
    law.enabled = true;
    law.gain = r.number(m.require("gain", "a number >= 0 (Ko)"), Domain::nonnegative);
    law.range = r.number(m.require("range", "a number > 0 (R, m)"), Domain::positive);
    law.damping = 0.0;
    if (auto x = m.get("damping")) law.damping = r.number(*x, Domain::nonnegative);
    if (!shapes) noShapes(*v);
  }
  // Trap escape (control/arm_navigation.hpp): the thesis arms' keys; it acts inside the range of
  // the obstacle repulsion, so it needs it.
  if (auto v = c.get("navigation")) {
    s.navigation = parseNavigation(r, Map(r, *v, kChainNavigationKeys));
    if (!shapes) noShapes(*v);
    if (!c.get("repulsion"))
      r.fail(*v, "needs controller.repulsion: a trap is an equilibrium inside an obstacle's "
                 "range of repulsion");
  }
  RepulsionParams& self = s.repulsion.self;
  if (auto v = c.get("self_collision")) {
    if (v->node.IsMap()) {
      const Map m(r, *v, {"gain", "range", "damping"});
      self.enabled = true;
      if (auto x = m.get("gain")) self.gain = r.number(*x, Domain::nonnegative);
      if (auto x = m.get("range")) self.range = r.number(*x, Domain::positive);
      if (auto x = m.get("damping")) self.damping = r.number(*x, Domain::nonnegative);
    } else if (v->node.IsScalar() && (v->node.Scalar() == "true" || v->node.Scalar() == "false")) {
      self.enabled = r.boolean(*v);
    } else {
      r.fail(*v, fmt::format("expected true, false or {{gain, range, damping}}, got {}",
                             describe(v->node)));
    }
    if (self.enabled && !shapes) noShapes(*v);
  }
  // Joint-limit repulsion (control/joint_limit_repulsion.hpp): true | false | {gain, range,
  // damping} (Kq [1/(rad s^2)], Rq [rad], Bq [1/s]; a key left out keeps its default).
  RepulsionParams& joints = s.joint_limit_repulsion;
  if (auto v = c.get("joint_limit_repulsion")) {
    if (v->node.IsMap()) {
      const Map m(r, *v, {"gain", "range", "damping"});
      joints.enabled = true;
      if (auto x = m.get("gain")) joints.gain = r.number(*x, Domain::nonnegative);
      if (auto x = m.get("range")) joints.range = r.number(*x, Domain::positive);
      if (auto x = m.get("damping")) joints.damping = r.number(*x, Domain::nonnegative);
    } else if (v->node.IsScalar() && (v->node.Scalar() == "true" || v->node.Scalar() == "false")) {
      joints.enabled = r.boolean(*v);
    } else {
      r.fail(*v, fmt::format("expected true, false or {{gain, range, damping}}, got {}",
                             describe(v->node)));
    }
  }
  if (auto v = c.get("type"))
    if (r.choice(*v, {"impedance", "joint_pd"}) != "impedance")
      r.fail(*v, "an arm from a file has the impedance controller only (type: impedance)");
  if (auto v = c.get("stiffness")) p.stiffness = r.number(*v, Domain::positive);
  if (auto v = c.get("damping")) p.damping = r.number(*v, Domain::nonnegative);
  if (auto v = c.get("joint_limit_damping")) p.joint_limit_damping = r.number(*v, Domain::nonnegative);
  if (auto v = c.get("nullspace")) {
    const Map m(r, *v, {"posture", "stiffness", "damping"});
    if (auto x = m.get("damping")) p.nullspace_damping = r.number(*x, Domain::nonnegative);
    const auto posture_v = m.get("posture");
    const auto stiffness_v = m.get("stiffness");
    if (posture_v) p.posture = posture(r, *posture_v, chain, robot);
    if (stiffness_v) p.nullspace_stiffness = r.number(*stiffness_v, Domain::positive);
    if (posture_v && !stiffness_v)
      r.failAt(*v, "stiffness", "missing; a posture needs the stiffness that pulls toward it (a "
                                "number > 0, 1/s^2)");
    if (stiffness_v && !posture_v)
      r.failAt(*v, "posture", fmt::format("missing; the stiffness pulls toward a posture ({} "
                                          "joint positions, rad)", chain.dof));
  }
  if (auto v = c.get("orientation")) {
    const Map m(r, *v, {"stiffness", "damping"});
    s.orientation_gains.given = true;
    if (auto x = m.get("stiffness")) s.orientation_gains.stiffness = r.number(*x, Domain::positive);
    if (auto x = m.get("damping")) s.orientation_gains.damping = r.number(*x, Domain::nonnegative);
    p.orientation = {s.orientation_gains.stiffness, s.orientation_gains.damping};
  }
  if (auto v = c.get("compensation")) {
    const Map m(r, *v, {"inertia", "coriolis", "gravity", "friction"});
    for (std::string_view key : {"inertia", "friction"})
      if (auto x = m.get(key))
        r.fail(*x, "not available for arms from files yet (the chain controller compensates "
                   "with the exact model; coriolis and gravity may be switched off)");
    if (auto x = m.get("coriolis")) p.coriolis = r.boolean(*x);
    if (auto x = m.get("gravity")) p.gravity = r.boolean(*x);
  }
  parseChainOptions(r, c, s);
}

std::string pointIn(const Vec3& x) { return pointText<3>(x); }

// The IK seed: robot.home, else the middle of the joint ranges.
ChainVec seedOf(const ChainScenario& s) {
  return s.home.size() == s.dof() ? s.home : chainMidRange(*s.chain);
}

// Solves the tool point x by IK from `seed`, or fails at `where` saying how near it came.
ChainVec solveOrFail(const Reader& r, const Value& where, const ChainScenario& s, const Vec3& x,
                     const ChainVec& seed, std::string_view what) {
  const ChainIkResult ik = chainInverseKinematics(*s.chain, x, seed);
  if (!ik.converged)
    r.fail(where, fmt::format("{} {} m cannot be reached by {} within its joint limits: the "
                              "nearest tool point found is {:.3g} m away ({} starts from {})",
                              what, pointIn(x), s.robot, ik.error, ik.starts,
                              s.home.size() == s.dof() ? "robot.home" : "the middle of the joint ranges"));
  return ik.q;
}

void parseChainStart(const Reader& r, const Value& v, ChainScenario& s) {
  const Chain& chain = *s.chain;
  if (v.node.IsSequence()) {
    s.start_x = vector<3>(r, v, s.robot, "numbers (the tool point, m)");
    s.start_q = solveOrFail(r, v, s, s.start_x, seedOf(s), "the start point");
  } else {
    if (!v.node.IsMap())
      r.fail(v, fmt::format("expected the tool point (a list of 3 numbers) or {{joints: [...]}} "
                            "({} joint positions), got {}", chain.dof, describe(v.node)));
    const Map start(r, v, {"joints"});
    const Value joints = start.require("joints", fmt::format("{} joint positions in rad", chain.dof));
    s.start_q = posture(r, joints, chain, s.robot);
  }
  ChainData d = makeChainData(chain);
  chainKinematics(chain, d, s.start_q);
  s.start_x = d.tool_p;
}

// An obstacle as messages name it: a sphere with its centre and radius (as for the thesis arms),
// another shape by its kind.
std::string obstacleText(const ChainObstacle& o) {
  if (const auto* sp = std::get_if<geometry::Sphere>(&o.shape.shape))
    return fmt::format("{} (center {}, radius {:g})", o.label, pointIn(sp->center), sp->radius);
  return fmt::format("{} (a {}{})", o.label, geometry::shapeName(o.kind()),
                     o.moving() ? ", at t = 0" : "");
}

// x lies inside or on the obstacle at time t.
bool insideObstacle(const ChainObstacle& o, const Vec3& x, double t) {
  if (const auto* sp = std::get_if<geometry::Sphere>(&o.shape.shape); sp && !o.moving())
    return contains(Obstacle<3>{sp->center, sp->radius}, x);
  return geometry::signedDistance(geometry::Sphere{x, 0.0}, geometry::shapeAt(o.shape, t)).distance <= 0.0;
}

// At the start posture no link shape touches an obstacle, and (self-collision on) no self pair
// touches: either would start inside the repulsion's saturated core.
void checkStartPosture(const Reader& r, const ChainScenario& s, const Value& start) {
  if (!s.hasShapes()) return;
  const Chain& chain = *s.chain;
  ChainData kin = makeChainData(chain);
  chainKinematics(chain, kin, s.start_q);
  std::vector<geometry::LinkShape> link_shapes;
  for (const ChainShape& c : chain.shapes) link_shapes.push_back(linkShapeOf(c));
  std::vector<geometry::Shape> posed(link_shapes.size());
  poseChainShapes(chain, kin, link_shapes, posed);
  for (const ChainObstacle& o : s.obstacles) {
    const geometry::Shape ob = geometry::shapeAt(o.shape, 0.0);
    for (std::size_t i = 0; i < posed.size(); ++i) {
      const double d = geometry::signedDistance(posed[i], ob).distance;
      if (d <= 0.0)
        r.fail(start, fmt::format("at the start posture the arm's link '{}' touches or penetrates "
                                  "{} (by {:.3g} m)",
                                  chain.shapes[i].link, obstacleText(o), -d));
    }
  }
  if (!s.repulsion.self.enabled) return;
  std::vector<ChainVec> reference;
  if (s.home.size() == s.dof()) reference.push_back(s.home);
  const ArmRepulsionModel model = makeArmRepulsionModel(chain, 0, reference, selfPairNear(s));
  for (const ShapePair& p : model.self_pairs) {
    const auto ia = static_cast<std::size_t>(p.a), ib = static_cast<std::size_t>(p.b);
    const double d = geometry::signedDistance(posed[ia], posed[ib]).distance;
    if (d <= 0.0)
      r.fail(start, fmt::format("at the start posture the arm's links '{}' and '{}' touch or "
                                "penetrate each other (by {:.3g} m); start elsewhere or set "
                                "controller.self_collision: false",
                                chain.shapes[ia].link, chain.shapes[ib].link, -d));
  }
}

// The start outside every obstacle (tool point and, with collision geometry, every link; no
// self-penetration); every position the target takes reachable and outside every obstacle at
// rest (a moving one passes).
void checkChainScene(const Reader& r, const ChainScenario& s, const Value& start,
                     const Value& position, const std::optional<Value>& motion) {
  for (const ChainObstacle& o : s.obstacles)
    if (insideObstacle(o, s.start_x, 0.0))
      r.fail(start, fmt::format("the start point {} m is inside (or on) {}", pointIn(s.start_x),
                                obstacleText(o)));
  checkStartPosture(r, s, start);
  const bool moving = s.target.motion != TargetMotion::fixed;
  double horizon = s.duration;
  if (s.target.motion == TargetMotion::circle && s.target.omega != 0.0)
    horizon = std::min(horizon, 2.0 * kPi / std::abs(s.target.omega));
  const int n = moving ? kTargetChecks : 0;
  ChainVec seed = s.start_q;  // warm start along the path
  for (int k = 0; k <= n; ++k) {
    const double t = n > 0 ? horizon * k / n : 0.0;
    const Vec3 x = s.target.positionAt(t);
    const Value& where = moving ? *motion : position;
    if (!x.allFinite()) r.fail(where, fmt::format("the target's position at t = {:.4g} s is not finite", t));
    const std::string what =
        moving ? fmt::format("the moving target at t = {:.4g} s,", t) : std::string("the target");
    seed = solveOrFail(r, where, s, x, seed, what);
    for (const ChainObstacle& o : s.obstacles) {
      if (o.moving()) continue;
      if (insideObstacle(o, x, 0.0))
        r.fail(where, fmt::format("the target{} {} m is inside (or on) {}",
                                  moving ? fmt::format(" at t = {:.4g} s", t) : "", pointIn(x),
                                  obstacleText(o)));
    }
  }
}

}  // namespace

// An orientation (`target.orientation`, an obstacle's `orientation`): {quaternion: [w, x, y, z]} or {rpy: [r, p, y]} (fixed axes x-y-z, rad).
Eigen::Quaterniond parseOrientation(const Reader& r, const Value& v) {
  const Map m(r, v, {"quaternion", "rpy"});
  const auto quat = m.get("quaternion");
  const auto rpy = m.get("rpy");
  if (quat && rpy) r.fail(*rpy, "give either quaternion or rpy, not both");
  if (quat) {
    const Vec<4> w = vector<4>(r, *quat, "an orientation", "numbers [w, x, y, z]");
    const double norm = w.norm();
    if (std::abs(norm - 1.0) > kUnitTolerance)
      r.fail(*quat, fmt::format("not a unit quaternion: its norm is {:g} (must be 1 within {:g})",
                                norm, kUnitTolerance));
    return Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized();
  }
  if (rpy) {
    const Vec3 a = vector<3>(r, *rpy, "an orientation", "numbers [roll, pitch, yaw] (rad)");
    if (a.cwiseAbs().maxCoeff() > 100.0)
      r.fail(*rpy, "angles beyond ±100 rad are not supported");
    const Mat3 R = (Eigen::AngleAxisd(a[2], Vec3::UnitZ()) * Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
                    Eigen::AngleAxisd(a[0], Vec3::UnitX()))
                       .toRotationMatrix();
    return Eigen::Quaterniond(R).normalized();
  }
  r.fail(v, "expected {quaternion: [w, x, y, z]} or {rpy: [roll, pitch, yaw]}");
}

ChainScenario buildChainScenario(const Reader& r, const Map& top, const Map& robot,
                                 const std::string& origin) {
  ChainScenario s;
  s.source = origin;
  parseNaming(r, top, origin, s.name, s.description);

  LoadedArm arm = loadArm(r, robot, origin);
  s.chain = arm.chain;
  s.robot = arm.name;
  s.robot_file = arm.file;
  const Chain& chain = *s.chain;
  if (auto v = robot.get("joint_stops")) s.joint_stops = r.boolean(*v);
  if (auto v = robot.get("home")) s.home = posture(r, *v, chain, s.robot);

  if (auto v = top.get("obstacles")) s.obstacles = parseShapeObstacles(r, *v, s.robot);
  s.repulsion.self.enabled = s.hasShapes();  // self-collision: on by default with collision shapes
  std::optional<Value> gains;  // controller.orientation
  if (auto v = top.get("controller")) {
    const Map c(r, *v, {"type", "stiffness", "damping", "repulsion", "joint_limit_damping",
                        "saturation", "navigation", "compensation", "singularity", "nullspace",
                        "orientation", "self_collision", "joint_stops",
                        "joint_limit_repulsion"});
    parseChainController(r, c, chain, s.robot, s);
    gains = c.get("orientation");
  }
  parseSimulation(r, top, s.dt, s.duration, s.integrator, s.record_every);
  parseSuccess(r, top, s.tolerance, &s.rotation_tolerance);

  const Value start = top.require("start", fmt::format("the tool point (a list of 3 numbers) or "
                                                       "{{joints: [...]}} ({} joint positions)",
                                                       chain.dof));
  parseChainStart(r, start, s);
  const Value target = top.require("target", "the target point (a list of 3 numbers) or "
                                             "{position, motion, orientation}");
  std::optional<Value> orientation;
  const auto [position, motion] = parseTarget<3>(r, target, s.robot, s.target, &orientation);
  if (orientation) s.target_orientation = parseOrientation(r, *orientation);
  if (orientation && chain.dof < 6)
    r.fail(*orientation, fmt::format("needs an arm of at least 6 joints to hold a pose (the tool's "
                                     "position and orientation); {} has {}",
                                     s.robot, chain.dof));
  if (gains && !s.target_orientation)
    r.fail(*gains, "needs target.orientation (these gains act on the tool's orientation error)");
  checkChainScene(r, s, start, position, motion);
  return s;
}

}  // namespace impnav::scenario_io
