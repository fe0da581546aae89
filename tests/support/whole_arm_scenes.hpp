// Seeded closed-loop scenes for whole-arm avoidance on the bundled Panda (tests/control/
// arm_repulsion_closed_loop_test.cpp and the rates program tests/tools/whole_arm_rates.cpp):
// scenes where the tool's straight path is free but a link's is not. Free of GoogleTest.
//
// Each scene is made in three steps from its seed:
//   1. a start posture (Franka's ready pose, each joint moved by up to ±0.15 rad) and a target
//      for the tool, the family's motion with random amounts;
//   2. the baseline: the chain impedance controller alone (no obstacle) drives the arm there;
//   3. one obstacle is put into the sweep of the family's link along the baseline, so that the
//      baseline collides by construction (its FCL clearance < 0), while the tool's straight
//      segment start → target stays clear of it by more than `kToolMargin` (static obstacles),
//      and the start posture is clear by more than `kStartMargin`. A seed whose draw breaks a condition is redrawn
//      (up to 50 times; the scene then says `valid = false`).
//
//   bar     the tool moves out, sideways and down (0.15–0.25, ±0.2–0.3, −0.1–−0.2 m); a bar (capsule, radius 2–3 cm, 16–28 cm long) across
//           the forearm's (panda_link5) sweep where it has gone 70 % of its way, perpendicular to the sweep and to
//           the forearm
//   shelf   the tool moves up and in (the wrist rises); a horizontal shelf (box, 2 cm thick) whose
//           underside is 3–6 cm below the highest point the elbow and wrist bodies reach
//           (panda_link4 .. panda_link6)
//   table   the tool reaches forward and down; a table (box, 5 cm thick) whose top is 3–6 cm
//           above the lowest point the elbow, forearm and wrist reach (panda_link4 .. panda_link6),
//           reaching under that point from the side away from the tool's path (near edge 4 cm
//           short of it; the hand points down, so a table under the tool would block the tool)
//   crossing  the tool moves sideways; a sphere (radius 4–6 cm) moving at 0.15–0.3 m/s crosses the
//           path, timed to be where a link (any but the hand) is when it has gone half its way
//
// Unavoidable scenes. Part of an arm cannot be moved by any joint: a point of a link shape's core
// (its segment, centre, or the core of its largest inscribed capsule) that lies on the axis of
// every revolute joint moving that link stays where it is at every posture, and so does the ball
// of the shape's radius around it (armFixedCore). On the Panda these are the base (link0), link1
// (its capsule is on joint 1's axis) and a ball of 9 cm around the shoulder (link2's capsule is
// centred where the axes of joints 1 and 2 cross). An obstacle whose path over the run comes
// within its radius of that ball cannot be avoided by any controller: the scene records how deep
// (`fixed_core_clearance` < 0) and the rates program counts such scenes apart.
//
// The closed loop: semi-implicit Euler at dt = 1 ms, plant = the controller's model
// (chainAccelerationFromTerms), torque = chainImpedanceTorque + armRepulsionTorque clipped to
// the effort limits; the FCL checker (fcl_arm_checker.hpp) on every 5th step (200 Hz).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/fcl_arm_checker.hpp"

