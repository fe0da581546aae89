// `impnav sweep` (apps/impnav/sweep.cpp).
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "sweep/sweep_test_support.hpp"

namespace impnav {
namespace {

using namespace test;
namespace fs = std::filesystem;

TEST(Sweep, CommandWritesTheOutputsOrNothingOnABadSpec) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / ("sweep_cli-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "spec.yaml") << kSmall;
  std::ofstream(dir / "bad.yaml") << std::string(kBase) << "grid: {controller.stifness: [1]}\n";
  const std::string quiet = " --quiet 2>" + (dir / "stderr.txt").string();
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "a").string() +
                   " --threads 1" + quiet), 0);
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "b").string() +
                   " --threads 2" + quiet), 0);
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "b" / "runs.csv"));
  EXPECT_EQ(slurp(dir / "a" / "scenes.json"), slurp(dir / "b" / "scenes.json"));
  EXPECT_FALSE(fs::exists(dir / "a" / "runs"));
  const nlohmann::json a = nlohmann::json::parse(slurp(dir / "b" / "aggregate.json"));
  EXPECT_EQ(a["runs"], 20);
  EXPECT_EQ(a["threads"], 2);
  EXPECT_EQ(a["seed"], 11);
  // --seed overrides the SPEC's.
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "c").string() +
                   " --seed 12" + quiet), 0);
  EXPECT_NE(slurp(dir / "a" / "runs.csv"), slurp(dir / "c" / "runs.csv"));

  // --keep-runs: every run's folder too, and the same runs.csv.
  ASSERT_EQ(runCli("sweep " + (dir / "spec.yaml").string() + " --out " + (dir / "k").string() +
                   " --keep-runs" + quiet), 0);
  EXPECT_EQ(slurp(dir / "a" / "runs.csv"), slurp(dir / "k" / "runs.csv"));
  const nlohmann::json kept =
      nlohmann::json::parse(slurp(dir / "k" / "runs" / "run000013-navigation" / "summary.json"));
  EXPECT_EQ(kept["scenario"], "run000013-navigation");
  EXPECT_TRUE(fs::exists(dir / "k" / "runs" / "run000000-repulsion" / "trajectory.csv"));

  EXPECT_EQ(runCli("sweep " + (dir / "bad.yaml").string() + " --out " + (dir / "d").string() +
                   quiet), 2);
  EXPECT_FALSE(fs::exists(dir / "d"));
  EXPECT_NE(slurp(dir / "stderr.txt").find("grid.controller.stifness"), std::string::npos);
}

}  // namespace
}  // namespace impnav
