// The closed loop of src/sim/simulate.cpp: the streaming sink (issue 18, item 2), the plant's
// mechanical joint stops (item 10) and the reason of a blow-up caused by the target (item 11).
#include "impnav/sim/simulate.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "impnav/io/scenario.hpp"

namespace impnav {
namespace {

template <int N>
Scenario<N> load(const std::string& yaml) {
  return std::get<Scenario<N>>(parseScenario(yaml, "test.yaml"));
}

const std::string kElbow = "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
                           "target: [0.50, -0.10, 0.25]\n";

template <int N>
class CollectingSink final : public TrajectorySink<N> {
 public:
  void record(const StepRecord<N>& r) override { rows.push_back(r); }
  std::vector<StepRecord<N>> rows;
};

// The streaming simulate() hands the sink exactly the rows the in-memory one keeps, and the same
// metrics; recordedRows() counts them.
TEST(Simulate, StreamingSinkGetsTheRowsOfTheInMemoryRun) {
  const Scenario<3> sc = load<3>(kElbow + "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]\n"
                                          "simulation: {duration: 3, record_every: 7}\n");
  const SimResult<3> mem = simulate(sc);
  CollectingSink<3> sink;
  const RunMetrics m = simulate(sc, sink);
  ASSERT_EQ(sink.rows.size(), mem.records.size());
  EXPECT_EQ(static_cast<long>(sink.rows.size()), recordedRows(sc));
  for (std::size_t i = 0; i < sink.rows.size(); ++i) {
    EXPECT_EQ(sink.rows[i].t, mem.records[i].t);
    EXPECT_EQ(sink.rows[i].q, mem.records[i].q);
    EXPECT_EQ(sink.rows[i].tau, mem.records[i].tau);
    EXPECT_EQ(sink.rows[i].flags, mem.records[i].flags);
  }
  EXPECT_EQ(m.steps, mem.metrics.steps);
  EXPECT_EQ(m.final_error, mem.metrics.final_error);
  EXPECT_EQ(m.path_length, mem.metrics.path_length);
  EXPECT_EQ(m.min_clearance, mem.metrics.min_clearance);
  EXPECT_EQ(m.reached, mem.metrics.reached);
}

// SimOptions::stop ends the run early, marked stopped (the interrupt of `impnav run`).
TEST(Simulate, StopEndsTheRunEarly) {
  const Scenario<3> sc = load<3>(kElbow + "simulation: {duration: 100}\n");
  CollectingSink<3> sink;
  SimOptions options;
  long polls = 0;
  options.stop = [&polls] { return ++polls == 3; };
  const RunMetrics m = simulate(sc, sink, options);
  EXPECT_TRUE(m.stopped);
  EXPECT_EQ(m.steps, 2 * kStopPollSteps + 1);  // polled after steps 0, 1024 and 2048
  EXPECT_LT(static_cast<long>(sink.rows.size()), recordedRows(sc));
}

// Issue 18, item 10: elbow3 with torque_limits [2, 8, 3] (about 9.3 N m needed at the shoulder)
// fell and flailed: q1 reached 9.7 rad, joints went 7.8 rad past their limits, a 9.8 m path.
// With the mechanical stops no joint ever leaves its limits.
TEST(Simulate, WeakTorqueLimitsArmRestsOnItsJointStops) {
  const Scenario<3> sc = load<3>("robot: {model: elbow3, torque_limits: [2, 8, 3]}\n"
                                 "start: [0.45, 0.20, 0.25]\ntarget: [0.30, 0.20, 0.30]\n"
                                 "simulation: {duration: 10}\n");
  const SimResult<3> r = simulate(sc);
  EXPECT_EQ(r.metrics.status, 0);
  EXPECT_FALSE(r.metrics.reached);
  EXPECT_GT(r.metrics.joint_stop_steps, 0);
  for (const StepRecord<3>& row : r.records)
    for (int i = 0; i < 3; ++i) {
      ASSERT_GE(row.q[i], sc.arm.q_min[i]) << "t = " << row.t << ", q" << i + 1;
      ASSERT_LE(row.q[i], sc.arm.q_max[i]) << "t = " << row.t << ", q" << i + 1;
    }
  EXPECT_EQ(r.metrics.max_joint_limit_excursion, 0.0);

  // robot.joint_stops: false is the plant of the thesis' simulation: the joints pass.
  const Scenario<3> free = load<3>("robot: {model: elbow3, torque_limits: [2, 8, 3], "
                                   "joint_stops: false}\nstart: [0.45, 0.20, 0.25]\n"
                                   "target: [0.30, 0.20, 0.30]\nsimulation: {duration: 10}\n");
  const SimResult<3> f = simulate(free);
  EXPECT_EQ(f.metrics.joint_stop_steps, 0);
  EXPECT_GT(f.metrics.max_joint_limit_excursion, 1.0);
}

// Issue 18, item 11: a circle target with omega 1e9 blew up with the hint "dt too large for the
// gains?"; the target's speed is the cause, and the reason now says so.
TEST(Simulate, BlowUpByAFastTargetNamesTheTargetSpeed) {
  const Scenario<3> sc = load<3>(
      "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
      "target: {position: [0.50, -0.10, 0.25], motion: {type: circle, radius: 0.05, omega: 1e9}}\n");
  const SimResult<3> r = simulate(sc);
  ASSERT_EQ(r.metrics.status, 3);
  ASSERT_TRUE(r.metrics.error);
  EXPECT_NE(r.metrics.error->reason.find("the target moves at 5e+07 m/s (radius 0.05 m x omega "
                                         "1e+09 rad/s), far faster than the arm can follow"),
            std::string::npos)
      << r.metrics.error->reason;
  EXPECT_EQ(r.metrics.error->reason.find("dt too large"), std::string::npos);
  // A slow target keeps the step-size hint when the gains are what is unstable.
  const Scenario<3> gains = load<3>(
      "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
      "target: {position: [0.50, -0.10, 0.25], motion: {type: circle, radius: 0.05, omega: 0.5}}\n"
      "controller: {stiffness: 1e7, damping: 1e3}\n");
  const SimResult<3> g = simulate(gains);
  ASSERT_EQ(g.metrics.status, 3);
  EXPECT_NE(g.metrics.error->reason.find("dt too large for the gains?"), std::string::npos)
      << g.metrics.error->reason;
}

}  // namespace
}  // namespace impnav