namespace impnav::testsupport {

enum class ArmSceneFamily { bar, shelf, table, crossing };

inline const char* toString(ArmSceneFamily f) {
  switch (f) {
    case ArmSceneFamily::bar: return "bar";
    case ArmSceneFamily::shelf: return "shelf";
    case ArmSceneFamily::table: return "table";
    case ArmSceneFamily::crossing: return "crossing";
  }
  return "?";
}

inline constexpr double kToolMargin = 0.08;   // tool segment ↔ obstacle [m] (the hand reaches 4.7 cm past the tool point)
inline constexpr double kStartMargin = 0.02;  // start posture ↔ obstacle [m]
inline constexpr double kSceneDuration = 6.0; // [s]
inline constexpr double kLoopDt = 1e-3;       // [s]
inline constexpr int kCheckEvery = 5;         // FCL on every 5th step

// A part of the arm no joint can move: the capsule a–b of `radius` (a = b: a ball) is inside
// shape `shape` at every posture.
struct FixedCore {
  int shape = -1;          // Chain::shapes index
  Vec3 a = Vec3::Zero();   // base frame [m]
  Vec3 b = Vec3::Zero();
  double radius = 0.0;     // [m]
};

// The arm's fixed core (see the header comment): for each shape, its core segment (a sphere's
// centre; a cylinder's largest inscribed capsule, radius min(r, h/2); a box's inscribed ball at
// its centre), cut down to the part lying on the axis of every joint from the first to the
// shape's body (at q = 0, which is enough: a point on all those axes at one posture is on them
// at every posture, each joint turning the later axes about itself). A prismatic joint moves
// everything after it: no core there.
inline std::vector<FixedCore> armFixedCore(const Chain& arm) {
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, ChainVec::Zero(arm.dof));
  std::vector<FixedCore> out;
  for (std::size_t i = 0; i < arm.shapes.size(); ++i) {
    const geometry::Shape s =
        geometry::posed(linkShapeOf(arm.shapes[i]), bodyPose(kin, arm.shapes[i].body));
    FixedCore c;
    c.shape = static_cast<int>(i);
    if (const auto* sp = std::get_if<geometry::Sphere>(&s)) {
      c.a = c.b = sp->center;
      c.radius = sp->radius;
    } else if (const auto* cp = std::get_if<geometry::Capsule>(&s)) {
      c.a = cp->a;
      c.b = cp->b;
      c.radius = cp->radius;
    } else if (const auto* cy = std::get_if<geometry::Cylinder>(&s)) {
      c.radius = std::min(cy->radius, 0.5 * cy->height);
      c.a = cy->center - (0.5 * cy->height - c.radius) * cy->axis;
      c.b = cy->center + (0.5 * cy->height - c.radius) * cy->axis;
    } else if (const auto* bx = std::get_if<geometry::Box>(&s)) {
      c.a = c.b = bx->center;
      c.radius = 0.5 * bx->size.minCoeff();
    }
    bool fixed = true;
    for (int j = 0; j <= arm.shapes[i].body && fixed; ++j) {
      if (arm.joints[static_cast<std::size_t>(j)].type == ChainJointType::prismatic) {
        fixed = false;
        break;
      }
      const Vec3 p = kin.p[static_cast<std::size_t>(j)], u = kin.axis[static_cast<std::size_t>(j)];
      auto off = [&](const Vec3& x) {
        const Vec3 d = x - p;
        return (d - d.dot(u) * u).norm();
      };
      constexpr double kOnAxis = 1e-9;  // [m]
      if (off(c.a) < kOnAxis && off(c.b) < kOnAxis) continue;  // on this axis already
      // else at most one point of the segment is on the axis: the segment's closest point to it
      double s_seg = 0.0, t_line = 0.0;
      constexpr double kLine = 1e3;  // [m], the axis as a long segment
      geometry::closestSegmentSegment(c.a, c.b, p - kLine * u, p + kLine * u, s_seg, t_line);
      const Vec3 x = c.a + s_seg * (c.b - c.a);
      if (off(x) > kOnAxis) {
        fixed = false;
        break;
      }
      c.a = c.b = x;
    }
    if (fixed) out.push_back(c);
  }
  return out;
}

// How far an obstacle's path over [0, duration] keeps out of the arm's fixed core [m] (< 0: no
// posture avoids it; the depth). Spheres only (the crossing family); other shapes: +infinity.
inline double fixedCoreClearance(const std::vector<FixedCore>& core,
                                 const geometry::MovingShape& o, double duration) {
  const auto* sp = std::get_if<geometry::Sphere>(&o.shape);
  if (!sp) return std::numeric_limits<double>::infinity();
  const Vec3 a = sp->center, b = sp->center + o.velocity * duration;
  double best = std::numeric_limits<double>::infinity();
  for (const FixedCore& c : core) {
    double s = 0.0, t = 0.0;
    geometry::closestSegmentSegment(a, b, c.a, c.b, s, t);
    const double d = ((a + s * (b - a)) - (c.a + t * (c.b - c.a))).norm() - sp->radius - c.radius;
    best = std::min(best, d);
  }
  return best;
}

struct ArmScene {
  ArmSceneFamily family = ArmSceneFamily::bar;
  std::uint64_t seed = 0;
  bool valid = false;
  ChainVec q0;
  Vec3 target = Vec3::Zero();
  std::vector<geometry::MovingShape> obstacles;
  std::string link;         // the link whose baseline sweep the obstacle is in
  double baseline_clearance = 0.0;  // FCL, the baseline run [m]
  // How far the obstacle's path keeps out of the arm's fixed core (fixedCoreClearance) [m];
  // < 0: unavoidable, the link clearance cannot be above it.
  double fixed_core_clearance = std::numeric_limits<double>::infinity();
  bool unavoidable() const { return fixed_core_clearance < 0.0; }
};

