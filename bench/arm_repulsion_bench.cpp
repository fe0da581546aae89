// Whole-arm repulsion (control/arm_repulsion.hpp) on the bundled Panda (12 collision capsules).
//
//   BM_ControlStep_panda_10boxes   the whole control step: chainImpedanceTorque (kinematics, M,
//                                  bias, Λ, null space) + armRepulsionTorque with 10 boxes near
//                                  the arm (each 2–4 cm from a link, inside R = 5 cm) and
//                                  self-collision on
//   BM_ControlStep_panda_boxes/N   the whole step with N such boxes (cost vs obstacles)
//   BM_ControlStep_panda_shapes/S  the whole step with the first S of the Panda's shapes, 10 boxes
//   BM_ArmRepulsion_panda_boxes/N  the repulsion alone against N such boxes (cost vs obstacles)
//   BM_ArmRepulsion_panda_far/N    N boxes all 10–60 cm from the arm, beyond R (broad phase only)
//   BM_ArmRepulsion_panda_shapes/S the first S of the Panda's shapes, 10 boxes (cost vs shapes)
//   BM_ControlStep_ur5e_self       the whole step of the bundled UR5e (capsules and wrist 3's
//                                  cylinder), self-collision only (no obstacle)
//   BM_ControlStep_ur5e_10cylinders the same among 10 cylinders near the arm (2–4 cm from a link)
//
// The boxes are placed once, from a fixed seed: each beside a random link capsule, on a random
// side, 2–4 cm from it, random size and orientation. Setup checks that every box is in range of
// the arm (else the benchmark reports an error).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/control/chain_impedance.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"

namespace impnav::bench {
namespace {

ChainVec pandaQ() {
  ChainVec q(7);
  q << 0.1, -0.785, 0.2, -2.356, 0.3, 1.571, 0.785;
  return q;
}
ChainVec pandaQd() {
  ChainVec qd(7);
  qd << 0.3, -0.2, 0.4, 0.1, -0.5, 0.2, 0.6;
  return qd;
}

ChainVec ur5eQ() {
  ChainVec q(6);
  q << 0.2, -1.2, 1.4, -1.6, -1.5, 0.3;
  return q;
}
ChainVec ur5eQd() {
  ChainVec qd(6);
  qd << 0.3, -0.2, 0.4, 0.1, -0.5, 0.2;
  return qd;
}

// n boxes (or cylinders), each at `gap` in [lo, hi] from a random moving link shape of the arm
// at q, and farther than `others` from every shape.
std::vector<geometry::MovingShape> boxesNear(const Chain& arm, const ChainVec& q, int n, double lo,
                                             double hi, double others, unsigned seed = 11,
                                             bool cylinders = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ChainData kin = makeChainData(arm);
  chainKinematics(arm, kin, q);
  std::vector<geometry::MovingShape> out;
  while (static_cast<int>(out.size()) < n) {
    const auto i = static_cast<std::size_t>((u(rng) + 1.0) * 0.5 * static_cast<double>(arm.shapes.size() - 1) + 0.5);
    const ChainShape& s = arm.shapes[i];
    if (s.body < 0) continue;
    const geometry::Shape link = geometry::posed(linkShapeOf(s), bodyPose(kin, s.body));
    const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
    const double gap = lo + (hi - lo) * (u(rng) + 1.0) * 0.5;
    geometry::Box b{Vec3::Zero(), Vec3(0.05 + 0.1 * (u(rng) + 1), 0.05 + 0.1 * (u(rng) + 1), 0.02),
                    Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix()};
    const Vec3 c = bodyPose(kin, s.body).apply(s.origin);
    double a = 0.0, z = 2.0;  // bisect the distance along dir
    for (int it = 0; it < 100; ++it) {
      const double mid = 0.5 * (a + z);
      b.center = c + mid * dir;
      (geometry::signedDistance(link, b).distance < gap ? a : z) = mid;
    }
    b.center = c + z * dir;
    geometry::Shape ob = b;
    if (cylinders) {  // the same placement for a cylinder of the box's footprint
      geometry::Cylinder cyl{c, b.rotation.col(0), 0.5 * b.size.x(), 0.25 * b.size.y()};
      a = 0.0;
      z = 2.0;
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (a + z);
        cyl.center = c + mid * dir;
        (geometry::signedDistance(link, cyl).distance < gap ? a : z) = mid;
      }
      cyl.center = c + z * dir;
      ob = cyl;
    }
    // keep it only if it does not touch another shape
    bool clear = true;
    for (const ChainShape& t : arm.shapes)
      clear = clear && geometry::signedDistance(geometry::posed(linkShapeOf(t), bodyPose(kin, t.body)), ob)
                               .distance > others;
    if (clear) out.push_back({ob, Vec3::Zero()});
  }
  return out;
}

ArmRepulsionParams benchParams() {
  ArmRepulsionParams p;
  p.obstacles = {true, 5000.0, 0.05, 10.0};
  p.self = {true, 5000.0, 0.03, 10.0};
  return p;
}

// The whole control step of `arm` among `obs` (at least `min_pairs` pairs in range at setup).
void controlStep(benchmark::State& state, const Chain& arm,
                 const std::vector<geometry::MovingShape>& obs, std::size_t min_pairs,
                 const ChainVec& q = pandaQ(), const ChainVec& qd = pandaQd()) {
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, obs.size());
  ArmRepulsionData rep = makeArmRepulsionData(arm, model);
  ChainImpedanceData imp = makeChainImpedanceData(arm);
  const ChainImpedanceParams ip;
  ChainTarget target;
  target.position = Vec3(0.45, 0.1, 0.4);
  const ArmRepulsionParams p = benchParams();
  chainImpedanceTorque(arm, ip, imp, q, qd, target);
  armRepulsionTorque(arm, model, p, rep, imp.model, qd, obs, 0.0);
  if (rep.contact_count < min_pairs) state.SkipWithError("fewer pairs in range than expected");
  ChainVec tau(arm.dof);
  for (auto _ : state) {
    benchmark::DoNotOptimize(q);
    chainImpedanceTorque(arm, ip, imp, q, qd, target);
    armRepulsionTorque(arm, model, p, rep, imp.model, qd, obs, 0.0);
    tau = imp.tau + rep.tau;
    benchmark::DoNotOptimize(tau);
  }
  state.counters["pairs_in_range"] = static_cast<double>(rep.contact_count);
}

