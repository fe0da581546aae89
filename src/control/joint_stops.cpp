#include "impnav/control/joint_stops.hpp"

#include "impnav/model/chain_forward_dynamics.hpp"

namespace impnav {

JointLock makeJointLock(int dof) {
  JointLock l;
  l.Minv = ChainMat::Identity(dof, dof);
  l.Mc = ChainMat::Identity(dof, dof);
  l.qdd = ChainVec::Zero(dof);
  l.llt.compute(l.Mc);
  return l;
}

int projectOntoStops(const ChainMat& Minv, std::span<const int> side, ChainVec& v,
                     std::array<bool, kMaxChainJoints>& in) {
  const int n = static_cast<int>(v.size());
  // The active set A of stops that push: the impulse λ on A (v = v0 + M⁻¹ E_A λ) that makes
  // v_A = 0; a stop whose λ would pull (its sign not against its side) leaves A, a stop joint
  // left moving outward joins it (the small complementarity problem of a plastic impact).
  const ChainVec v0 = v;
  std::array<int, kMaxChainJoints> active{};
  auto sideOf = [&](int i) { return side[static_cast<std::size_t>(i)]; };
  for (int i = 0; i < n; ++i) in[static_cast<std::size_t>(i)] = sideOf(i) * v0[i] > 0.0;
  ChainMat S(n, n);
  ChainVec lambda(n), rhs(n);
  int m = 0;
  for (int iteration = 0; iteration < 4 * n; ++iteration) {
    m = 0;
    for (int i = 0; i < n; ++i)
      if (in[static_cast<std::size_t>(i)]) active[static_cast<std::size_t>(m++)] = i;
    v = v0;
    if (m > 0) {
      for (int a = 0; a < m; ++a) {
        rhs[a] = -v0[active[static_cast<std::size_t>(a)]];
        for (int b = 0; b < m; ++b)
          S(a, b) = Minv(active[static_cast<std::size_t>(a)], active[static_cast<std::size_t>(b)]);
      }
      lambda.head(m) = S.topLeftCorner(m, m).ldlt().solve(rhs.head(m));
      for (int a = 0; a < m; ++a) v += Minv.col(active[static_cast<std::size_t>(a)]) * lambda[a];
    }
    // the most pulling stop leaves; else a stop joint moving outward joins; else done
    int worst = -1;
    double worst_pull = 0.0;
    for (int a = 0; a < m; ++a) {
      const int i = active[static_cast<std::size_t>(a)];
      const double pull = sideOf(i) * lambda[a];  // > 0: the impulse pulls the joint outward
      if (pull > worst_pull) {
        worst_pull = pull;
        worst = i;
      }
    }
    if (worst >= 0) {
      in[static_cast<std::size_t>(worst)] = false;
      continue;
    }
    int joins = -1;
    for (int i = 0; i < n && joins < 0; ++i)
      if (!in[static_cast<std::size_t>(i)] && sideOf(i) * v[i] > 1e-12) joins = i;
    if (joins < 0) break;
    in[static_cast<std::size_t>(joins)] = true;
  }
  m = 0;
  for (int i = 0; i < n; ++i) m += in[static_cast<std::size_t>(i)] ? 1 : 0;
  return m;
}

void lockJoints(const ChainData& m, std::span<const int> joints, JointLock& lock) {
  const Eigen::Index n = m.M.rows();
  lock.locked.fill(false);
  lock.count = 0;
  for (int i : joints) {
    if (i < 0 || i >= n || lock.locked[static_cast<std::size_t>(i)]) continue;
    lock.locked[static_cast<std::size_t>(i)] = true;
    ++lock.count;
  }
  if (lock.count == 0) return;
  lock.Mc = m.M;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!lock.locked[static_cast<std::size_t>(i)]) continue;
    lock.Mc.row(i).setZero();
    lock.Mc.col(i).setZero();
    lock.Mc(i, i) = 1.0;
  }
  lock.llt.compute(lock.Mc);
}

bool lockJointStops(const Chain& chain, const ChainData& m, const ChainVec& q, const ChainVec& qd,
                    const ChainVec& tau, JointLock& lock) {
  const int n = chain.dof;
  lock.count = 0;
  std::array<int, kMaxChainJoints> side{};
  bool any = false;
  for (int i = 0; i < n; ++i) {
    const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
    int s = q[i] >= j.q_max ? 1 : (q[i] <= j.q_min ? -1 : 0);
    if (s * qd[i] < -1e-9) s = 0;  // moving off its stop
    side[static_cast<std::size_t>(i)] = s;
    any = any || s != 0;
  }
  if (!any) return false;
  // the free model's acceleration under τ, and M⁻¹
  chainFriction(chain, qd, lock.qdd);
  lock.qdd = tau - m.bias - lock.qdd;
  m.llt.solveInPlace(lock.qdd);
  lock.Minv.setIdentity(n, n);
  m.llt.solveInPlace(lock.Minv);
  std::array<bool, kMaxChainJoints> in{};
  if (projectOntoStops(lock.Minv, std::span<const int>(side.data(), static_cast<std::size_t>(n)),
                       lock.qdd, in) == 0)
    return false;
  std::array<int, kMaxChainJoints> joints{};
  int count = 0;
  for (int i = 0; i < n; ++i)
    if (in[static_cast<std::size_t>(i)]) joints[static_cast<std::size_t>(count++)] = i;
  lockJoints(m, std::span<const int>(joints.data(), static_cast<std::size_t>(count)), lock);
  return true;
}

}  // namespace impnav