struct ArmLoopOutcome {
  bool reached = false;            // within `tolerance` of the target at the end, at rest
  double final_error = 0.0;        // [m]
  double min_clearance = 0.0;      // FCL, link–obstacle, over the run [m]
  double min_self_clearance = 0.0; // FCL, over the controller's self pairs [m]
  std::string closest_link;        // at the minimum
  bool finite = true;
};

inline ArmRepulsionParams sceneRepulsion() {
  ArmRepulsionParams p;
  p.obstacles = {true, 3000.0, 0.05, 10.0};
  p.self = {true, 3000.0, 0.03, 10.0};
  return p;
}

inline ChainVec pandaReadyPose() {
  ChainVec q(7);
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  return q;
}

// Distance from the segment a–b (the tool's straight path) to a static obstacle [m]; a moving
// one sweeps across the workspace, so it is not asked to keep off the tool's path (+infinity).
inline double toolPathClearance(const Vec3& a, const Vec3& b, const geometry::MovingShape& o) {
  if (!o.velocity.isZero()) return std::numeric_limits<double>::infinity();
  return geometry::signedDistance(geometry::Capsule{a, b, 1e-9}, o.shape).distance;
}

// Runs the closed loop; records the posture every kCheckEvery steps into `qs` (with times ts).
// whole_arm = false: the impedance controller alone.
// check = false: no FCL (the sweep of a baseline without obstacles); check_self = false: the
// link–obstacle pairs only.
inline ArmLoopOutcome runArmLoop(const Chain& arm, const ArmScene& scene, bool whole_arm,
                                 const ArmRepulsionParams& rp, std::vector<ChainVec>* qs = nullptr,
                                 std::vector<double>* ts = nullptr, double tolerance = 0.005,
                                 bool check = true, bool check_self = true) {
  ChainImpedanceData c = makeChainImpedanceData(arm);
  const std::vector<ChainVec> ref{pandaReadyPose()};
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, scene.obstacles.size(), ref);
  ArmRepulsionData rd = makeArmRepulsionData(arm, model);
  FclArmChecker checker(arm, scene.obstacles);
  std::vector<std::pair<int, int>> pairs;
  for (const ShapePair& p : model.self_pairs) pairs.emplace_back(p.a, p.b);
  if (!check_self) pairs.clear();
  checker.setSelfPairs(pairs);
  ChainImpedanceParams ip;
  ChainTarget target;
  target.position = scene.target;
  ChainVec q = scene.q0, qd = ChainVec::Zero(arm.dof), tau(arm.dof);
  ArmLoopOutcome out;
  out.min_clearance = out.min_self_clearance = std::numeric_limits<double>::infinity();
  const int steps = static_cast<int>(std::lround(kSceneDuration / kLoopDt));
  for (int k = 0; k <= steps; ++k) {
    const double t = k * kLoopDt;
    chainImpedanceTorque(arm, ip, c, q, qd, target);
    tau = c.tau;
    if (whole_arm) {
      armRepulsionTorque(arm, model, rp, rd, c.model, qd, scene.obstacles, t);
      tau += rd.tau;
      for (int i = 0; i < arm.dof; ++i) {
        const double lim = arm.joints[static_cast<std::size_t>(i)].effort_limit;
        tau[i] = std::clamp(tau[i], -lim, lim);
      }
    }
    if (k % kCheckEvery == 0) {
      const ArmStepClearance cl = check ? checker.check(q, t) : ArmStepClearance{};
      if (cl.obstacles < out.min_clearance) {
        out.min_clearance = cl.obstacles;
        if (cl.shape >= 0) out.closest_link = arm.shapes[static_cast<std::size_t>(cl.shape)].link;
      }
      out.min_self_clearance = std::min(out.min_self_clearance, cl.self);
      if (qs) qs->push_back(q);
      if (ts) ts->push_back(t);
    }
    if (k == steps) break;
    chainAccelerationFromTerms(arm, c.model, qd, tau);
    qd += kLoopDt * c.model.qdd;
    q += kLoopDt * qd;
    if (!q.allFinite() || !qd.allFinite()) {
      out.finite = false;
      return out;
    }
  }
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, q);
  out.final_error = (kin.tool_p - scene.target).norm();
  out.reached = out.final_error < tolerance && qd.norm() < 0.05;
  return out;
}

