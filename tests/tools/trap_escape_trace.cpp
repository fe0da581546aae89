// One trap-family scene (bench/trap_families.hpp) with the escape on, step by step through the
// scenario path (chainControl / chainAdvance, as simulate() runs it): every `every`-th step in
// [T0, T1] the mode and episode kind, the closest link and its clearance, the navigation's force
// (a tool episode: |F_s| [m/s^2]; a link episode: the held point's speed |J_p q̇| [m/s],
// the held link's direction mass m [kg] and |τ_nav| [N m]), the task inertia Λ's largest eigenvalue [kg] and the damping λ², the commanded
// torque against the effort limits (largest |τ_i|/limit_i), the joint speed |q̇| [rad/s] and the
// largest |q̇_i|/velocity_limit_i, and the arm's kinetic energy ½ q̇ᵀ M q̇ [J].
// docs/trap-escape.md ("Collisions") reads the flailing seeds with it.
//
//   cmake --build --preset ci --target impnav_trap_escape_trace
//   build/ci/tests/impnav_trap_escape_trace ARM FAMILY SEED [EVERY=20] [T0=0] [T1=inf] [OPTIONS]
// OPTIONS, joined by '+': contacts (each obstacle pair's separating accelerations, below),
// pairs (every pair in range, self pairs too: what each part of the command gives its distance,
// its own repulsion and the other pairs' apart; tests/support/pair_accelerations.hpp), stacked
// (ArmRepulsionParams::coupling stacked).
// (IMPNAV_STOP_MODEL=1 / 0 in the environment: the controller's model with / without the joint
// stops, control/joint_stops.hpp.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "impnav/bench/trap_families.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_rnea.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/pair_accelerations.hpp"

