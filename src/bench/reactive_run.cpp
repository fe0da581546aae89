#include "impnav/bench/reactive_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "impnav/bench/arm_collision.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"

namespace impnav::bench {
namespace {

// The chain with the shapes of its last body only (the tool's), for the tool-only law.
Chain toolOnly(const Chain& chain) {
  Chain c = chain;
  c.shapes.clear();
  for (const ChainShape& s : chain.shapes)
    if (s.body == chain.dof - 1) c.shapes.push_back(s);
  return c;
}

}  // namespace

const char* toString(ReactiveMethod m) {
  switch (m) {
    case ReactiveMethod::whole_arm: return "impnav_whole_arm";
    case ReactiveMethod::tool_only: return "impnav_tool_only";
    case ReactiveMethod::potential_field: return "potential_field";
  }
  return "?";
}

ReactiveOutcome runReactive(const BenchArm& arm, const BenchProblem& pb, ReactiveMethod method,
                            const ReactiveSettings& s) {
  using Clock = std::chrono::steady_clock;
  const Chain& chain = *arm.chain;
  const int n = chain.dof;
  const std::vector<ChainVec> reference{arm.home};
  const Chain tool_chain = toolOnly(chain);
  const bool tool = method == ReactiveMethod::tool_only;
  const Chain& sensed = tool ? tool_chain : chain;  // whose shapes the controller repels
  const ArmRepulsionModel model = makeArmRepulsionModel(sensed, pb.obstacles.size(), reference);
  ArmRepulsionData rd = makeArmRepulsionData(sensed, model);
  ArmRepulsionParams rp = s.repulsion;
  if (tool) rp.self.enabled = false;
  std::vector<geometry::MovingShape> moving;
  for (const geometry::Shape& o : pb.obstacles) moving.push_back({o, Vec3::Zero()});
  ChainImpedanceParams ip = s.impedance;
  ip.clip = false;  // the sum is clipped once, below
  if (s.home_posture) {
    ip.posture = arm.home;
    ip.nullspace_stiffness = s.posture_stiffness;
  }
  ChainImpedanceData c = makeChainImpedanceData(chain);
  PotentialFieldData pf = makePotentialFieldData(chain, model);
  ChainData plant = makeChainData(chain);
  ChainTarget target;
  target.position = pb.target;

  ReactiveOutcome out;
  ChainVec q = pb.start_q, qd = ChainVec::Zero(n), tau = ChainVec::Zero(n);
  const long steps = std::lround(s.duration / s.dt);
  out.min_error = std::numeric_limits<double>::infinity();
  out.controller_min_clearance = std::numeric_limits<double>::infinity();
  double entered = -1.0;  // when the error last came within the tolerance
  long still = 0;         // consecutive steps below stall_speed
  const int every = std::max(1, s.record_every);
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * s.dt;
    const auto t0 = Clock::now();
    Vec3 x;
    if (method == ReactiveMethod::potential_field) {
      potentialFieldTorque(chain, model, s.field, pf, q, qd, pb.target, pb.obstacles);
      tau = pf.tau;
      x = pf.kin.tool_p;
    } else {
      chainImpedanceTorque(chain, ip, c, q, qd, target);
      armRepulsionTorque(sensed, model, rp, rd, c.model, qd, moving, t);
      tau = c.tau + rd.tau;
      x = c.x;
    }
    for (int i = 0; i < n; ++i)
      tau[i] = std::clamp(tau[i], -chain.joints[i].effort_limit, chain.joints[i].effort_limit);
    out.control_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (method != ReactiveMethod::potential_field)
      out.controller_min_clearance = std::min(out.controller_min_clearance, rd.clearance);

    const double err = (x - pb.target).norm();
    out.min_error = std::min(out.min_error, err);
    if (err <= s.tolerance) {
      if (entered < 0.0) entered = t;
    } else {
      entered = -1.0;
    }
    for (int i = 0; i < n; ++i)
      out.limit_excursion = std::max({out.limit_excursion, q[i] - chain.joints[i].q_max,
                                      chain.joints[i].q_min - q[i]});
    const double speed = qd.norm();
    const bool at_rest = err <= s.tolerance && speed < s.rest_speed;
    // stalled: at rest away from the target for stall_time (an equilibrium of a static scene)
    still = speed < s.stall_speed ? still + 1 : 0;
    const bool stalled = static_cast<double>(still) * s.dt >= s.stall_time;
    const bool last = k >= steps || at_rest || stalled;
    if (k % every == 0 || last) {
      out.t.push_back(t);
      out.q.push_back(q);
    }
    if (last) {
      out.final_error = err;
      out.stalled = stalled && !at_rest;
      out.end_time = t;
      out.steps = k + 1;
      break;
    }
    // the plant: the controller's terms when they are the plant's (impedance), else dynamics
    if (method == ReactiveMethod::potential_field) {
      chainForwardDynamics(chain, plant, q, qd, tau);
      qd += s.dt * plant.qdd;
    } else {
      chainAccelerationFromTerms(chain, c.model, qd, tau);
      qd += s.dt * c.model.qdd;
    }
    q += s.dt * qd;
    if (!q.allFinite() || !qd.allFinite()) {
      out.finite = false;
      out.final_error = std::numeric_limits<double>::infinity();
      out.end_time = t;
      out.steps = k + 1;
      break;
    }
  }
  out.reached = out.finite && out.final_error <= s.tolerance;
  out.time_to_reach = out.reached ? entered : -1.0;
  return out;
}

}  // namespace impnav::bench
