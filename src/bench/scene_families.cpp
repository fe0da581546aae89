#include "impnav/bench/scene_families.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "impnav/bench/arm_collision.hpp"
#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_inverse_kinematics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"

namespace impnav::bench {
namespace {

constexpr double kStartMargin = 0.03;    // start posture ↔ obstacles [m]
constexpr double kTargetMargin = 0.015;  // target posture ↔ obstacles [m]
constexpr double kSelfMargin = 0.005;    // self pairs at start and target [m]
constexpr double kPanel = 0.02;          // panel / plate thickness [m]

// splitmix64: the seed's stream (the same numbers with every standard library).
struct Stream {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double u01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uni(double lo, double hi) { return lo + (hi - lo) * u01(); }
  int pick(int lo, int hi) { return lo + static_cast<int>(u01() * (hi - lo + 1)) % (hi - lo + 1); }
};

Mat3 rotZ(double a) {
  Mat3 r;
  r << std::cos(a), -std::sin(a), 0.0, std::sin(a), std::cos(a), 0.0, 0.0, 0.0, 1.0;
  return r;
}

// Builds one scene in the arm's front frame (x toward the home tool point), z from the base.
struct SceneBuilder {
  Mat3 R;
  std::vector<geometry::Shape>& out;
  void box(const Vec3& c, const Vec3& size, double yaw = 0.0) {
    out.push_back(geometry::Box{R * c, size, R * rotZ(yaw)});
  }
  void capsule(const Vec3& a, const Vec3& b, double r) {
    out.push_back(geometry::Capsule{R * a, R * b, r});
  }
};

// Draws the obstacles and the target point (front frame) of one scene; zs = shoulder height.
Vec3 drawScene(SceneFamily f, Stream& g, double zs, SceneBuilder& b) {
  switch (f) {
    case SceneFamily::shelf: {
      const double back = g.uni(0.72, 0.82), depth = g.uni(0.26, 0.32), width = g.uni(0.7, 0.9);
      const double yc = g.uni(-0.1, 0.1), z0 = zs + g.uni(-0.30, -0.15), hc = g.uni(0.26, 0.32);
      const double xm = back - 0.5 * depth;
      b.box({back + 0.5 * kPanel, yc, z0 + hc}, {kPanel, width, 2 * hc + kPanel});
      for (double side : {-1.0, 1.0})
        b.box({xm, yc + side * 0.5 * width, z0 + hc}, {depth, kPanel, 2 * hc + kPanel});
      for (int k = 0; k < 3; ++k) b.box({xm, yc, z0 + k * hc}, {depth, width, kPanel});
      b.box({xm, yc, z0 + hc}, {depth, kPanel, 2 * hc});
      const int row = g.pick(0, 1), col = g.pick(0, 1);
      return {back - g.uni(0.5, 0.75) * depth, yc + (col == 0 ? -0.25 : 0.25) * width + g.uni(-0.04, 0.04),
              z0 + (row + 0.5) * hc + g.uni(-0.03, 0.03)};
    }
    case SceneFamily::cage: {
      const double xc = g.uni(0.64, 0.72), yc = g.uni(-0.15, 0.15), s = g.uni(0.40, 0.48);
      const double zb = zs + g.uni(-0.30, -0.15), h = 0.5 * s, r = 0.015;
      b.box({xc, yc, zb}, {s, s, kPanel});
      b.box({xc, yc, zb + s}, {s, s, kPanel});
      b.box({xc + h, yc, zb + h}, {kPanel, s, s});
      for (double dx : {-h, h})
        for (double dy : {-h, h}) b.capsule({xc + dx, yc + dy, zb}, {xc + dx, yc + dy, zb + s}, r);
      const double yp = yc + (g.u01() < 0.5 ? -1.0 : 1.0) * g.uni(0.08, 0.12);
      b.capsule({xc - h, yp, zb}, {xc - h, yp, zb + s}, r);
      const double side = g.u01() < 0.5 ? -h : h, zbar = zb + g.uni(0.4, 0.6) * s;
      b.capsule({xc - h, yc + side, zbar}, {xc + h, yc + side, zbar}, r);
      return {xc + g.uni(-0.08, 0.05), yc + g.uni(-0.06, 0.06), zb + s * g.uni(0.35, 0.6)};
    }
    case SceneFamily::boxes: {
      const double zt = zs + g.uni(-0.30, -0.15);
      b.box({0.6, 0.0, zt - 0.02}, {0.6, 1.0, 0.04});
      const int n = g.pick(3, 6);
      for (int i = 0; i < n; ++i) {
        const Vec3 size(g.uni(0.05, 0.12), g.uni(0.05, 0.12), g.uni(0.08, 0.25));
        b.box({g.uni(0.38, 0.75), g.uni(-0.35, 0.35), zt + 0.5 * size.z()}, size, g.uni(0.0, 3.1416));
      }
      // a target point 6 cm clear of every box (the table is out[0])
      Vec3 t;
      for (int k = 0; k < 20; ++k) {
        t = Vec3(g.uni(0.4, 0.7), g.uni(-0.3, 0.3), zt + g.uni(0.06, 0.15));
        double clear = 1e9;
        for (std::size_t i = b.out.size() - static_cast<std::size_t>(n); i < b.out.size(); ++i)
          clear = std::min(clear, geometry::signedDistance(geometry::Sphere{b.R * t, 1e-6}, b.out[i]).distance);
        if (clear >= 0.06) break;
      }
      return t;
    }
    case SceneFamily::bars: {
      const Vec3 t(g.uni(0.45, 0.65), g.uni(-0.25, 0.25), zs + g.uni(-0.2, 0.0));
      const int n = g.pick(2, 4);
      for (int i = 0; i < n; ++i) {
        const double x = g.uni(0.3, 0.6), z = g.uni(t.z() + 0.07, zs + 0.3), yaw = g.uni(-0.3, 0.3);
        const Vec3 c(x, g.uni(-0.1, 0.1), z), d(0.35 * std::sin(yaw), 0.35 * std::cos(yaw), 0.0);
        b.capsule(c - d, c + d, g.uni(0.015, 0.03));
      }
      const double side = g.u01() < 0.5 ? -1.0 : 1.0;
      const Vec3 v(g.uni(0.35, 0.6), side * g.uni(0.1, 0.3), 0.0);
      b.capsule({v.x(), v.y(), zs - 0.4}, {v.x(), v.y(), zs + 0.4}, g.uni(0.015, 0.03));
      return t;
    }
    case SceneFamily::under: {
      const double zt = zs + g.uni(-0.02, 0.08), xn = g.uni(0.38, 0.48), len = g.uni(0.4, 0.5);
      const double yc = g.uni(-0.15, 0.15), half = g.uni(0.3, 0.45);
      b.box({xn + 0.5 * len, yc, zt - 0.015}, {len, 2 * half, 0.03});
      for (double side : {-1.0, 1.0})
        b.capsule({xn + len - 0.03, yc + side * (half - 0.03), zt - 0.6},
                  {xn + len - 0.03, yc + side * (half - 0.03), zt - 0.03}, 0.02);
      return {xn + g.uni(0.04, 0.15), yc + g.uni(-0.15, 0.15), zt - g.uni(0.12, 0.25)};
    }
  }
  return Vec3::Zero();
}

}  // namespace

const char* toString(SceneFamily f) {
  switch (f) {
    case SceneFamily::shelf: return "shelf";
    case SceneFamily::cage: return "cage";
    case SceneFamily::boxes: return "boxes";
    case SceneFamily::bars: return "bars";
    case SceneFamily::under: return "under";
  }
  return "?";
}

SceneFamily sceneFamilyFrom(const std::string& word) {
  for (int i = 0; i < kFamilyCount; ++i)
    if (word == toString(static_cast<SceneFamily>(i))) return static_cast<SceneFamily>(i);
  throw Error("unknown scene family '" + word + "' (shelf, cage, boxes, bars, under)");
}

BenchArm makeBenchArm(const std::string& name) {
  BenchArm a;
  a.name = name;
  ChainVec home;
  if (name == "panda") {
    home.resize(7);
    home << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // Franka's ready pose
  } else if (name == "ur5e") {
    home.resize(6);
    home << 0.0, -1.9, 2.2, -1.87, -1.571, 0.0;  // elbow up, the flange pointing down
  } else {
    throw Error("unknown benchmark arm '" + name + "' (panda, ur5e)");
  }
  a.chain = std::make_shared<const Chain>(loadBundledArm(name));
  a.home = home;
  ChainData d = makeChainData(*a.chain);
  chainKinematics(*a.chain, d, home);
  a.front_yaw = std::atan2(d.tool_p.y(), d.tool_p.x());
  a.shoulder_z = d.p[1].z();
  // the wrist: the chain without its last joints, its tool at the origin of the first body
  // dropped, the first whose distance from the tool point at home is at least 8 cm
  for (int drop = 1; drop < a.chain->dof - 2; ++drop) {
    const int body = a.chain->dof - drop;
    a.wrist_offset = (d.tool_p - d.p[static_cast<std::size_t>(body)]).norm();
    if (a.wrist_offset < 0.08 && drop + 1 < a.chain->dof - 2) continue;
    Chain w = *a.chain;
    w.dof = body;
    w.tool_origin = a.chain->joints[static_cast<std::size_t>(body)].origin;
    w.tool_rotation = a.chain->joints[static_cast<std::size_t>(body)].rotation;
    w.shapes.clear();
    a.wrist = w;
    break;
  }
  return a;
}

std::uint64_t problemSeed(const std::string& arm, SceneFamily family, int index) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the arm's name
  for (char c : arm) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  Stream s{h ^ (static_cast<std::uint64_t>(family) << 40) ^ static_cast<std::uint64_t>(index)};
  return s.next();
}