// The scene of a family and seed (see the header comment).
inline ArmScene makeArmScene(const Chain& arm, ArmSceneFamily family, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 7919 + static_cast<std::uint64_t>(family) * 104729 + 1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  ArmScene sc;
  sc.family = family;
  sc.seed = seed;
  ChainData kin = makeChainData(arm);
  const ArmRepulsionParams rp = sceneRepulsion();
  for (int attempt = 0; attempt < 50; ++attempt) {
    sc.q0 = pandaReadyPose();
    for (int i = 0; i < arm.dof; ++i) sc.q0[i] += uni(-0.15, 0.15);
    chainKinematics(arm, kin, sc.q0);
    const Vec3 x0 = kin.tool_p;
    const double side = u(rng) < 0.5 ? -1.0 : 1.0;
    switch (family) {
      case ArmSceneFamily::bar:
        sc.target = x0 + Vec3(uni(0.15, 0.25), side * uni(0.2, 0.3), uni(-0.2, -0.1));
        break;
      case ArmSceneFamily::crossing:
        sc.target = x0 + Vec3(uni(-0.05, 0.05), side * uni(0.25, 0.35), uni(-0.05, 0.05));
        break;
      case ArmSceneFamily::shelf:
        sc.target = x0 + Vec3(uni(-0.12, -0.05), uni(-0.1, 0.1), uni(0.12, 0.2));
        break;
      case ArmSceneFamily::table:
        sc.target = x0 + Vec3(uni(0.2, 0.3), uni(-0.1, 0.1), uni(-0.3, -0.2));
        break;
    }
    // the baseline's postures
    sc.obstacles.clear();
    std::vector<ChainVec> qs;
    std::vector<double> ts;
    (void)runArmLoop(arm, sc, false, rp, &qs, &ts, 0.005, false);
    // the family's obstacle
    auto shapeAt = [&](std::size_t step, std::size_t i) {
      chainKinematics(arm, kin, qs[step]);
      const ChainShape& s = arm.shapes[i];
      return geometry::posed(linkShapeOf(s), bodyPose(kin, s.body));
    };
    auto bodiesOf = [&](int lo, int hi) {
      std::vector<std::size_t> v;
      for (std::size_t i = 0; i < arm.shapes.size(); ++i)
        if (arm.shapes[i].body >= lo && arm.shapes[i].body <= hi &&
            arm.shapes[i].link != "panda_hand")
          v.push_back(i);
      return v;
    };
    // the first recorded step at which shape i's centre has gone `part` of its way (or `least`)
    auto halfway = [&](std::size_t i, double least, double part = 0.5) {
      const auto c0 = std::get<geometry::Capsule>(shapeAt(0, i));
      const auto c1 = std::get<geometry::Capsule>(shapeAt(qs.size() - 1, i));
      const Vec3 start = 0.5 * (c0.a + c0.b);
      const double need = std::max(part * (0.5 * (c1.a + c1.b) - start).norm(), least);
      for (std::size_t k = 0; k + 1 < qs.size(); ++k) {
        const auto ck = std::get<geometry::Capsule>(shapeAt(k, i));
        if ((0.5 * (ck.a + ck.b) - start).norm() >= need) return k;
      }
      return qs.size() / 2;
    };
    geometry::MovingShape ob;
    if (family == ArmSceneFamily::bar) {
      const std::vector<std::size_t> fore = bodiesOf(4, 4);
      const std::size_t i = fore[0];
      const double bar_radius = uni(0.02, 0.03);
      const std::size_t mid = halfway(i, arm.shapes[i].radius + bar_radius + 0.1, 0.7);
      const auto cap = std::get<geometry::Capsule>(shapeAt(mid, i));
      const auto cap2 = std::get<geometry::Capsule>(shapeAt(mid + 1, i));
      const Vec3 c = 0.5 * (cap.a + cap.b), sweep = 0.5 * (cap2.a + cap2.b) - c;
      const Vec3 axis = (cap.b - cap.a).normalized();
      Vec3 across = sweep.cross(axis);
      if (across.norm() < 1e-12) continue;
      across.normalize();
      const double half = uni(0.08, 0.14);
      const Vec3 centre = c + uni(-0.04, 0.04) * axis;
      ob.shape = geometry::Capsule{centre - half * across, centre + half * across, bar_radius};
      sc.link = arm.shapes[i].link;
    } else if (family == ArmSceneFamily::shelf || family == ArmSceneFamily::table) {
      const bool shelf = family == ArmSceneFamily::shelf;
      const std::vector<std::size_t> links = shelf ? bodiesOf(3, 5) : bodiesOf(3, 5);
      double extreme = shelf ? -1e9 : 1e9;
      Vec3 where = Vec3::Zero();
      for (std::size_t k = 0; k < qs.size(); ++k)
        for (std::size_t i : links) {
          const auto cap = std::get<geometry::Capsule>(shapeAt(k, i));
          for (const Vec3& e : {cap.a, cap.b}) {
            const double z = shelf ? e.z() + cap.radius : e.z() - cap.radius;
            if (shelf ? z > extreme : z < extreme) {
              extreme = z;
              where = e;
              sc.link = arm.shapes[i].link;
            }
          }
        }
      const double thick = shelf ? 0.02 : 0.05;
      const double depth = uni(0.03, 0.06);
      const double face = shelf ? extreme - depth : extreme + depth;  // underside / top
      const Vec3 size(uni(0.2, 0.3), uni(0.25, 0.4), thick);
      Vec3 centre(where.x() + uni(-0.05, 0.05), where.y() + uni(-0.05, 0.05),
                  shelf ? face + 0.5 * thick : face - 0.5 * thick);
      if (!shelf) {
        // the table reaches under that point from the side away from the tool's path, its near
        // edge 4 cm short of it
        Vec3 away = where - (x0 + std::clamp((where - x0).dot(sc.target - x0) /
                                                 (sc.target - x0).squaredNorm(), 0.0, 1.0) *
                                      (sc.target - x0));
        away.z() = 0.0;
        if (away.norm() < 1e-6) continue;
        away.normalize();
        const Mat3 rot = (Mat3() << away.x(), -away.y(), 0, away.y(), away.x(), 0, 0, 0, 1).finished();
        centre.head<2>() = where.head<2>() + (0.5 * size.x() - 0.04) * away.head<2>();
        ob.shape = geometry::Box{centre, size, rot};
      } else {
        ob.shape = geometry::Box{centre, size, Mat3::Identity()};
      }
    } else {  // crossing
      std::vector<std::size_t> links = bodiesOf(2, 6);
      const std::size_t i = links[static_cast<std::size_t>(u(rng) * static_cast<double>(links.size())) % links.size()];
      const std::size_t k = halfway(i, 0.0);
      const auto cap = std::get<geometry::Capsule>(shapeAt(k, i));
      const Vec3 p = 0.5 * (cap.a + cap.b);
      const Vec3 dir = Vec3(0.0, 0.0, 1.0).cross(sc.target - x0).normalized();  // across the motion
      const double speed = uni(0.15, 0.3);
      ob.velocity = (u(rng) < 0.5 ? -1.0 : 1.0) * speed * dir;
      ob.shape = geometry::Sphere{p - ob.velocity * ts[k], uni(0.04, 0.06)};
      sc.link = arm.shapes[i].link;
    }
    sc.obstacles = {ob};
    // conditions: the tool's straight path free, the start clear, the baseline collides
    const bool debug = std::getenv("IMPNAV_SCENE_DEBUG") != nullptr;
    const double tool_clear = toolPathClearance(x0, sc.target, ob);
    if (tool_clear < kToolMargin) {
      if (debug) std::fprintf(stderr, "attempt %d: tool path %.3f\n", attempt, tool_clear);
      continue;
    }
    FclArmChecker checker(arm, sc.obstacles);
    const ArmStepClearance at_start = checker.check(sc.q0, 0.0);
    const double start_clear = at_start.obstacles;
    if (start_clear < kStartMargin) {
      if (debug) std::fprintf(stderr, "attempt %d: start %.3f (shape %d)\n", attempt, start_clear, at_start.shape);
      continue;
    }
    const ArmLoopOutcome base = runArmLoop(arm, sc, false, rp, nullptr, nullptr, 0.005, true, false);
    sc.baseline_clearance = base.min_clearance;
    if (!(base.min_clearance < 0.0)) {
      if (debug) std::fprintf(stderr, "attempt %d: baseline %.3f\n", attempt, base.min_clearance);
      continue;
    }
    sc.fixed_core_clearance = fixedCoreClearance(armFixedCore(arm), ob, kSceneDuration);
    sc.valid = true;
    return sc;
  }
  sc.valid = false;
  return sc;
}

