// Random obstacle scenes of a sweep (src/sweep/scenes.hpp).
#include "scenes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_inverse_kinematics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"
#include "key_path.hpp"
#include "parallel.hpp"
#include "random.hpp"
#include "yaml_text.hpp"

namespace impnav::sweep_detail {
namespace {

constexpr int kPointTries = 100000;      // draws for one start or target point
constexpr int kObstacleTries = 100;      // draws for one obstacle before the scene is redrawn
constexpr int kTargetPathSamples = 200;  // checked positions of a moving target

// What drawing a scene needs of the base scenario and its arm. `usable` says whether a tool
// point can be an endpoint: reachable (on the closed-form IK branch of a thesis arm, by the
// numerical IK of an arm from a file), at least joint_margin inside the joint limits and away from
// singularities (smallest singular value of J at least min_singular_value). `reach_lo`/`reach_hi`
// bound the arm's workspace (the default region of the endpoints).
template <int N>
struct SceneContext {
  Vec<N> start_x;
  Target<N> target;
  double duration = 0.0;
  const SceneSpec& spec;
  double margin;
  bool target_is_map;
  std::function<bool(const Vec<N>&)> usable;
  Vec<N> reach_lo, reach_hi;
};

template <int N>
Vec<N> fromStd(const std::vector<double>& v) {
  Vec<N> out;
  for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

// The smallest singular value of a 3 x n (or N x N) Jacobian [m/rad].
template <class Jac>
double smallestSingularValue(const Jac& J) {
  using M = Eigen::Matrix<double, Jac::RowsAtCompileTime, Jac::RowsAtCompileTime>;
  Eigen::SelfAdjointEigenSolver<M> eig;
  eig.computeDirect(M(J * J.transpose()), Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
}

// A thesis arm: the closed-form IK on its branch.
template <int N>
SceneContext<N> thesisContext(const Scenario<N>& base, const Model<N>& model,
                              const SceneSpec& sp, double margin, bool target_is_map) {
  SceneContext<N> c{base.start_x, base.target, base.duration, sp, margin, target_is_map, {},
                    Vec<N>::Zero(), Vec<N>::Zero()};
  c.usable = [&model, &sp](const Vec<N>& x) {
    Vec<N> q;
    if (!inverseKinematicsUnchecked(model, x, q)) return false;
    for (int i = 0; i < N; ++i)
      if (q[i] < model.params.q_min[i] + sp.joint_margin ||
          q[i] > model.params.q_max[i] - sp.joint_margin)
        return false;
    return smallestSingularValue(toolJacobian(model, q)) >= sp.min_singular_value;
  };
  const ArmParameters<N>& a = model.params;
  double reach = 0.0;
  for (int i = (N == 3 ? 1 : 0); i < N; ++i) reach += a.links[static_cast<std::size_t>(i)].length;
  c.reach_lo = Vec<N>::Constant(-reach);
  c.reach_hi = Vec<N>::Constant(reach);
  if constexpr (N == 3) {
    c.reach_lo[2] += a.base_height;
    c.reach_hi[2] += a.base_height;
  }
  return c;
}

// An arm from a file: the scenario's own numerical IK (seeded as the loader seeds it: robot.home,
// else the middle of the joint ranges); its reach is the sum of the distances between successive
// joint origins and on to the tool point, around the first joint's origin.
SceneContext<3> chainContext(const ChainScenario& base, const SceneSpec& sp, double margin,
                             bool target_is_map) {
  SceneContext<3> c{base.start_x, base.target, base.duration, sp, margin, target_is_map, {},
                    Vec3::Zero(), Vec3::Zero()};
  const std::shared_ptr<const Chain> chain = base.chain;
  const ChainVec seed = base.home.size() == chain->dof ? base.home : chainMidRange(*chain);
  c.usable = [chain, seed, &sp](const Vec3& x) {
    const ChainIkResult ik = chainInverseKinematics(*chain, x, seed);
    if (!ik.converged) return false;
    for (int i = 0; i < chain->dof; ++i) {
      const ChainJoint& j = chain->joints[static_cast<std::size_t>(i)];
      if (ik.q[i] < j.q_min + sp.joint_margin || ik.q[i] > j.q_max - sp.joint_margin) return false;
    }
    ChainData d = makeChainData(*chain);
    chainKinematics(*chain, d, ik.q);
    chainJacobians(*chain, d);
    return smallestSingularValue(d.J) >= sp.min_singular_value;
  };
  ChainData d = makeChainData(*chain);
  chainKinematics(*chain, d, ChainVec::Zero(chain->dof));
  double reach = 0.0;
  for (int i = 1; i < chain->dof; ++i) reach += (d.p[i] - d.p[i - 1]).norm();
  reach += (d.tool_p - d.p[chain->dof - 1]).norm();
  c.reach_lo = d.p[0] - Vec3::Constant(reach);
  c.reach_hi = d.p[0] + Vec3::Constant(reach);
  return c;
}

// A tool point drawn in the region that `usable` accepts.
template <int N>
std::optional<Vec<N>> drawPoint(Rng& rng, const SceneContext<N>& c, const Vec<N>& lo,
                                const Vec<N>& hi) {
  for (int k = 0; k < kPointTries; ++k) {
    Vec<N> x;
    for (int i = 0; i < N; ++i) x[i] = toMicrons(rng.uniform(lo[i], hi[i]));
    if (c.usable(x)) return x;
  }
  return std::nullopt;
}

// A unit vector perpendicular to d (random side).
template <int N>
Vec<N> sideways(Rng& rng, const Vec<N>& d, double& magnitude_fraction) {
  const Vec<N> u = d.normalized();
  if constexpr (N == 2) {
    const double t = rng.uniform(-1.0, 1.0);  // along the normal, uniform on [-1, 1]
    magnitude_fraction = std::abs(t);
    const Vec<N> normal(-u[1], u[0]);
    return t < 0.0 ? Vec<N>(-normal) : normal;
  } else {
    int least = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(u[i]) < std::abs(u[least])) least = i;
    const Vec3 e1 = u.cross(Vec3::Unit(least)).normalized();
    const Vec3 e2 = u.cross(e1);
    const double a = rng.uniform(0.0, 2.0 * kPi);
    magnitude_fraction = std::sqrt(rng.uniform());  // uniform over the disc
    return std::cos(a) * e1 + std::sin(a) * e2;
  }
}

template <int N>
bool clearOf(const Vec<N>& c, double need, const Vec<N>& start, const Target<N>& target,
             double horizon) {
  if ((c - start).norm() < need) return false;
  if (target.motion == TargetMotion::fixed) return (c - target.position).norm() >= need;
  for (int k = 0; k <= kTargetPathSamples; ++k) {
    const double t = horizon * k / kTargetPathSamples;
    if ((c - target.positionAt(t)).norm() < need) return false;
  }
  return true;
}


// The box the endpoints are drawn in: the SPEC's region, or a cube around the arm's reach.
template <int N>
std::pair<Vec<N>, Vec<N>> endpointRegion(const SceneContext<N>& c) {
  const SceneSpec& sp = c.spec;
  if (!sp.endpoints) return {Vec<N>::Zero(), Vec<N>::Zero()};
  if (!sp.region_min.empty()) return {fromStd<N>(sp.region_min), fromStd<N>(sp.region_max)};
  return {c.reach_lo, c.reach_hi};
}

// Places the scene's obstacles across the segment start -> target; false when one could not be
// placed clear of the endpoints in kObstacleTries draws.
template <int N>
bool placeObstacles(Rng& rng, const SceneContext<N>& c, const Vec<N>& start,
                    const Target<N>& target, double horizon, SweepScene& scene) {
  const SceneSpec& sp = c.spec;
  const Vec<N> seg = target.position - start;
  const long n = rng.integer(sp.min_obstacles, sp.max_obstacles);
  bool placed = true;
  for (long k = 0; k < n && placed; ++k) {
    placed = false;
    for (int t = 0; t < kObstacleTries; ++t) {
      const double r = std::clamp(toMicrons(rng.uniform(sp.min_radius, sp.max_radius)),
                                  sp.min_radius, sp.max_radius);
      const double s = rng.uniform(sp.along_lo, sp.along_hi);
      double fraction = 0.0;
      const Vec<N> dir = sideways<N>(rng, seg, fraction);
      const double lateral = sp.lateral ? *sp.lateral : 0.5 * r;
      Vec<N> centre = start + s * seg + (lateral * fraction) * dir;
      for (int i = 0; i < N; ++i) centre[i] = toMicrons(centre[i]);
      if (!clearOf<N>(centre, r + c.margin, start, target, horizon)) continue;
      scene.obstacles.push_back(SweepScene::Ball{toStd<N>(centre), r});
      placed = true;
      break;
    }
  }
  return placed;
}

// The edits that put a scene into a scenario: start and target (with endpoints), obstacles.
std::vector<Edit> sceneEdits(const SweepScene& scene, bool endpoints, bool target_is_map,
                             int dof) {
  std::vector<Edit> edits;
  if (endpoints) {
    edits.push_back(Edit{*parsePath("start"), "", Edit::Shape::list, scene.start, 0});
    edits.push_back(Edit{*parsePath(target_is_map ? "target.position" : "target"), "",
                         Edit::Shape::list, scene.target, 0});
  }
  Edit balls{*parsePath("obstacles"), "", Edit::Shape::balls, {}, dof};
  for (const SweepScene::Ball& b : scene.obstacles) {
    balls.numbers.insert(balls.numbers.end(), b.center.begin(), b.center.end());
    balls.numbers.push_back(b.radius);
  }
  edits.push_back(std::move(balls));
  return edits;
}

// Nothing when the scene makes a valid scenario of the base, else the loader's reason.
std::optional<std::string> sceneProblem(const std::vector<Edit>& edits,
                                        const YAML::Node& base_node, const std::string& origin) {
  try {
    YAML::Node node = YAML::Clone(base_node);
    for (const Edit& e : edits) setAt(node, e.path, materialize(e));
    node["name"] = "scene";
    parseScenario(dumpYaml(node), origin);
  } catch (const Error& e) {
    return scenarioProblem(e);
  }
  return std::nullopt;
}

// Draws scene `index`; returns it and its edits, or nullopt with the last reason it failed.
template <int N>
std::optional<std::pair<SweepScene, std::vector<Edit>>> drawScene(
    const SceneContext<N>& c, std::uint64_t seed, std::size_t index, const YAML::Node& base_node,
    const std::string& origin, std::string& reason) {
  Rng rng(seed, kStreamScene, index);
  const SceneSpec& sp = c.spec;
  const auto [lo, hi] = endpointRegion<N>(c);
  double horizon = c.duration;
  if (c.target.motion == TargetMotion::circle && c.target.omega != 0.0)
    horizon = std::min(horizon, 2.0 * kPi / std::abs(c.target.omega));

  for (long attempt = 1; attempt <= sp.attempts; ++attempt) {
    Vec<N> start = c.start_x;
    Target<N> target = c.target;
    if (sp.endpoints) {
      const std::optional<Vec<N>> a = drawPoint<N>(rng, c, lo, hi);
      const std::optional<Vec<N>> b = a ? drawPoint<N>(rng, c, lo, hi) : std::nullopt;
      if (!a || !b) {
        reason = fmt::format("no reachable start/target point found in scenes.endpoints.region "
                             "after {} draws", kPointTries);
        return std::nullopt;  // the region itself is the problem: more attempts will not help
      }
      const double d = (*b - *a).norm();
      if (d < sp.min_distance || d > sp.max_distance) {
        reason = "start and target not within scenes.endpoints.distance";
        continue;
      }
      start = *a;
      target.position = *b;
    }
    if ((target.position - start).norm() <= 0.0) {
      reason = "start and target coincide";
      continue;
    }
    SweepScene scene;
    scene.start = toStd<N>(start);
    scene.target = toStd<N>(target.position);
    scene.attempts = static_cast<int>(attempt);
    if (!placeObstacles<N>(rng, c, start, target, horizon, scene)) {
      reason = fmt::format("could not place an obstacle clear of the start and the target (radius "
                           "+ margin {:g} m)", c.margin);
      continue;
    }
    std::vector<Edit> edits = sceneEdits(scene, sp.endpoints, c.target_is_map, N);
    if (auto problem = sceneProblem(edits, base_node, origin)) {  // it must make a valid scenario
      reason = std::move(*problem);
      continue;
    }
    return std::make_pair(std::move(scene), std::move(edits));
  }
  return std::nullopt;
}

// The `scenes.endpoints` block.
void readEndpoints(const yaml::Reader& r, const yaml::Value& e, int dof, SceneSpec& sp) {
  const yaml::Map m(r, e, {"region", "distance", "joint_margin", "min_singular_value"});
  sp.endpoints = true;
  if (const auto g = m.get("region")) {
    const yaml::Map region(r, *g, {"min", "max"});
    if (!region.has("min") || !region.has("max"))
      r.fail(*g, "expected {min: [...], max: [...]}");
    sp.region_min = readNumbers(r, *region.get("min"));
    sp.region_max = readNumbers(r, *region.get("max"));
    for (const auto* v : {&sp.region_min, &sp.region_max})
      if (v->size() != static_cast<std::size_t>(dof))
        r.fail(*g, fmt::format("min and max need {} coordinates each", dof));
    for (int i = 0; i < dof; ++i)
      if (sp.region_min[static_cast<std::size_t>(i)] >
          sp.region_max[static_cast<std::size_t>(i)])
        r.fail(*g, "min must be <= max in every coordinate");
  }
  if (const auto n = m.get("distance")) std::tie(sp.min_distance, sp.max_distance) = readRange(r, *n);
  if (const auto n = m.get("joint_margin"))
    sp.joint_margin = r.number(*n, yaml::Domain::nonnegative);
  if (const auto n = m.get("min_singular_value"))
    sp.min_singular_value = r.number(*n, yaml::Domain::nonnegative);
}

}  // namespace

SceneSpec readSceneSpec(const yaml::Reader& r, const yaml::Value& s, int dof) {
  SceneSpec sp;
  const yaml::Map m(r, s, {"count", "obstacles", "radius", "lateral", "along", "margin",
                           "attempts", "endpoints"});
  sp.count = r.integer(m.require("count", "how many scenes to generate"), 1, kMaxScenes);
  if (const auto n = m.get("obstacles")) {
    const auto [lo, hi] = readRange(r, *n);
    if (lo != std::floor(lo) || hi != std::floor(hi) || lo < 0 || hi > 1000)
      r.fail(*n, "expected [min, max] whole numbers from 0 to 1000");
    sp.min_obstacles = static_cast<long>(lo);
    sp.max_obstacles = static_cast<long>(hi);
  }
  if (const auto n = m.get("radius")) {
    std::tie(sp.min_radius, sp.max_radius) = readRange(r, *n);
    if (!(sp.min_radius > 0.0)) r.fail(*n, "radii must be > 0");
  }
  if (const auto n = m.get("lateral")) sp.lateral = r.number(*n, yaml::Domain::nonnegative);
  if (const auto n = m.get("along")) {
    std::tie(sp.along_lo, sp.along_hi) = readRange(r, *n);
    if (sp.along_lo < 0.0 || sp.along_hi > 1.0)
      r.fail(*n, "fractions of the start-target segment, within [0, 1]");
  }
  if (const auto n = m.get("margin")) sp.margin = r.number(*n, yaml::Domain::nonnegative);
  if (const auto n = m.get("attempts")) sp.attempts = r.integer(*n, 1, 1000000);
  if (const auto e = m.get("endpoints")) readEndpoints(r, *e, dof, sp);
  return sp;
}

double defaultSceneMargin(const YAML::Node& base, const Sweep::Impl& p) {
  double range = 0.0, tolerance = 0.0;
  for (const YAML::Node& o : p.loadOverlays()) {
    YAML::Node trial = YAML::Clone(base);
    mergeInto(trial, o);
    const AnyScenario sc = parseScenario(dumpYaml(trial), p.origin);
    std::visit([&](const auto& x) {
      // The obstacles' field: the tool point's (thesis arms) or the whole arm's (arms from files).
      if constexpr (std::is_same_v<std::decay_t<decltype(x)>, ChainScenario>) {
        if (x.repulsion.obstacles.enabled) range = std::max(range, x.repulsion.obstacles.range);
      } else {
        if (x.controller.repulsion.enabled) range = std::max(range, x.controller.repulsion.range);
      }
      tolerance = std::max(tolerance, x.tolerance);
    }, sc);
  }
  return range + tolerance;
}

void generateScenes(const yaml::Reader& r, const yaml::Value& s, const SceneSpec& sp,
                    const AnyScenario& base, Sweep::Impl& p) {
  const auto count = static_cast<std::size_t>(sp.count);
  p.scenes.resize(count);
  p.scene_edits.resize(count);
  std::vector<std::string> failures(count);
  const std::string scene_origin = fmt::format("{}: scenes", p.origin);
  auto draw = [&](const auto& ctx) {
    constexpr int N = std::decay_t<decltype(ctx.start_x)>::RowsAtCompileTime;
    parallelFor(0, count, p.threads, [&] { return YAML::Load(p.base_yaml); },
                [&](YAML::Node& base_node, std::size_t i) {  // scene i: stream (seed, scene, i)
                  std::string reason;
                  auto drawn = drawScene<N>(ctx, p.seed, i, base_node, scene_origin, reason);
                  if (drawn) {
                    p.scenes[i] = std::move(drawn->first);
                    p.scene_edits[i] = std::move(drawn->second);
                  } else {
                    failures[i] = reason.empty() ? "no valid scene" : reason;
                  }
                });
  };
  visitScenario(base, Overloaded{
      [&](const ChainScenario& bsc) { draw(chainContext(bsc, sp, p.margin, p.target_is_map)); },
      [&](const auto& bsc, auto dof) {
        constexpr int N = decltype(dof)::value;
        const Model<N> model = buildModel(bsc.arm);
        draw(thesisContext<N>(bsc, model, sp, p.margin, p.target_is_map));
      }});
  for (std::size_t i = 0; i < failures.size(); ++i)
    if (!failures[i].empty())
      r.fail(s, fmt::format("scene {}: no valid scene after {} attempts: {}", i, sp.attempts,
                            failures[i]));
}

}  // namespace impnav::sweep_detail
