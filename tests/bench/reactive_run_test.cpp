// The benchmark's reactive methods (src/bench/reactive_run.cpp) in a free workspace: each of the
// three laws brings the tool to a target 20 cm away, and what the run records says so; the impnav
// methods are the chain simulation's run of the scenario benchScenario builds.
#include "impnav/bench/reactive_run.hpp"

#include <gtest/gtest.h>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/sim/chain_simulate.hpp"

namespace impnav::bench {
namespace {

BenchProblem freeProblem(const BenchArm& arm) {
  BenchProblem p;
  p.arm = arm.name;
  p.valid = true;
  p.start_q = arm.home;
  ChainData kin = makeChainData(*arm.chain);
  chainKinematics(*arm.chain, kin, arm.home);
  p.target = kin.tool_p + Vec3(0.1, 0.15, -0.1);
  p.target_q = arm.home;
  return p;
}

TEST(ReactiveRun, EveryMethodReachesAFreeTarget) {
  const BenchArm arm = makeBenchArm("panda");
  const BenchProblem p = freeProblem(arm);
  ChainData kin = makeChainData(*arm.chain);
  ReactiveSettings s;
  for (ReactiveMethod m : {ReactiveMethod::whole_arm, ReactiveMethod::tool_only,
                           ReactiveMethod::potential_field}) {
    const ReactiveOutcome o = runReactive(arm, p, m, s);
    SCOPED_TRACE(toString(m));
    EXPECT_TRUE(o.finite);
    EXPECT_TRUE(o.reached);
    EXPECT_FALSE(o.stalled);
    EXPECT_LE(o.final_error, s.tolerance);
    EXPECT_GT(o.time_to_reach, 0.5);         // 20 cm takes time
    EXPECT_LT(o.end_time, s.duration);       // it stopped at rest, before the end
    EXPECT_EQ(o.limit_excursion, 0.0);
    ASSERT_FALSE(o.q.empty());
    ASSERT_EQ(o.q.size(), o.t.size());
    // the last recorded posture is at most record_every steps before the end, at rest there
    EXPECT_LE(o.end_time - o.t.back(), s.record_every * s.dt + 1e-12);
    chainKinematics(*arm.chain, kin, o.q.back());
    EXPECT_LE((kin.tool_p - p.target).norm(), s.tolerance);
    EXPECT_GT(o.compute_seconds, 0.0);
  }
}

// The impnav methods are the scenario's run: the same outcome as simulate() on benchScenario
// when the run goes to its end (no early stop), and the tool-only scenario senses the last body.
TEST(ReactiveRun, ImpnavMethodsAreTheChainSimulationOfTheirScenario) {
  const BenchArm arm = makeBenchArm("ur5e");
  BenchProblem p = makeProblem(arm, SceneFamily::bars, 0);
  ASSERT_TRUE(p.valid);
  ReactiveSettings s;
  s.duration = 1.0;
  s.stall_time = 1e9;   // never stalled
  s.rest_speed = -1.0;  // never at rest: the runs go to their end
  for (ReactiveMethod m : {ReactiveMethod::whole_arm, ReactiveMethod::tool_only}) {
    SCOPED_TRACE(toString(m));
    const ChainScenario sc = benchScenario(arm, p, m, s);
    EXPECT_FALSE(sc.joint_stops);
    EXPECT_EQ(sc.integrator, Integrator::semi_implicit);
    EXPECT_EQ(sc.obstacles.size(), p.obstacles.size());
    if (m == ReactiveMethod::tool_only) {
      EXPECT_FALSE(sc.repulsion.self.enabled);
      ASSERT_FALSE(sc.chain->shapes.empty());
      for (const ChainShape& shape : sc.chain->shapes) EXPECT_EQ(shape.body, arm.chain->dof - 1);
      EXPECT_LT(sc.chain->shapes.size(), arm.chain->shapes.size());
    } else {
      EXPECT_EQ(sc.chain->shapes.size(), arm.chain->shapes.size());
      EXPECT_TRUE(sc.repulsion.self.enabled);
    }
    const ChainSimResult direct = simulate(sc);
    const ReactiveOutcome o = runReactive(arm, p, m, s);
    ASSERT_EQ(o.q.size(), direct.records.size());
    for (std::size_t i = 0; i < o.q.size(); ++i) {
      EXPECT_EQ(o.t[i], direct.records[i].t);
      EXPECT_EQ(o.q[i], direct.records[i].q);
    }
    EXPECT_EQ(o.final_error, direct.metrics.final_error);
    EXPECT_EQ(o.steps, direct.metrics.steps);
  }
  EXPECT_THROW(benchScenario(arm, p, ReactiveMethod::potential_field, s), Error);
}

}  // namespace
}  // namespace impnav::bench
