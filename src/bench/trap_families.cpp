#include "impnav/bench/trap_families.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "impnav/bench/arm_collision.hpp"
#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_inverse_kinematics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "impnav/sim/chain_simulate.hpp"

namespace impnav::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kShelfThickness = 0.02;   // the board [m] (× scale)
constexpr double kShelfStartAbove = 0.10;  // the raised start's tool point above the board [m] (× scale)

Mat3 yaw(double a) {
  return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix();
}

// A rotation whose columns are the unit vectors (e0, e1, e0 × e1).
Mat3 frameOf(const Vec3& e0, const Vec3& e1) {
  Mat3 r;
  r.col(0) = e0.normalized();
  r.col(1) = (e1 - r.col(0) * r.col(0).dot(e1)).normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  return r;
}

Vec3 toolAt(const Chain& chain, const ChainVec& q) {
  ChainData kin = makeChainData(chain);
  chainKinematics(chain, kin, q);
  return kin.tool_p;
}

// The highest point [m] at posture q of the tool body's shapes and of every other link shape
// that meets `under` (the solid below a board), at least tool_z.
double shapesTop(const Chain& chain, const ChainVec& q, double tool_z, const geometry::Shape& under) {
  ChainData kin = makeChainData(chain);
  chainKinematics(chain, kin, q);
  double top = tool_z;
  for (const ChainShape& cs : chain.shapes) {
    const geometry::Shape p = geometry::posed(linkShapeOf(cs), bodyPose(kin, cs.body));
    if (cs.body != chain.dof - 1 && geometry::signedDistance(p, under).distance > 0.0) continue;
    // the solid {z >= 10} is (10 − the shape's top) away from it
    const geometry::HalfSpace above{Vec3(0.0, 0.0, 10.0), -Vec3::UnitZ()};
    top = std::max(top, 10.0 - geometry::signedDistance(p, above).distance);
  }
  return top;
}

ChainVec clampToLimits(const Chain& chain, ChainVec q) {
  for (int i = 0; i < chain.dof; ++i)
    q[i] = std::clamp(q[i], chain.joints[i].q_min + 1e-3, chain.joints[i].q_max - 1e-3);
  return q;
}

// The scenario of a scene (navigation off), as docs/trap-escape.md states.
ChainScenario baseScenario(const TrapArm& arm, const ChainVec& q0, const Vec3& target,
                           const std::vector<geometry::Shape>& obstacles, const std::string& name) {
  ChainScenario s;
  s.name = name;
  s.robot = arm.name;
  s.robot_file = arm.file;
  s.chain = arm.chain;
  s.home = arm.reference;
  s.start_q = q0;
  s.start_x = toolAt(*arm.chain, q0);
  s.target.position = target;
  for (std::size_t k = 0; k < obstacles.size(); ++k)
    s.obstacles.push_back(chainObstacle(obstacles[k], static_cast<int>(k)));
  s.controller.stiffness = 4.0;
  s.controller.damping = 4.0;
  s.repulsion.obstacles = {true, arm.repulsion_gain, 0.05, 10.0};
  s.repulsion.self.enabled = true;
  s.navigation = NavigationParams{};
  s.navigation.gain = 1.0;
  s.dt = 0.002;
  s.duration = 25.0;
  s.integrator = Integrator::euler;
  s.record_every = 5;
  s.tolerance = 0.005;
  return s;
}

// Where the forearm capsule is when it has gone `part` of its way along the baseline (the
// impedance alone, no obstacle): its axis ends and the direction it moves.
struct ForearmAt {
  geometry::Capsule capsule;
  Vec3 sweep = Vec3::Zero();
  bool ok = false;
};