// The scene as a scenario (sim/chain_scenario.hpp), the way a scenario file gives it: the same
// controller, repulsion (`repel` false: no obstacle repulsion, self-collision still on), time
// step and duration as runArmLoop, semi-implicit Euler, robot.home = the ready pose (the
// reference of the self pairs), recorded every kCheckEvery steps.
inline ChainScenario armSceneScenario(const std::shared_ptr<const Chain>& arm, const ArmScene& scene,
                                      bool repel) {
  ChainScenario s;
  s.name = std::string(toString(scene.family)) + "_" + std::to_string(scene.seed);
  s.robot = "panda";
  s.chain = arm;
  s.home = pandaReadyPose();
  s.start_q = scene.q0;
  ChainData kin = makeChainData(*arm);
  chainKinematics(*arm, kin, scene.q0);
  s.start_x = kin.tool_p;
  s.target.position = scene.target;
  for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
    s.obstacles.push_back(chainObstacle(scene.obstacles[k].shape, static_cast<int>(k),
                                        scene.obstacles[k].velocity));
  s.repulsion = sceneRepulsion();
  s.repulsion.obstacles.enabled = repel;
  s.dt = kLoopDt;
  s.duration = kSceneDuration;
  s.integrator = Integrator::semi_implicit;
  s.record_every = kCheckEvery;
  s.joint_stops = false;  // as runArmLoop
  s.tolerance = 0.005;
  return s;
}

