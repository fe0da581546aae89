// The size estimate of trajectory.csv (src/io/outputs.cpp, expectedTrajectoryBytes), which
// `impnav run` prints before a run that would write gigabytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "impnav/io/outputs.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

// Arms from files, with and without a pose target: the estimate is an upper bound of the real
// file and not far above it (the pose columns counted).
TEST(Outputs, TrajectorySizeEstimateOfArmsFromFilesCoversThePoseColumns) {
  const fs::path examples = fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples";
  for (const char* name : {"15_panda_reach.yaml", "16_ur5e_reach.yaml", "17_panda_pose.yaml"}) {
    ChainScenario sc = std::get<ChainScenario>(loadScenario(examples / name));
    sc.duration = 0.4;
    const std::string csv = trajectoryCsv(simulate(sc));
    const long rows = recordedRows(sc);
    const bool pose = sc.target_orientation.has_value();
    const double estimate = static_cast<double>(
        expectedTrajectoryBytes(sc.dof(), !sc.obstacles.empty(), rows, pose));
    EXPECT_GE(estimate, static_cast<double>(csv.size())) << name;
    EXPECT_LE(estimate, 1.25 * static_cast<double>(csv.size())) << name;
    if (pose) {  // without the pose columns the estimate would be short
      EXPECT_LT(static_cast<double>(expectedTrajectoryBytes(sc.dof(), false, rows, false)),
                static_cast<double>(csv.size())) << name;
    }
  }
}

// The joint-speed fields of summary.json (docs/outputs.md): written for an arm from a file whose
// joints have velocity limits, with the joint's name from the file; absent for a thesis arm.
TEST(Outputs, JointSpeedFieldsOnlyForArmsWithVelocityLimits) {
  const fs::path examples = fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples";
  const ChainScenario panda =
      std::get<ChainScenario>(loadScenario(examples / "15_panda_reach.yaml"));
  RunMetrics m;
  m.max_joint_speed_ratio = 1.25;
  m.max_joint_speed_joint = 3;
  m.joint_speed_limit_steps = 17;
  const nlohmann::ordered_json j = summaryJson(panda, m);
  EXPECT_EQ(j["max_joint_speed_ratio"], 1.25);
  EXPECT_EQ(j["max_joint_speed_joint"], "panda_joint4");
  EXPECT_EQ(j["joint_speed_limit_exceeded"], true);
  EXPECT_EQ(j["joint_speed_limit_steps"], 17);
  m.max_joint_speed_ratio = 0.5;
  m.joint_speed_limit_steps = 0;
  EXPECT_EQ(summaryJson(panda, m)["joint_speed_limit_exceeded"], false);
  // without velocity limits the run leaves the ratio unset: no fields
  EXPECT_FALSE(summaryJson(panda, RunMetrics{}).contains("max_joint_speed_ratio"));
  const Scenario<3> thesis =
      std::get<Scenario<3>>(loadScenario(examples / "04_obstacle_repulsion.yaml"));
  const nlohmann::ordered_json t = summaryJson(thesis, simulate(thesis));
  for (const char* key : {"max_joint_speed_ratio", "max_joint_speed_joint",
                          "joint_speed_limit_exceeded", "joint_speed_limit_steps"})
    EXPECT_FALSE(t.contains(key)) << key;
}

}  // namespace
}  // namespace impnav
