// Classification and rates of a sweep's outcomes (src/sweep/statistics.cpp).
#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

SweepOutcome outcome(int status, bool reached, std::optional<double> clearance, bool stuck,
                     bool trap_detected, std::optional<double> time = {}) {
  SweepOutcome o;
  o.status = status;
  o.metrics.status = status == 3 ? 3 : 0;
  o.metrics.reached = reached;
  o.metrics.time_to_reach = time;
  o.metrics.min_clearance = clearance;
  o.metrics.trap_detected = trap_detected;
  o.metrics.steps = status == 2 ? 0 : 100;
  o.stuck = stuck;
  return o;
}

TEST(Sweep, AggregateRatesOnHandMadeOutcomes) {
  const std::vector<SweepOutcome> v = {
      outcome(0, true, 0.01, false, false, 3.0),    // success
      outcome(0, true, -0.001, false, false, 2.0),  // reached through an obstacle: collided
      outcome(0, false, 0.02, true, false),         // stuck in a local minimum: trap
      outcome(0, false, 0.03, false, true),         // trap detected, still moving at the end
      outcome(0, true, 0.04, false, true, 7.0),     // trap detected, escaped: success and trap
      outcome(3, false, std::nullopt, false, false),  // blew up
      outcome(2, false, std::nullopt, false, false),  // invalid: not counted in rates
  };
  const SweepStats s = computeSweepStats(v);
  EXPECT_EQ(s.runs, 7);
  EXPECT_EQ(s.valid, 6);
  EXPECT_EQ(s.invalid, 1);
  EXPECT_EQ(s.failed, 1);
  EXPECT_DOUBLE_EQ(*s.success_rate, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.collision_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.trap_rate, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.trap_detected_rate, 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.stuck_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.reached_rate, 3.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.timeout_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.failure_rate, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(*s.mean_time_to_reach, (3.0 + 2.0 + 7.0) / 3.0);
  EXPECT_DOUBLE_EQ(*s.mean_time_to_success, (3.0 + 7.0) / 2.0);
  EXPECT_DOUBLE_EQ(*s.mean_min_clearance, (0.01 - 0.001 + 0.02 + 0.03 + 0.04) / 5.0);
  EXPECT_EQ(s.steps, 600);
  EXPECT_TRUE(sweepSucceeded(v[0]));
  EXPECT_FALSE(sweepSucceeded(v[1]));
  EXPECT_TRUE(sweepCollided(v[1]));
  EXPECT_TRUE(sweepTrapped(v[2]));
  EXPECT_TRUE(sweepTimedOut(v[3]));
  EXPECT_FALSE(sweepTimedOut(v[2]));
  EXPECT_FALSE(sweepTrapped(v[6]));

  const SweepStats none = computeSweepStats(std::vector<SweepOutcome>{v[6]});
  EXPECT_FALSE(none.success_rate.has_value());
  EXPECT_FALSE(none.mean_time_to_reach.has_value());
}

}  // namespace
}  // namespace impnav