using namespace impnav;
using namespace impnav::bench;

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: impnav_trap_escape_trace ARM FAMILY SEED [EVERY=20] [T0=0] [T1=inf] [contacts]\n");
    return 2;
  }
  const TrapArm arm = makeTrapArm(argv[1]);
  const TrapScene scene = makeTrapScene(arm, trapFamilyFrom(argv[2]), std::strtoull(argv[3], nullptr, 10));
  if (!scene.valid) {
    std::fprintf(stderr, "no valid scene for that seed\n");
    return 1;
  }
  const int every = argc > 4 ? std::max(1, std::atoi(argv[4])) : 20;
  const double t0 = argc > 5 ? std::atof(argv[5]) : 0.0;
  const double t1 = argc > 6 ? std::atof(argv[6]) : std::numeric_limits<double>::infinity();
  const std::string options = argc > 7 ? argv[7] : "";
  const bool contacts = options.find("contacts") != std::string::npos;
  const bool pairs = options.find("pairs") != std::string::npos;
  ChainScenario sc = withEscape(scene.scenario, true);
  if (options.find("stacked") != std::string::npos) sc.repulsion.coupling = PairCoupling::stacked;
  testsupport::PairHistory history;
  // IMPNAV_STOP_MODEL=1 / 0: the controller's model with / without the joint stops
  // (ChainScenario::stop_model; else its default)
  if (const char* e = std::getenv("IMPNAV_STOP_MODEL")) sc.stop_model = std::string(e) == "1";
  // IMPNAV_JOINT_LIMITS=1 / 0: the joint-limit repulsion on / off (ChainScenario::
  // joint_limit_repulsion, default gains; else its default)
  if (const char* e = std::getenv("IMPNAV_JOINT_LIMITS"))
    sc.joint_limit_repulsion.enabled = std::string(e) == "1";
  const Chain& chain = *sc.chain;
  const int n = chain.dof;
  ChainLoop l = makeChainLoop(sc);
  ChainStepRecord rec;
  ChainJacobian J = ChainJacobian::Zero(3, n);
  ChainVec Minv_tau = ChainVec::Zero(n);
  ChainData d2 = makeChainData(chain);
  ChainVec qd_before = ChainVec::Zero(n);
  double energy_now = 0.0, half_mdot_now = 0.0;
  ChainJacobian Jc = ChainJacobian::Zero(3, n);
  Vec3 nc = Vec3::Zero();
  bool check = false;
  ChainVec q2 = ChainVec::Zero(n);
  ChainJacobian J2 = ChainJacobian::Zero(3, n);
  std::vector<double> last_vsep(chain.shapes.size(), 0.0);
  std::vector<Vec3> last_point(chain.shapes.size(), Vec3::Zero()), last_pv(chain.shapes.size(), Vec3::Zero());
  std::vector<long> last_shape_k(chain.shapes.size(), -2);
  const long steps = std::lround(sc.duration / sc.dt);
  double min_clear = 1e9, max_qd = 0.0, max_energy = 0.0, last_energy = 0.0;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * sc.dt;
    chainControl(sc, l, t, rec);
    const ChainImpedanceData& c = l.control;
    const ArmNavigationState& nv = l.navigation;
    double sat = 0.0, vel = 0.0;
    for (int i = 0; i < n; ++i) {
      const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
      sat = std::max(sat, std::abs(l.commanded[i]) / j.effort_limit);
      vel = std::max(vel, std::abs(l.qd[i]) / j.velocity_limit);
    }
    const double energy = 0.5 * l.qd.dot(c.model.M * l.qd);
    // the power of the command's parts (bias compensation left out) and of the whole
    // τ − bias (what M q̈ gets): their difference to the measured rate is ½ q̇ᵀ Ṁ q̇ = q̇ᵀ C q̇
    const double parts = l.qd.dot(c.tau_task + c.tau_null + c.tau_limits + l.arm_data.tau +
                                  l.navigation.tau);
    // the work of the Coriolis/centrifugal compensation, q̇ᵀ C q̇ = q̇ᵀ (bias(q, q̇) − bias(q, 0))
    chainKinematics(chain, d2, l.q);
    chainBias(chain, d2, ChainVec::Zero(n));
    const double coriolis = l.qd.dot(c.model.bias - d2.bias);
    // ½ q̇ᵀ Ṁ q̇ by central differences along q̇ (equals q̇ᵀ C q̇ for a consistent model)
    double half_mdot = 0.0;
    {
      const double h = 1e-6;
      q2 = l.q + h * l.qd;
      chainKinematics(chain, d2, q2);
      chainMassMatrix(chain, d2);
      half_mdot = 0.5 * l.qd.dot(d2.M * l.qd);
      q2 = l.q - h * l.qd;
      chainKinematics(chain, d2, q2);
      chainMassMatrix(chain, d2);
      half_mdot = (half_mdot - 0.5 * l.qd.dot(d2.M * l.qd)) / (2 * h);
    }
    energy_now = energy;
    half_mdot_now = half_mdot;
    const double dE = k > 0 ? (energy - last_energy) / sc.dt : 0.0;
    last_energy = energy;
    min_clear = std::min(min_clear, l.arm_data.clearance);
    max_qd = std::max(max_qd, l.qd.norm());
    max_energy = std::max(max_energy, energy);
    const bool print = (k % every == 0 || (k + 1) % every == 0) && t >= t0 && t <= t1;
    if (print) {
      double lam_max = 0.0;
      if (c.pose_task)
        lam_max = Eigen::SelfAdjointEigenSolver<Mat6>(c.pose.Lambda).eigenvalues().maxCoeff();
      else
        lam_max = Eigen::SelfAdjointEigenSolver<Mat3>(c.Lambda).eigenvalues().maxCoeff();
      const bool navigating = nv.nav.mode == ControlMode::navigation;
      std::printf("t %6.3f %-4s clear %8.4f (%s) |x-xd| %.3f |xdot| %.3f", t,
                  navigating ? toString(nv.kind) : "imp", l.arm_data.clearance,
                  l.arm_data.closest_shape >= 0
                      ? chain.shapes[static_cast<std::size_t>(l.arm_data.closest_shape)].link.c_str()
                      : "-",
                  (c.x - sc.target.positionAt(t)).norm(), c.xdot.norm());
      if (navigating && nv.kind == ArmTrap::tool)
        std::printf(" |Fs| %.2f", nv.tool_force.norm());
      if (navigating && nv.kind == ArmTrap::link) {
        const double a = nv.g.dot(nv.Minv_g);
        std::printf(" held %s |v_p| %.3f a %.2e m %.1f |tau_nav| %.1f",
                    chain.shapes[static_cast<std::size_t>(std::max(0, nv.shape))].link.c_str(),
                    (nv.J * l.qd).norm(), a,
                    a > 0.0 ? nv.tau.norm() / (l.nav_params.law.gain * nv.g.norm()) : 0.0,
                    nv.tau.norm());
      }
      // the power each part of the command puts into the arm, q̇ᵀ τ_part [W] (with the bias
      // compensated exactly the kinetic energy changes by their sum)
      std::printf(" P: task %.2f null %.2f lim %.2f rep %.2f nav %.2f W", l.qd.dot(c.tau_task),
                  l.qd.dot(c.tau_null), l.qd.dot(c.tau_limits), l.qd.dot(l.arm_data.tau),
                  l.qd.dot(l.navigation.tau));
      std::printf(" sum %.2f Coriolis %.2f ½q̇ᵀṀq̇ %.2f dE/dt %.2f W", parts, coriolis, half_mdot, dE);
      std::printf(" rev %d | Lmax %.1f l2 %.1e | |F| %.2f |tau_task| %.1f |tau_rep| %.1f | cmd/lim %.2f | |qd| %.2f qd/vlim %.2f | E %.2f J\n",
                  nv.reversals, lam_max, c.lambda2, c.pose_task ? c.pose.F.norm() : c.F.norm(),
                  c.tau_task.norm(), l.arm_data.tau.norm(), sat, l.qd.norm(), vel, energy);
      if (c.locked) {  // the joints the controller's model holds on their stops (joint_stops.hpp)
        std::printf("    locked:");
        for (int i = 0; i < n; ++i)
          if (l.lock.locked[static_cast<std::size_t>(i)]) std::printf(" joint %d", i + 1);
        std::printf("\n");
      }
      // each obstacle pair in range: its distance r, force f, mass m, its separating speed and the
      // separating acceleration each part of the command gives it (n_out · J_p M⁻¹ τ_part)
      for (std::size_t i = 0; contacts && i < l.arm_data.contact_count; ++i) {
        const ArmContact& ct = l.arm_data.contacts[i];
        if (ct.self) continue;
        chainPointJacobian(chain, c.model, chain.shapes[static_cast<std::size_t>(ct.shape)].body,
                           ct.point, J);
        const Vec3 out_n = -ct.normal;
        auto acc = [&](const ChainVec& tau) {
          Minv_tau = tau;
          c.model.llt.solveInPlace(Minv_tau);
          return out_n.dot(J * Minv_tau);
        };
        const ChainVec imp = c.tau_task + c.tau_null + c.tau_limits;
        const double vsep = out_n.dot(J * l.qd);
        // the point's own acceleration along the normal at q̈ = 0 (J̇p q̇, the point fixed in its
        // body; central differences along q̇)
        const int body = chain.shapes[static_cast<std::size_t>(ct.shape)].body;
        const Vec3 local = c.model.R[static_cast<std::size_t>(body)].transpose() *
                           (ct.point - c.model.p[static_cast<std::size_t>(body)]);
        auto Jv = [&](double h) {
          q2 = l.q + h * l.qd;
          chainKinematics(chain, d2, q2);
          const Vec3 pt = d2.p[static_cast<std::size_t>(body)] + d2.R[static_cast<std::size_t>(body)] * local;
          chainPointJacobian(chain, d2, body, pt, J2);
          return Vec3(J2 * l.qd);
        };
        const double h = 1e-6;
        const double drift = out_n.dot(Jv(h) - Jv(-h)) / (2 * h);
        // the pair's measured separating acceleration since the last step (the same pair)
        const auto u = static_cast<std::size_t>(ct.shape);
        const double measured = last_shape_k[u] == k - 1 ? (vsep - last_vsep[u]) / sc.dt : 0.0;
        last_vsep[u] = vsep;
        // how fast the witness point slides over its link (its motion less the material point's)
        const double slide = measured != 0.0 ? ((ct.point - last_point[u]) / sc.dt - last_pv[u]).norm() : 0.0;
        last_point[u] = ct.point;
        last_pv[u] = J * l.qd;
        last_shape_k[u] = k;
        if (i == 0) {
          Jc = J;
          nc = out_n;
          check = true;
        }
        std::printf("    %s r %.4f f %.1f m %.2f vsep %.3f | acc: rep %.1f nav %.1f task+null %.1f, "
                    "drift %.1f, measured %.1f, slide %.2f m/s\n",
                    chain.shapes[u].link.c_str(), ct.distance, ct.force, ct.mass, vsep,
                    acc(l.arm_data.tau), acc(l.navigation.tau), acc(imp), drift, measured, slide);
      }
    }
    if (k == steps) break;
    qd_before = l.qd;
    ChainVec minv_rep = l.arm_data.tau, minv_nav = l.navigation.tau,
             minv_imp = c.tau_task + c.tau_null + c.tau_limits;
    c.model.llt.solveInPlace(minv_rep);
    c.model.llt.solveInPlace(minv_nav);
    c.model.llt.solveInPlace(minv_imp);
    chainAdvance(sc, l);
    testsupport::printPairAccelerations(chain, l.arm_data, minv_rep, minv_imp, minv_nav, l.qdd,
                                        history, k, sc.dt, pairs && print);
    if (print && contacts) {
      std::printf("    qdd");
      for (int i = 0; i < n; ++i) std::printf(" %.1f", l.qdd[i]);
      std::printf("  qd");
      for (int i = 0; i < n; ++i) std::printf(" %.3f", l.qd[i]);
      std::printf("  ½ q̈ᵀMq̈ dt %.2f W, q̇ᵀ M q̈ %.3f, q̇ᵀ(τ − bias) %.3f, |M - LLᵀ| %.2e\n",
                  0.5 * l.qdd.dot(l.control.model.M * l.qdd) * sc.dt, qd_before.dot(l.control.model.M * l.qdd),
                  qd_before.dot(l.tau - l.control.model.bias),
                  (l.control.model.llt.reconstructedMatrix() - l.control.model.M).norm());
      chainKinematics(chain, d2, l.q);
      chainMassMatrix(chain, d2);
      std::printf("    |Δq̇ − q̈ dt| %.2e  E_new − E %.5f J vs predicted %.5f J\n",
                  (l.qd - qd_before - l.qdd * sc.dt).norm(), 0.5 * l.qd.dot(d2.M * l.qd) - energy_now,
                  sc.dt * (qd_before.dot(l.control.model.M * l.qdd) + half_mdot_now));
    }
    if (check) {
      std::printf("    first pair: n · Jp q̈ of the plant %.2f\n", nc.dot(Jc * l.qdd));
      check = false;
    }
    if (!l.q.allFinite() || !l.qd.allFinite()) {
      std::printf("t %.3f: the state is not finite\n", t);
      break;
    }
    const ChainVec qd_free = l.qd;
    const bool stopped = sc.joint_stops && applyJointStops(chain, l.plant, l.q, l.qd);
    if (print && contacts && stopped) {
      std::printf("    joint stop acted, on a stop:");
      for (int i = 0; i < n; ++i) {
        const ChainJoint& j = chain.joints[static_cast<std::size_t>(i)];
        if (l.q[i] >= j.q_max || l.q[i] <= j.q_min)
          std::printf(" joint %d (q %.4f, q̇ %.4f -> %.4f)", i + 1, l.q[i], qd_free[i], l.qd[i]);
      }
      chainKinematics(chain, d2, l.q);
      chainMassMatrix(chain, d2);
      std::printf("; kinetic energy %.5f -> %.5f J\n", 0.5 * qd_free.dot(d2.M * qd_free),
                  0.5 * l.qd.dot(d2.M * l.qd));
    }
  }
  std::printf("smallest clearance %.4f m (the controller's), largest |qd| %.2f rad/s, largest kinetic "
              "energy %.2f J, episodes %d\n",
              min_clear, max_qd, max_energy, l.navigation.nav.episodes);
  return 0;
}
