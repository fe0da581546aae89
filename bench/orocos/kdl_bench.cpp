// Orocos KDL 1.5 computing M, C q̇, G (ChainDynParam) and the tool Jacobian
// (ChainJntToJacSolver) for the same chain as impnav, registered into impnav_bench.
//
// Built apart (bench/CMakeLists.txt): -DEIGEN_MAX_ALIGN_BYTES=16, no -march=native, and no
// impnav header (kdl_chain.hpp passes plain arrays).
//
// The chain: KDL puts a segment's joint at its root and its inertia in its tip frame, so each
// impnav joint i becomes a fixed segment to frame i's origin and orientation at q = 0, then a
// RotZ segment with an identity tip that carries body i in frame i; a last fixed segment goes to
// the tool point, which is where the Jacobian is taken.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include "kdl_chain.hpp"

namespace impnav::bench {
namespace {

KDL::Chain makeChain(const KdlChainSpec& s) {
  KDL::Chain chain;
  for (int i = 0; i < s.dof; ++i) {
    const auto& j = s.joints[i];
    const auto& r = j.rotation;
    const KDL::Rotation R(r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8]);
    const KDL::Vector origin(j.origin[0], j.origin[1], j.origin[2]);
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), KDL::Frame(R, origin)));
    const auto& I = j.inertia;
    const KDL::RigidBodyInertia body(j.mass, KDL::Vector(j.com[0], j.com[1], j.com[2]),
                                     KDL::RotationalInertia(I[0], I[4], I[8], I[1], I[2], I[5]));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::Identity(), body));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                KDL::Frame(KDL::Vector(s.tool[0], s.tool[1], s.tool[2]))));
  return chain;
}

// One arm in KDL, with its solvers and workspaces (allocated once, here).
struct KdlArm {
  explicit KdlArm(const KdlChainSpec& s)
      : spec(s),
        chain(makeChain(s)),
        dyn(chain, KDL::Vector(s.gravity[0], s.gravity[1], s.gravity[2])),
        jac_solver(chain),
        q(s.dof), qd(s.dof), coriolis(s.dof), gravity(s.dof), M(s.dof), J(s.dof) {
    for (int i = 0; i < s.dof; ++i) {
      q(i) = s.q[i];
      qd(i) = s.qd[i];
    }
  }

  // Largest relative difference of M, C q̇, G, J against impnav's values in the spec.
  double check() {
    dyn.JntToMass(q, M);
    dyn.JntToCoriolis(q, qd, coriolis);
    dyn.JntToGravity(q, gravity);
    jac_solver.JntToJac(q, J);
    const int n = spec.dof;
    double worst = 0.0;
    auto rel = [&](double a, double b, double scale) {
      worst = std::max(worst, std::abs(a - b) / std::max(scale, 1e-12));
    };
    double sM = 0.0, sC = 0.0, sG = 0.0, sJ = 0.0;
    for (int i = 0; i < n * n; ++i) {
      sM = std::max(sM, std::abs(spec.M[i]));
      sJ = std::max(sJ, std::abs(spec.J[i]));
    }
    for (int i = 0; i < n; ++i) {
      sC = std::max(sC, std::abs(spec.coriolis[i]));
      sG = std::max(sG, std::abs(spec.gravity_torque[i]));
    }
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        rel(M(r, c), spec.M[r * n + c], sM);
        rel(J(r, c), spec.J[r * n + c], sJ);  // rows 0..n-1: linear velocity
      }
      rel(coriolis(r), spec.coriolis[r], sC);
      rel(gravity(r), spec.gravity_torque[r], sG);
    }
    return worst;
  }

  KdlChainSpec spec;
  KDL::Chain chain;
  KDL::ChainDynParam dyn;
  KDL::ChainJntToJacSolver jac_solver;
  KDL::JntArray q, qd, coriolis, gravity;
  KDL::JntSpaceInertiaMatrix M;
  KDL::Jacobian J;
};

enum class Part { all, mass, coriolis, gravity, jacobian };

void run(benchmark::State& state, const KdlChainSpec& spec, Part part) {
  KdlArm arm(spec);
  const double err = arm.check();
  if (!(err < 1e-9)) {
    char msg[96];
    std::snprintf(msg, sizeof(msg),
                  "KDL differs from impnav by %.3g (relative): not the same chain", err);
    state.SkipWithError(msg);
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(arm.q.data.data());
    const bool all = part == Part::all;
    if (all || part == Part::mass) arm.dyn.JntToMass(arm.q, arm.M);
    if (all || part == Part::coriolis) arm.dyn.JntToCoriolis(arm.q, arm.qd, arm.coriolis);
    if (all || part == Part::gravity) arm.dyn.JntToGravity(arm.q, arm.gravity);
    if (all || part == Part::jacobian) arm.jac_solver.JntToJac(arm.q, arm.J);
    benchmark::ClobberMemory();
  }
  char label[64];
  std::snprintf(label, sizeof(label), "matches impnav to %.1e", err);
  state.SetLabel(label);
}

}  // namespace

void registerKdlBenchmarks(const KdlChainSpec& spec) {
  const std::string base = std::string("BM_KDL_") + spec.name;
  const struct {
    const char* suffix;
    Part part;
  } parts[] = {{"_MCGJ", Part::all},
               {"_Mass", Part::mass},
               {"_Coriolis", Part::coriolis},
               {"_Gravity", Part::gravity},
               {"_Jacobian", Part::jacobian}};
  for (const auto& p : parts) {
    const Part part = p.part;
    benchmark::RegisterBenchmark((base + p.suffix).c_str(),
                                 [spec, part](benchmark::State& st) { run(st, spec, part); });
  }
}

}  // namespace impnav::bench
