// Fills KdlChainSpec (orocos/kdl_chain.hpp) from impnav's models and registers the KDL benchmarks
// (orocos/kdl_bench.cpp, compiled apart). Only built when Orocos KDL is found.
#ifdef IMPNAV_BENCH_KDL

#include "bench_arms.hpp"
#include "impnav/model/arm_terms.hpp"
#include "orocos/kdl_chain.hpp"

namespace impnav::bench {
namespace {

std::array<double, 9> rowMajor(const Mat3& R) {
  std::array<double, 9> a{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) a[r * 3 + c] = R(r, c);
  return a;
}

template <int N>
KdlChainSpec specOf(const char* name, const Model<N>& m, const Vec<N>& q, const Vec<N>& qd) {
  KdlChainSpec s;
  s.name = name;
  s.dof = N;
  for (int i = 0; i < N; ++i) {
    auto& j = s.joints[i];
    j.rotation = rowMajor(m.joint_rotation[i]);
    j.origin = {m.joint_origin[i].x(), m.joint_origin[i].y(), m.joint_origin[i].z()};
    j.mass = m.body_mass[i];
    j.com = {m.body_com[i].x(), m.body_com[i].y(), m.body_com[i].z()};
    j.inertia = rowMajor(m.body_inertia[i]);
  }
  s.tool = {m.tool.x(), m.tool.y(), m.tool.z()};
  s.gravity = {m.gravity.x(), m.gravity.y(), m.gravity.z()};
  ArmTerms<N> t;
  computeArmTermsGeneric(m, q, qd, t);
  for (int r = 0; r < N; ++r) {
    s.q[r] = q[r];
    s.qd[r] = qd[r];
    s.coriolis[r] = t.coriolis[r];
    s.gravity_torque[r] = t.gravity[r];
    for (int c = 0; c < N; ++c) {
      s.M[r * N + c] = t.M(r, c);
      s.J[r * N + c] = t.J(r, c);
    }
  }
  return s;
}

const bool kRegistered = [] {
  registerKdlBenchmarks(specOf<3>("elbow3", buildModel(elbow3BenchParameters()), kElbow3Q,
                                  kElbow3Qd));
  registerKdlBenchmarks(specOf<2>("planar2", buildModel(planar2BenchParameters()), kPlanar2Q,
                                  kPlanar2Qd));
  return true;
}();

}  // namespace
}  // namespace impnav::bench

#endif  // IMPNAV_BENCH_KDL