ForearmAt forearmSweep(const TrapArm& arm, const ChainVec& q0, const Vec3& target, double part) {
  ForearmAt out;
  const Chain& chain = *arm.chain;
  ChainScenario s = baseScenario(arm, q0, target, {}, "baseline");
  s.duration = 6.0;
  s.repulsion.obstacles.enabled = false;
  const ChainSimResult r = simulate(s);
  int shape = -1;
  double longest = -1.0;
  for (std::size_t i = 0; i < chain.shapes.size(); ++i)
    if (chain.shapes[i].body == arm.forearm_body &&
        (chain.shapes[i].kind == ChainShape::Kind::capsule ||
         chain.shapes[i].kind == ChainShape::Kind::cylinder) &&
        chain.shapes[i].length > longest) {
      longest = chain.shapes[i].length;
      shape = static_cast<int>(i);
    }
  if (shape < 0 || r.records.size() < 3) return out;
  ChainData kin = makeChainData(chain);
  const ChainShape& cs = chain.shapes[static_cast<std::size_t>(shape)];
  // the shape's axis as a capsule (a cylinder's: its axis segment and radius)
  auto capsuleAt = [&](std::size_t k) {
    chainKinematics(chain, kin, r.records[k].q);
    const geometry::Shape p = geometry::posed(linkShapeOf(cs), bodyPose(kin, cs.body));
    if (const auto* c = std::get_if<geometry::Cylinder>(&p))
      return geometry::Capsule{c->center - 0.5 * c->height * c->axis,
                               c->center + 0.5 * c->height * c->axis, c->radius};
    return std::get<geometry::Capsule>(p);
  };
  auto mid = [](const geometry::Capsule& c) { return Vec3(0.5 * (c.a + c.b)); };
  const Vec3 start = mid(capsuleAt(0)), end = mid(capsuleAt(r.records.size() - 1));
  const double need = part * (end - start).norm();
  for (std::size_t k = 0; k + 1 < r.records.size(); ++k) {
    const geometry::Capsule c = capsuleAt(k);
    if ((mid(c) - start).norm() >= need) {
      out.capsule = c;
      out.sweep = mid(capsuleAt(k + 1)) - mid(c);
      out.ok = out.sweep.norm() > 1e-9;
      return out;
    }
  }
  return out;
}

}  // namespace

const char* toString(TrapFamily f) {
  switch (f) {
    case TrapFamily::box: return "box";
    case TrapFamily::bin: return "bin";
    case TrapFamily::shelf: return "shelf";
    case TrapFamily::bar: return "bar";
    case TrapFamily::gap: return "gap";
  }
  return "?";
}

TrapFamily trapFamilyFrom(const std::string& word) {
  for (int i = 0; i < kTrapFamilyCount; ++i)
    if (word == toString(static_cast<TrapFamily>(i))) return static_cast<TrapFamily>(i);
  throw Error(fmt::format("no trap family '{}' (families: box, bin, shelf, bar, gap)", word));
}

TrapArm makeTrapArm(const std::string& name) {
  TrapArm a;
  a.name = name;
  ChainVec q;
  if (name == "ur5e") {
    a.file = bundledArmFile("ur5e").string();
    a.chain = std::make_shared<const Chain>(loadBundledArm("ur5e"));
    q = ChainVec(6);
    q << 0.0, -1.4, 1.5, -1.67, -1.571, 0.0;  // reaching out: the flange 0.58 m from the base
                                               // axis, 0.44 m high, pointing down
    a.reference = ChainVec(6);
    a.reference << 0.0, -1.9, 2.2, -1.87, -1.571, 0.0;  // elbow up (bench/scene_families.cpp's home)
    a.forearm_body = 2;        // forearm_link (its cylinder M5, r 5 cm)
    a.swing_min = 0.8;
    a.swing_max = 1.2;
    a.scale = 1.0;             // its reach, 0.85 m, is the Panda's
    a.tool_margin = 0.10;      // the wrists (r 5 cm) stand ~0.1 m from the flange
    a.repulsion_gain = 3000.0;
  } else if (name == "panda") {
    a.file = bundledArmFile("panda").string();
    a.chain = std::make_shared<const Chain>(loadBundledArm("panda"));
    q = ChainVec(7);
    q << 0.0, 0.0, 0.0, -1.8, 0.0, 1.8, 0.785;  // reaching out: the tool 0.56 m from the base axis
    a.reference = ChainVec(7);
    a.reference << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // Franka's ready pose
    a.forearm_body = 4;        // panda_link5
    a.swing_min = 0.8;         // a chord of 0.44–0.63 m
    a.swing_max = 1.2;
    a.scale = 1.0;
    a.tool_margin = 0.10;      // the hand reaches ~5 cm past the tool point and is 20 cm wide
    a.repulsion_gain = 3000.0;
  } else if (name == "elbow3") {
    // next to the bundled arms' files
    a.file = (bundledArmFile("panda").parent_path() / "elbow3.urdf").string();
    a.chain = std::make_shared<const Chain>(loadChainFile(a.file));
    q = ChainVec(3);
    q << -0.6, 0.9, -1.3;
    a.forearm_body = 2;        // link3
    a.swing_min = 0.8;         // its tool is 0.46 m from the base axis: a chord of 0.36–0.52 m
    a.swing_max = 1.2;
    a.scale = 0.7;
    a.tool_margin = 0.04;      // the forearm capsule (radius 2 cm) ends at the tool point
    a.repulsion_gain = 5000.0; // the thesis' Ko
  } else {
    throw Error(fmt::format("no trap arm '{}' (arms: panda, ur5e, elbow3)", name));
  }
  a.start = q;
  if (a.reference.size() == 0) a.reference = q;
  // the thinnest shape of the tool's body and its parent: the width a gap must be narrower than
  const Chain& c = *a.chain;
  const int tool_body = c.dof - 1;
  a.link_width = 1e9;
  for (const ChainShape& s : c.shapes)
    if (s.body >= tool_body - 1) {
      const double w = s.kind == ChainShape::Kind::box ? s.size.minCoeff() : 2.0 * s.radius;
      a.link_width = std::min(a.link_width, w);
    }
  return a;
}