void BM_ControlStep_panda_10boxes(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  controlStep(state, arm, boxesNear(arm, pandaQ(), 10, 0.02, 0.04, 0.01), 10);
}
BENCHMARK(BM_ControlStep_panda_10boxes);

// The whole step against the number of boxes near the arm (the same placement as above).
void BM_ControlStep_panda_boxes(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  const int n = static_cast<int>(state.range(0));
  controlStep(state, arm, boxesNear(arm, pandaQ(), n, 0.02, 0.04, 0.01),
              static_cast<std::size_t>(n));
}
BENCHMARK(BM_ControlStep_panda_boxes)->Arg(0)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50);

// The whole step against the number of link shapes: the first S of the Panda's 12, 10 boxes.
void BM_ControlStep_panda_shapes(benchmark::State& state) {
  const Chain full = loadBundledArm("panda");
  const auto obs = boxesNear(full, pandaQ(), 10, 0.02, 0.04, 0.01);
  Chain arm = full;
  arm.shapes.resize(static_cast<std::size_t>(state.range(0)));
  controlStep(state, arm, obs, 1);
}
BENCHMARK(BM_ControlStep_panda_shapes)->Arg(3)->Arg(6)->Arg(9)->Arg(12);

// The UR5e: its wrist 3 is a cylinder, so its self pairs with the other links' capsules and the
// cylinder obstacles are capsule–cylinder pairs.
void BM_ControlStep_ur5e_self(benchmark::State& state) {
  const Chain arm = loadBundledArm("ur5e");
  controlStep(state, arm, {}, 0, ur5eQ(), ur5eQd());
}
BENCHMARK(BM_ControlStep_ur5e_self);

void BM_ControlStep_ur5e_10cylinders(benchmark::State& state) {
  const Chain arm = loadBundledArm("ur5e");
  controlStep(state, arm, boxesNear(arm, ur5eQ(), 10, 0.02, 0.04, 0.01, 11, true), 10, ur5eQ(),
              ur5eQd());
}
BENCHMARK(BM_ControlStep_ur5e_10cylinders);

void repulsionOnly(benchmark::State& state, const Chain& arm,
                   const std::vector<geometry::MovingShape>& obs, bool expect_contacts) {
  const ChainVec q = pandaQ(), qd = pandaQd();
  const ArmRepulsionModel model = makeArmRepulsionModel(arm, obs.size());
  ArmRepulsionData rep = makeArmRepulsionData(arm, model);
  ChainImpedanceData imp = makeChainImpedanceData(arm);
  ChainTarget target;
  chainImpedanceTorque(arm, ChainImpedanceParams{}, imp, q, qd, target);
  ArmRepulsionParams p = benchParams();
  p.self.enabled = false;
  armRepulsionTorque(arm, model, p, rep, imp.model, qd, obs, 0.0);
  if (expect_contacts != (rep.contact_count > 0) && !obs.empty())
    state.SkipWithError("the boxes are not where they should be");
  for (auto _ : state) {
    armRepulsionTorque(arm, model, p, rep, imp.model, qd, obs, 0.0);
    benchmark::DoNotOptimize(rep.tau);
  }
  state.counters["pairs_in_range"] = static_cast<double>(rep.contact_count);
}

void BM_ArmRepulsion_panda_boxes(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  repulsionOnly(state, arm, boxesNear(arm, pandaQ(), static_cast<int>(state.range(0)), 0.02, 0.04, 0.01),
                true);
}
BENCHMARK(BM_ArmRepulsion_panda_boxes)->Arg(0)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)->Arg(50);

void BM_ArmRepulsion_panda_far(benchmark::State& state) {
  const Chain arm = loadBundledArm("panda");
  repulsionOnly(state, arm, boxesNear(arm, pandaQ(), static_cast<int>(state.range(0)), 0.1, 0.6, 0.1),
                false);
}
BENCHMARK(BM_ArmRepulsion_panda_far)->Arg(10)->Arg(50);

void BM_ArmRepulsion_panda_shapes(benchmark::State& state) {
  const Chain full = loadBundledArm("panda");
  const auto obs = boxesNear(full, pandaQ(), 10, 0.02, 0.04, 0.01);
  Chain arm = full;
  arm.shapes.resize(static_cast<std::size_t>(state.range(0)));
  repulsionOnly(state, arm, obs, true);
}
BENCHMARK(BM_ArmRepulsion_panda_shapes)->Arg(3)->Arg(6)->Arg(9)->Arg(12);

}  // namespace
}  // namespace impnav::bench
