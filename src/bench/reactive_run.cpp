#include "impnav/bench/reactive_run.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/sim/chain_simulate.hpp"

namespace impnav::bench {
namespace {

// The chain with the shapes of its last body only (the tool's), for the tool-only law.
std::shared_ptr<const Chain> toolOnly(const Chain& chain) {
  auto c = std::make_shared<Chain>(chain);
  c->shapes.clear();
  for (const ChainShape& s : chain.shapes)
    if (s.body == chain.dof - 1) c->shapes.push_back(s);
  return c;
}

double threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// What every method's run keeps of its recorded rows, and when it may end early: at rest
// within the tolerance, or at rest away from the target for stall_time (a local minimum).
class RowObserver {
 public:
  RowObserver(const ReactiveSettings& s, ReactiveOutcome& out, bool stop_on_stall = true)
      : s_(s), out_(out), stop_on_stall_(stop_on_stall) {
    out_.min_error = std::numeric_limits<double>::infinity();
  }
  void observe(double t, const ChainVec& q, const ChainVec& qd, double err) {
    out_.t.push_back(t);
    out_.q.push_back(q);
    out_.min_error = std::min(out_.min_error, err);
    const double speed = qd.norm();
    at_rest_ = err <= s_.tolerance && speed < s_.rest_speed;
    if (speed < s_.stall_speed) {
      if (still_since_ < 0.0) still_since_ = t;
    } else {
      still_since_ = -1.0;
    }
    stalled_ = !at_rest_ && still_since_ >= 0.0 && t - still_since_ >= s_.stall_time;
  }
  bool done() const { return at_rest_ || (stop_on_stall_ && stalled_); }
  bool stalled() const { return stalled_; }

 private:
  const ReactiveSettings& s_;
  ReactiveOutcome& out_;
  bool stop_on_stall_ = true;
  bool at_rest_ = false, stalled_ = false;
  double still_since_ = -1.0;  // when |q̇| last fell below stall_speed (-1: it is above)
};

class ObserverSink final : public ChainTrajectorySink {
 public:
  explicit ObserverSink(RowObserver& o) : o_(o) {}
  void record(const ChainStepRecord& row) override {
    o_.observe(row.t, row.q, row.qd, (row.x - row.target).norm());
  }

 private:
  RowObserver& o_;
};

ChainScenario plainScenario(const BenchArm& arm, const BenchProblem& pb, const ReactiveSettings& s) {
  ChainScenario sc;
  sc.name = std::string(arm.name) + "_" + toString(pb.family) + "_" + std::to_string(pb.index);
  sc.robot = arm.name;
  sc.robot_file = bundledArmFile(arm.name).string();  // the run's pictures draw the arm from it
  sc.chain = arm.chain;
  sc.joint_stops = false;
  sc.home = arm.home;
  sc.start_q = pb.start_q;
  ChainData kin = makeChainData(*arm.chain);
  chainKinematics(*arm.chain, kin, pb.start_q);
  sc.start_x = kin.tool_p;
  sc.target.position = pb.target;
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i)
    sc.obstacles.push_back(chainObstacle(pb.obstacles[i], static_cast<int>(i)));
  sc.dt = s.dt;
  sc.duration = s.duration;
  sc.integrator = Integrator::semi_implicit;
  sc.record_every = std::max(1, s.record_every);
  sc.tolerance = s.tolerance;
  return sc;
}

// The plain potential field: its own law, the chain simulation's plant step.
ReactiveOutcome runPotentialField(const BenchArm& arm, const BenchProblem& pb,
                                  const ReactiveSettings& s) {
  const Chain& chain = *arm.chain;
  const int n = chain.dof;
  ChainScenario sc = plainScenario(arm, pb, s);
  sc.controller.gravity = sc.controller.coriolis = false;  // the plant: forward dynamics of τ
  sc.repulsion.obstacles.enabled = sc.repulsion.self.enabled = false;
  const std::vector<ChainVec> reference{arm.home};
  const ArmRepulsionModel model = makeArmRepulsionModel(chain, pb.obstacles.size(), reference);
  PotentialFieldData pf = makePotentialFieldData(chain, model);
  ChainLoop loop = makeChainLoop(sc);

  ReactiveOutcome out;
  RowObserver rows(s, out);
  const double cpu0 = threadSeconds();
  const long steps = std::max(1L, std::lround(s.duration / s.dt));
  double entered = -1.0;  // when the error last came within the tolerance
  for (long k = 0;; ++k) {
    const double t = static_cast<double>(k) * s.dt;
    potentialFieldTorque(chain, model, s.field, pf, loop.q, loop.qd, pb.target, pb.obstacles);
    for (int i = 0; i < n; ++i)
      loop.tau[i] = std::clamp(pf.tau[i], -chain.joints[i].effort_limit, chain.joints[i].effort_limit);
    const double err = (pf.kin.tool_p - pb.target).norm();
    if (err <= s.tolerance) {
      if (entered < 0.0) entered = t;
    } else {
      entered = -1.0;
    }
    for (int i = 0; i < n; ++i)
      out.limit_excursion = std::max({out.limit_excursion, loop.q[i] - chain.joints[i].q_max,
                                      chain.joints[i].q_min - loop.q[i]});
    // as the chain simulation: the rows every record_every steps and the last; the early end at
    // its stop poll
    const bool poll = k > 0 && k % kStopPollSteps == 0 && rows.done();
    const bool last = k >= steps || poll;
    if (k % sc.record_every == 0 || last) rows.observe(t, loop.q, loop.qd, err);
    if (last) {
      out.final_error = err;
      out.end_time = t;
      out.steps = k;
      break;
    }
    chainAdvance(sc, loop);
    if (!loop.q.allFinite() || !loop.qd.allFinite()) {
      out.finite = false;
      out.final_error = std::numeric_limits<double>::infinity();
      out.end_time = t;
      out.steps = k + 1;
      break;
    }
  }
  out.compute_seconds = threadSeconds() - cpu0;
  out.reached = out.finite && out.final_error <= s.tolerance;
  out.time_to_reach = out.reached ? entered : -1.0;
  out.stalled = !out.reached && rows.stalled();
  return out;
}

}  // namespace

