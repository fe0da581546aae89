// The closed loop of an arm from a file with a pose target (src/sim/chain_simulate.cpp with
// control/chain_pose_impedance.hpp, docs/poses.md): the rotation error follows the decoupled law,
// "reached" needs both tolerances, the pose columns and final_rotation_error are written only
// with an orientation, the example scenario reaches its pose, and the step allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include "impnav/core/rotation.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/alloc_counter.hpp"

namespace impnav {
namespace {

// The Panda from its ready posture to a pose 0.15 m and 0.8 rad away, K = B = 4 on both parts.
ChainScenario pandaPoseScene() {
  ChainScenario s;
  s.name = "panda_pose_test";
  s.robot = "panda";
  s.chain = std::make_shared<const Chain>(loadBundledArm("panda"));
  s.start_q = ChainVec(7);
  s.start_q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  ChainData d = makeChainData(*s.chain);
  chainKinematics(*s.chain, d, s.start_q);
  s.start_x = d.tool_p;
  s.target.position = d.tool_p + Vec3(0.05, 0.1, -0.1);
  s.target_orientation =
      Eigen::Quaterniond(rotationFromRpy(Vec3(0.3, -0.5, 0.5)) * d.tool_R);  // 0.8 rad away
  s.controller.stiffness = s.controller.damping = 4.0;
  s.controller.orientation = {4.0, 4.0};
  s.integrator = Integrator::rk4;
  s.dt = 0.002;
  s.duration = 4.0;
  return s;
}

TEST(ChainSimulatePose, RotationErrorFollowsTheCriticallyDampedCurveAndBothTolerancesCount) {
  ChainScenario s = pandaPoseScene();
  s.tolerance = 0.01;  // 1/15 of the 0.15 m move; the 0.01 rad rotation tolerance is 1/80 of 0.8
  const ChainSimResult r = simulate(s);
  ASSERT_EQ(r.metrics.status, 0);
  const double theta0 = r.records.front().rot_error;
  EXPECT_NEAR(theta0, rotationAngle(s.target_orientation->toRotationMatrix(),
                                    rotationFromQuaternion(r.records.front().quat)), 1e-12);
  EXPECT_GT(theta0, 0.5);
  for (const ChainStepRecord& row : r.records) {
    ASSERT_TRUE(row.has_orientation);
    const double expected = theta0 * (1.0 + 2.0 * row.t) * std::exp(-2.0 * row.t);
    // The loop holds τ over a step (the thesis' zero-order hold), so not RK4-exact: 1 %.
    ASSERT_NEAR(row.rot_error, expected, 0.01 * theta0) << "t = " << row.t;
    // the recorded angle is the one between the recorded quaternions
    ASSERT_NEAR(row.rot_error, rotationAngle(rotationFromQuaternion(row.target_quat),
                                             rotationFromQuaternion(row.quat)), 1e-9);
  }
  ASSERT_TRUE(r.metrics.final_rotation_error.has_value());
  EXPECT_LT(*r.metrics.final_rotation_error, s.rotation_tolerance);
  EXPECT_TRUE(r.metrics.reached);
  // Within the position tolerance long before the rotation one: "reached" waits for both.
  double t_position = -1.0, t_rotation = -1.0;
  for (const ChainStepRecord& row : r.records) {
    if (t_position < 0 && (row.x - row.target).norm() <= s.tolerance) t_position = row.t;
    if (t_rotation < 0 && row.rot_error <= s.rotation_tolerance) t_rotation = row.t;
  }
  ASSERT_GT(t_position, 0.0);
  ASSERT_GT(t_rotation, t_position);
  EXPECT_NEAR(*r.metrics.time_to_reach, t_rotation, 1e-9);
  ChainScenario strict = s;
  strict.rotation_tolerance = 1e-6;  // not within 4 s: the position alone does not count
  const ChainSimResult r2 = simulate(strict);
  EXPECT_LT(r2.metrics.final_error, s.tolerance);
  EXPECT_FALSE(r2.metrics.reached);
}

TEST(ChainSimulatePose, PoseColumnsAndSummaryOnlyWithAnOrientation) {
  ChainScenario s = pandaPoseScene();
  s.duration = 0.02;
  const ChainSimResult with = simulate(s);
  const std::string csv = trajectoryCsv(with);
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",flags,quat_w,quat_x,quat_y,quat_z,target_quat_w,target_quat_x,"
                        "target_quat_y,target_quat_z,rot_error"),
            std::string::npos)
      << header;
  EXPECT_FALSE(summaryJson(s, with)["final_rotation_error"].is_null());
  s.target_orientation.reset();
  const ChainSimResult without = simulate(s);
  const std::string csv2 = trajectoryCsv(without);
  EXPECT_EQ(csv2.find("quat"), std::string::npos);
  EXPECT_EQ(csv2.find("rot_error"), std::string::npos);
  EXPECT_TRUE(summaryJson(s, without)["final_rotation_error"].is_null());
  EXPECT_FALSE(without.records.front().has_orientation);
}

TEST(ChainSimulatePose, TheExampleReachesItsPoseWithTheGripperDown) {
  const AnyScenario any =
      loadScenario(std::filesystem::path(IMPNAV_SOURCE_DIR) / "scenarios/examples/17_panda_pose.yaml");
  const ChainScenario& s = std::get<ChainScenario>(any);
  ASSERT_TRUE(s.target_orientation.has_value());
  EXPECT_EQ(s.controller.orientation.stiffness, 9.0);
  const ChainSimResult r = simulate(s);
  EXPECT_EQ(r.metrics.status, 0);
  EXPECT_TRUE(r.metrics.reached);
  const Mat3 R = rotationFromQuaternion(r.records.back().quat);
  EXPECT_LT((R.col(2) - Vec3(0, 0, -1)).norm(), 0.02);  // the gripper's z axis points down
  EXPECT_GT(r.records.front().rot_error, 0.5);
}

TEST(ChainSimulatePose, AStepAllocatesNothing) {
  const ChainScenario s = pandaPoseScene();
  ChainLoop loop = makeChainLoop(s);
  ChainStepRecord rec;
  rec.q = rec.qd = rec.tau = ChainVec::Zero(7);
  const std::size_t n = testsupport::countAllocations([&] {
    for (int k = 0; k < 5; ++k) {
      chainControl(s, loop, k * s.dt, rec);
      chainAdvance(s, loop);
    }
  });
  EXPECT_EQ(n, 0u);
  EXPECT_TRUE(rec.has_orientation);
}

}  // namespace
}  // namespace impnav