struct ArmScenarioOutcome {
  ArmLoopOutcome loop;              // FCL's clearances over the recorded rows, reached, error
  double recorded_min_clearance = 0.0;      // the run's own summary (min_clearance) [m]
  double recorded_min_self_clearance = 0.0; // (min_self_clearance) [m]
  double max_clearance_gap = 0.0;   // max |recorded clearance − FCL's| over the rows apart [m]
  std::string recorded_closest_link;        // at the smallest recorded clearance
  double fastest = 0.0;             // max |q̇| over the recorded rows [rad/s]
  int status = 0;
  bool trap_detected = false;       // the run's summary: a trap was detected (arm_navigation.hpp)
  double navigation_time = 0.0;     // ... and the time spent in escape episodes [s]
};

// Runs the scenario through simulate() and judges its recorded joint trajectory with FCL.
inline ArmScenarioOutcome runArmScenario(const ChainScenario& sc) {
  const Chain& arm = *sc.chain;
  const ChainSimResult r = simulate(sc);
  const std::vector<geometry::MovingShape> obstacles = movingShapes(sc.obstacles);
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, obstacles.size(), std::span<const ChainVec>(&sc.home, 1),
                            selfPairNear(sc));
  FclArmChecker checker(arm, obstacles);
  std::vector<std::pair<int, int>> pairs;
  for (const ShapePair& p : model.self_pairs) pairs.emplace_back(p.a, p.b);
  checker.setSelfPairs(pairs);
  ArmScenarioOutcome out;
  out.status = r.metrics.status;
  out.trap_detected = r.metrics.trap_detected;
  out.navigation_time = r.metrics.navigation_time;
  out.loop.min_clearance = out.loop.min_self_clearance = std::numeric_limits<double>::infinity();
  double best = std::numeric_limits<double>::infinity();
  for (const ChainStepRecord& row : r.records) {
    if (!row.q.allFinite()) out.loop.finite = false;
    out.fastest = std::max(out.fastest, row.qd.norm());
    const ArmStepClearance cl = checker.check(row.q, row.t);
    if (cl.obstacles < out.loop.min_clearance) {
      out.loop.min_clearance = cl.obstacles;
      if (cl.shape >= 0) out.loop.closest_link = arm.shapes[static_cast<std::size_t>(cl.shape)].link;
    }
    out.loop.min_self_clearance = std::min(out.loop.min_self_clearance, cl.self);
    if (row.has_obstacles) {
      // where apart (a penetration's depth is FCL's contact depth, not the same measure)
      if (cl.obstacles > 0.0)
        out.max_clearance_gap = std::max(out.max_clearance_gap, std::abs(row.clearance - cl.obstacles));
      if (row.clearance < best) {
        best = row.clearance;
        out.recorded_closest_link = std::string(row.closest_link);
      }
    }
  }
  out.recorded_min_clearance = r.metrics.min_clearance.value_or(0.0);
  out.recorded_min_self_clearance = r.metrics.min_self_clearance.value_or(0.0);
  out.loop.final_error = r.metrics.final_error;
  const ChainStepRecord& last = r.records.back();
  out.loop.reached = out.loop.final_error < sc.tolerance && last.qd.norm() < 0.05;
  out.loop.finite = out.loop.finite && out.status == 0;
  return out;
}

}  // namespace impnav::testsupport
