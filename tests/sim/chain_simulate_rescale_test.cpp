// Cartesian Rescaling in the closed loop of an arm from a file (src/sim/chain_simulate.cpp,
// controller.saturation: rescale): a Panda whose effort limits are reduced (a copy of
// robots/panda.urdf), given a 6-D pose target from a scenario file. Rescaling keeps the tool on
// the straight line to the target (the commanded acceleration keeps its direction), where the
// actuators' per-joint clip of the same command bends the path; the rows say `rescaled`, never
// `saturated`; and a rescaled step, with the whole-arm repulsion acting, allocates nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

#include "impnav/control/flags.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "support/alloc_counter.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

// robots/panda.urdf with every effort="..." multiplied by `factor`.
std::string weakPandaUrdf(double factor) {
  std::ifstream in(fs::path(IMPNAV_SOURCE_DIR) / "robots" / "panda.urdf", std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "effort=\"";
  for (std::size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    at += key.size();
    const std::size_t end = text.find('"', at);
    const std::string scaled = std::to_string(std::stod(text.substr(at, end - at)) * factor);
    text.replace(at, end - at, scaled);
  }
  return text;
}

// A scenario file next to the weak Panda's file: from the ready posture to a pose 0.3 m and
// about 1 rad away, K = Ko = 25 /s², B = Bo = 10 /s (critically damped).
ChainScenario weakPandaScene(const std::string& name, double factor, const std::string& saturation) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "chain_rescale" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "weak_panda.urdf", std::ios::binary) << weakPandaUrdf(factor);
  std::ofstream(dir / "s.yaml", std::ios::binary)
      << "robot: {file: weak_panda.urdf, tool: panda_hand_tcp}\n"
         "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
         "target:\n  position: [0.45, -0.15, 0.4]\n  orientation: {rpy: [3.14159265, 0.3, 0.4]}\n"
         "controller:\n  stiffness: 400\n  damping: 40\n  orientation: {stiffness: 400, damping: 40}\n"
         "  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2}\n"
         "  saturation: " << saturation << "\n"
         "simulation: {dt: 0.002, duration: 5, integrator: rk4}\n";
  return std::get<ChainScenario>(loadScenario(dir / "s.yaml"));
}

// The largest distance of a recorded tool point from the straight line through the start and
// the target [m] (an overshoot along the line is not a deviation from it).
double lineDeviation(const ChainSimResult& r, const ChainScenario& sc) {
  const Vec3 u = (sc.target.position - sc.start_x).normalized();
  double worst = 0.0;
  for (const ChainStepRecord& row : r.records) {
    const Vec3 d = row.x - sc.start_x;
    worst = std::max(worst, (d - d.dot(u) * u).norm());
  }
  return worst;
}

// Half the Panda's effort limits (43.5 N m on joints 1-4, 6 N m on 5-7; gravity at the start
// needs 22 N m on joint 4), K = Ko = 400 /s², B = Bo = 40 /s: the command saturates for the first
// 0.4 s. Measured (rk4, dt 2 ms): the tool's largest distance from the line is 0.13 mm with
// rescaling (0.03 mm with limits that never bind: the loop's hold of τ over a step) and 9.0 mm
// with per-joint clipping. Rescaling also scales the braking, so the tool overshoots the target
// along the line (by 45 mm here; max_path_deviation, the distance from the segment, counts it).
TEST(ChainSimulateRescale, RescalingKeepsThePathStraightWhereClippingBendsIt) {
  const double factor = 0.5;
  const ChainScenario clip_sc = weakPandaScene("clip", factor, "none");
  const ChainScenario resc_sc = weakPandaScene("rescale", factor, "rescale");
  ASSERT_EQ(clip_sc.controller.saturation, Saturation::none);
  ASSERT_EQ(resc_sc.controller.saturation, Saturation::rescale);
  ASSERT_NEAR(resc_sc.chain->joints[0].effort_limit, 87.0 * factor, 1e-9);
  ASSERT_TRUE(resc_sc.target_orientation);
  const ChainSimResult clip = simulate(clip_sc);
  const ChainSimResult resc = simulate(resc_sc);
  ASSERT_EQ(clip.metrics.status, 0);
  ASSERT_EQ(resc.metrics.status, 0);
  const auto steps = [](const ChainSimResult& r, StepFlag f) {
    return r.metrics.flag_steps[static_cast<std::size_t>(std::countr_zero(static_cast<unsigned>(f)))];
  };
  // the limits bind in both runs; the rescaled one never commands beyond them
  EXPECT_GT(steps(clip, kFlagSaturated), 50L);
  EXPECT_TRUE(clip.metrics.torque_limit_exceeded);
  EXPECT_GT(steps(resc, kFlagRescaled), 50L);
  EXPECT_EQ(steps(resc, kFlagSaturated), 0L);
  EXPECT_EQ(steps(resc, kFlagBiasSaturated), 0L);
  EXPECT_FALSE(resc.metrics.torque_limit_exceeded);
  for (int i = 0; i < 7; ++i)
    EXPECT_LE(resc.metrics.max_commanded_torque[static_cast<std::size_t>(i)],
              resc_sc.chain->joints[i].effort_limit);
  // both reach the pose; rescaling on the line, clipping off it
  EXPECT_TRUE(resc.metrics.reached);
  EXPECT_TRUE(clip.metrics.reached);
  const double on_line = lineDeviation(resc, resc_sc), clipped = lineDeviation(clip, clip_sc);
  EXPECT_LT(on_line, 1e-3);
  EXPECT_GT(clipped, 10.0 * on_line);
  // the rows say so
  const auto rescaledRow = [](const ChainStepRecord& row) { return (row.flags & kFlagRescaled) != 0; };
  EXPECT_TRUE(std::any_of(resc.records.begin(), resc.records.end(), rescaledRow));
}

// A rescaled step with the whole-arm repulsion and trap detection acting allocates nothing.
TEST(ChainSimulateRescale, ARescaledWholeArmStepAllocatesNothing) {
  ChainScenario s = weakPandaScene("alloc", 0.5, "rescale");
  s.obstacles.push_back(chainObstacle(geometry::Sphere{Vec3(0.35, -0.05, 0.45), 0.04}, 0));
  s.repulsion.obstacles = {true, 3000.0, 0.1, 10.0};
  ChainLoop loop = makeChainLoop(s);
  ASSERT_TRUE(loop.repel);
  ChainStepRecord rec;
  rec.q = rec.qd = rec.tau = ChainVec::Zero(7);
  int rescaled = 0;
  std::size_t contacts = 0;
  const std::size_t n = testsupport::countAllocations([&] {
    for (int k = 0; k < 50; ++k) {
      chainControl(s, loop, k * s.dt, rec);
      rescaled += (rec.flags & kFlagRescaled) != 0;
      contacts = std::max(contacts, loop.arm_data.contact_count);
      chainAdvance(s, loop);
    }
  });
  EXPECT_EQ(n, 0u);
  EXPECT_GT(rescaled, 0);
  EXPECT_GT(contacts, 0u);
  EXPECT_TRUE(loop.q.allFinite());
}

}  // namespace
}  // namespace impnav