TrapScene makeTrapScene(const TrapArm& arm, TrapFamily family, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(family) * 7919ULL + 17ULL);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  const Chain& chain = *arm.chain;
  const double s = arm.scale;
  TrapScene sc;
  sc.family = family;
  sc.seed = seed;
  const std::vector<ChainVec> reference{arm.reference};
  for (int draw = 1; draw <= kTrapDraws; ++draw) {
    sc.draws = draw;
    ChainVec q0 = arm.start;
    for (int i = 0; i < chain.dof; ++i) q0[i] += uni(-0.15, 0.15);
    q0 = clampToLimits(chain, q0);
    Vec3 x0 = toolAt(chain, q0);
    ChainVec qT = q0;
    Vec3 xd;
    double board_under = 0.0;  // shelf: the board's underside [m], its centre, size, rotation
    Vec3 board_center = Vec3::Zero(), board_size = Vec3::Zero();
    Mat3 board_rotation = Mat3::Identity();
    if (family == TrapFamily::shelf) {
      Vec3 out = Vec3(x0.x(), x0.y(), 0.0);
      out = out.norm() > 1e-6 ? Vec3(out.normalized()) : Vec3::UnitX();
      const Vec3 goal = x0 + uni(0.05, 0.15) * s * out - uni(0.22, 0.32) * s * Vec3::UnitZ();
      const ChainIkResult ik = chainInverseKinematics(chain, goal, q0);
      if (!ik.converged) continue;
      qT = ik.q;
      xd = goal;
      const double gap_under = uni(0.03, 0.06) * s;
      Vec3 away(xd.x(), xd.y(), 0.0);
      away = away.norm() > 1e-6 ? Vec3(away.normalized()) : Vec3::UnitX();
      const double shift = uni(0.0, 0.08) * s;
      const double side_b = uni(0.3, 0.45) * s;  // drawn in this order (second side first)
      const double side_a = uni(0.3, 0.45) * s;
      board_rotation = yaw(std::atan2(away.y(), away.x()));
      board_center = Vec3(xd.x(), xd.y(), 0.0) + shift * away;
      board_size = Vec3(side_a, side_b, kShelfThickness * s);
      // the underside above the target posture's tool body and every other link shape under
      // the board (the Panda's wrist stands over its hand)
      const geometry::Box prism{board_center, Vec3(side_a + 0.06 * s, side_b + 0.06 * s, 20.0),
                                board_rotation};
      board_under = shapesTop(chain, qT, xd.z(), prism) + gap_under;
      board_center.z() = board_under + 0.5 * board_size.z();
      // the start above the board: the tool point raised (IK from the drawn start) when the
      // tool body stands so high above its tool point (the Panda's hand: ~0.34 m) that the
      // drawn start is below the board's top
      const double above = board_under + kShelfThickness * s + kShelfStartAbove * s;
      if (x0.z() < above) {
        const ChainIkResult lift =
            chainInverseKinematics(chain, Vec3(x0.x(), x0.y(), above), q0);
        if (!lift.converged) continue;
        q0 = lift.q;
        x0 = toolAt(chain, q0);
      }
    } else {
      const double swing = uni(arm.swing_min, arm.swing_max);
      double side = u01(rng) < 0.5 ? -1.0 : 1.0;
      if (q0[0] + side * swing > chain.joints[0].q_max || q0[0] + side * swing < chain.joints[0].q_min)
        side = -side;
      qT[0] += side * swing;
      for (int i = 1; i < chain.dof; ++i) qT[i] += uni(-0.15, 0.15);
      qT = clampToLimits(chain, qT);
      xd = toolAt(chain, qT);
    }
    const Vec3 path = xd - x0;
    if (path.norm() < 0.1 * s) continue;
    const Vec3 d = path.normalized();
    Vec3 h = Vec3::UnitZ().cross(d);
    if (h.norm() < 1e-6) continue;
    h.normalize();
    std::vector<geometry::Shape> obs;
    bool want_blocked = true;
    switch (family) {
      case TrapFamily::box: {
        const Vec3 c = x0 + uni(0.45, 0.6) * path + uni(-0.03, 0.03) * s * Vec3::UnitZ();
        const double turn = (u01(rng) < 0.5 ? -1.0 : 1.0) * uni(30.0, 60.0) * kPi / 180.0;
        const Mat3 r = yaw(turn) * frameOf(d, h);
        obs.push_back(geometry::Box{c, Vec3(uni(0.06, 0.12), uni(0.2, 0.34), uni(0.2, 0.34)) * s, r});
        break;
      }
      case TrapFamily::bin: {
        const double t = uni(0.02, 0.03) * s, w = uni(0.2, 0.3) * s, depth = uni(0.12, 0.2) * s,
                     ht = uni(0.2, 0.34) * s;
        const Vec3 back = x0 + uni(0.55, 0.65) * path;  // the back wall's inner face, on the path
        const Mat3 r = frameOf(d, h);
        obs.push_back(geometry::Box{back + 0.5 * t * d, Vec3(t, w + 2.0 * t, ht), r});
        for (double side : {-1.0, 1.0})
          obs.push_back(geometry::Box{back - 0.5 * depth * d + side * 0.5 * (w + t) * h,
                                      Vec3(depth, t, ht), r});
        break;
      }
      case TrapFamily::shelf: {
        obs.push_back(geometry::Box{board_center, board_size, board_rotation});
        break;
      }
      case TrapFamily::bar: {
        want_blocked = false;
        const ForearmAt f = forearmSweep(arm, q0, xd, uni(0.5, 0.7));
        if (!f.ok) continue;
        const Vec3 axis = (f.capsule.b - f.capsule.a).normalized();
        Vec3 across = f.sweep.cross(axis);
        if (across.norm() < 1e-9) continue;
        across.normalize();
        const double half = 0.5 * uni(0.4, 0.7) * s;
        const Vec3 c = 0.5 * (f.capsule.a + f.capsule.b) +
                       uni(-0.2, 0.2) * (f.capsule.b - f.capsule.a).norm() * axis;
        obs.push_back(geometry::Capsule{c - half * across, c + half * across, uni(0.015, 0.03) * s});
        const double tool_clear =
            geometry::signedDistance(geometry::Capsule{x0, xd, 0.0}, obs.back()).distance;
        if (tool_clear < arm.tool_margin) continue;
        break;
      }
      case TrapFamily::gap: {
        want_blocked = false;
        const double g = uni(0.4, 0.8) * arm.link_width;
        const double thick = uni(0.04, 0.08) * s, ht = uni(0.3, 0.44) * s;
        const double tilt = uni(-45.0, 45.0) * kPi / 180.0;
        const Vec3 c = x0 + uni(0.45, 0.6) * path;
        // the wall's axes: d (through), a (across the slot), b (along the slot)
        const Vec3 a = std::cos(tilt) * h + std::sin(tilt) * d.cross(h);
        const Mat3 r = frameOf(d, a);
        const Vec3 slot = c + uni(-0.2, 0.2) * g * a;  // the slot's middle
        for (double side : {-1.0, 1.0}) {
          const double wide = uni(0.15, 0.3) * s;
          obs.push_back(geometry::Box{slot + side * (0.5 * g + 0.5 * wide) * a,
                                      Vec3(thick, wide, ht), r});
        }
        break;
      }
    }
    // the conditions
    bool blocked = false;
    for (const geometry::Shape& o : obs)
      blocked = blocked ||
                geometry::signedDistance(geometry::Capsule{x0, xd, 0.0}, o).distance <= 0.0;
    if (blocked != want_blocked) continue;
    ArmCollision check(chain, obs, reference);
    const ArmClearance at0 = check.clearance(q0), atT = check.clearance(qT);
    if (at0.obstacles < 0.03 * s || atT.obstacles < 0.03 * s) continue;
    if (at0.self < 0.005 || atT.self < 0.005) continue;
    sc.start_clearance = at0.obstacles;
    sc.target_clearance = atT.obstacles;
    sc.scenario = baseScenario(arm, q0, xd, obs,
                               fmt::format("{}_{}_{}", arm.name, toString(family), seed));
    sc.scenario.navigation.enabled = false;
    sc.valid = true;
    return sc;
  }
  sc.valid = false;
  return sc;
}

ChainScenario withEscape(const ChainScenario& s, bool on) {
  ChainScenario out = s;
  out.navigation.enabled = on;
  return out;
}

}  // namespace impnav::bench
