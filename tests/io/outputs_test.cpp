// The size estimate of trajectory.csv (src/io/outputs.cpp, expectedTrajectoryBytes), which
// `impnav run` prints before a run that would write gigabytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "impnav/io/outputs.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"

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

}  // namespace
}  // namespace impnav
