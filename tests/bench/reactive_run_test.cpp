// The benchmark's reactive methods (src/bench/reactive_run.cpp) in a free workspace: each of the
// three laws brings the tool to a target 20 cm away, and what the run records says so.
#include "impnav/bench/reactive_run.hpp"

#include <gtest/gtest.h>

#include "impnav/model/chain_kinematics.hpp"

namespace impnav::bench {
namespace {

TEST(ReactiveRun, EveryMethodReachesAFreeTarget) {
  const BenchArm arm = makeBenchArm("panda");
  BenchProblem p;
  p.arm = "panda";
  p.valid = true;
  p.start_q = arm.home;
  ChainData kin = makeChainData(*arm.chain);
  chainKinematics(*arm.chain, kin, arm.home);
  p.target = kin.tool_p + Vec3(0.1, 0.15, -0.1);
  p.target_q = arm.home;
  ReactiveSettings s;
  for (ReactiveMethod m : {ReactiveMethod::whole_arm, ReactiveMethod::tool_only,
                           ReactiveMethod::potential_field}) {
    const ReactiveOutcome o = runReactive(arm, p, m, s);
    SCOPED_TRACE(toString(m));
    EXPECT_TRUE(o.finite);
    EXPECT_TRUE(o.reached);
    EXPECT_LE(o.final_error, s.tolerance);
    EXPECT_GT(o.time_to_reach, 0.5);         // 20 cm takes time
    EXPECT_LT(o.end_time, s.duration);       // it stopped at rest, before the end
    EXPECT_EQ(o.limit_excursion, 0.0);
    ASSERT_FALSE(o.q.empty());
    chainKinematics(*arm.chain, kin, o.q.back());
    EXPECT_NEAR((kin.tool_p - p.target).norm(), o.final_error, 1e-12);
    EXPECT_GT(o.control_seconds, 0.0);
  }
}

}  // namespace
}  // namespace impnav::bench