BenchProblem makeProblem(const BenchArm& arm, SceneFamily family, int index) {
  const Chain& chain = *arm.chain;
  const int n = chain.dof;
  BenchProblem p;
  p.arm = arm.name;
  p.family = family;
  p.index = index;
  p.seed = problemSeed(arm.name, family, index);
  Stream g{p.seed};
  const Mat3 R = rotZ(arm.front_yaw);
  const std::vector<ChainVec> reference{arm.home};
  ChainIkOptions ik;
  ik.tolerance = 1e-6;
  ik.max_iterations = 150;
  ik.restarts = 2;

  for (int draw = 1; draw <= kMaxDraws; ++draw) {
    p.draws = draw;
    std::vector<geometry::Shape> obstacles;
    SceneBuilder builder{R, obstacles};
    const Vec3 target = R * drawScene(family, g, arm.shoulder_z, builder);
    ArmCollision check(chain, obstacles, reference);
    // the start: home moved by up to ±0.15 rad per joint
    bool start_ok = false;
    ChainVec q0(n);
    for (int k = 0; k < 10 && !start_ok; ++k) {
      for (int i = 0; i < n; ++i)
        q0[i] = std::clamp(arm.home[i] + g.uni(-0.15, 0.15), chain.joints[i].q_min, chain.joints[i].q_max);
      start_ok = check.isFree(q0, kStartMargin, kSelfMargin);
    }
    if (!start_ok) continue;
    // the target's posture: IK from an approach posture (the wrist put short of the target on
    // the line from the base axis, so that the hand points at it), the start, the home, and
    // three seeded postures
    std::vector<ChainVec> seeds;
    {
      Vec3 d = target;
      d.z() = 0.0;
      d = d.norm() > 1e-9 ? Vec3(d.normalized()) : Vec3::UnitX();
      const ChainIkResult r = chainInverseKinematics(arm.wrist, target - arm.wrist_offset * d,
                                                     arm.home.head(arm.wrist.dof), ik);
      if (r.converged) {
        ChainVec s0 = arm.home;
        s0.head(arm.wrist.dof) = r.q;
        seeds.push_back(s0);
      }
    }
    seeds.push_back(q0);
    seeds.push_back(arm.home);
    for (int k = 0; k < 3; ++k) {
      ChainVec s(n);
      for (int i = 0; i < n; ++i) {
        const double lo = std::max(chain.joints[i].q_min, -std::numbers::pi);
        const double hi = std::min(chain.joints[i].q_max, std::numbers::pi);
        s[i] = g.uni(lo, hi);
      }
      seeds.push_back(s);
    }
    for (const ChainVec& seed : seeds) {
      const ChainIkResult r = chainInverseKinematics(chain, target, seed, ik);
      if (!r.converged || !check.isFree(r.q, kTargetMargin, kSelfMargin)) continue;
      p.valid = true;
      p.obstacles = std::move(obstacles);
      p.start_q = q0;
      p.target = target;
      p.target_q = r.q;
      const ArmClearance c0 = check.clearance(q0), c1 = check.clearance(r.q);
      p.start_clearance = std::min(c0.obstacles, c0.self);
      p.target_clearance = std::min(c1.obstacles, c1.self);
      return p;
    }
  }
  return p;
}

}  // namespace impnav::bench