const char* toString(ReactiveMethod m) {
  switch (m) {
    case ReactiveMethod::whole_arm: return "impnav_whole_arm";
    case ReactiveMethod::tool_only: return "impnav_tool_only";
    case ReactiveMethod::potential_field: return "potential_field";
    case ReactiveMethod::navigation: return "impnav_navigation";
  }
  return "?";
}

ChainScenario benchScenario(const BenchArm& arm, const BenchProblem& pb, ReactiveMethod method,
                            const ReactiveSettings& s) {
  if (method == ReactiveMethod::potential_field)
    throw Error("benchScenario: the potential field is the benchmark's own law, not a scenario's");
  ChainScenario sc = plainScenario(arm, pb, s);
  sc.name += std::string("_") + toString(method);
  sc.description = "impnav_clutter_bench problem (docs/benchmark.md)";
  sc.controller = s.impedance;
  if (s.home_posture) {
    sc.controller.posture = arm.home;
    sc.controller.nullspace_stiffness = s.posture_stiffness;
  }
  sc.repulsion = s.repulsion;
  if (method == ReactiveMethod::navigation) sc.navigation = s.navigation;
  if (method == ReactiveMethod::tool_only) {
    sc.chain = toolOnly(*arm.chain);
    sc.repulsion.self.enabled = false;
  }
  return sc;
}

ReactiveOutcome runReactive(const BenchArm& arm, const BenchProblem& pb, ReactiveMethod method,
                            const ReactiveSettings& s) {
  if (method == ReactiveMethod::potential_field) return runPotentialField(arm, pb, s);
  const ChainScenario sc = benchScenario(arm, pb, method, s);
  ReactiveOutcome out;
  RowObserver rows(s, out, method != ReactiveMethod::navigation);
  ObserverSink sink(rows);
  SimOptions options;
  options.stop = [&rows] { return rows.done(); };
  const double cpu0 = threadSeconds();
  const RunMetrics m = simulate(sc, sink, options);
  out.compute_seconds = threadSeconds() - cpu0;
  out.finite = m.status == 0;
  out.reached = m.reached;
  out.final_error = out.finite ? m.final_error : std::numeric_limits<double>::infinity();
  out.time_to_reach = m.time_to_reach.value_or(-1.0);
  out.stalled = !out.reached && rows.stalled();
  out.steps = m.steps;
  out.end_time = static_cast<double>(m.steps) * s.dt;
  out.limit_excursion = std::max(0.0, m.max_joint_limit_excursion);
  out.trap_detected = m.trap_detected;
  out.navigation_time = m.navigation_time;
  return out;
}

}  // namespace impnav::bench
