// The control step allocates nothing, in every mode it can be in (counted by the replacement
// allocator of tests/support/alloc_counter.hpp; the first call is counted too).
#include <gtest/gtest.h>

#include <vector>

#include "impnav/control/controller.hpp"
#include "impnav/control/flags.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/sim/simulate.hpp"
#include "support/alloc_counter.hpp"

namespace impnav {
namespace {

using testsupport::countAllocations;

ControllerParams everything() {
  ControllerParams p;
  p.repulsion = {true, 5000.0, 0.05, 10.0};
  p.joint_limit_damping = 10.0;
  p.saturation = Saturation::rescale;
  p.navigation.enabled = true;
  p.navigation.gain = 1.0;
  return p;
}

TEST(ControllerAllocation, Elbow3EveryModeAllocatesNothing) {
  auto arm_params = elbow3Parameters();
  arm_params.tau_max = Vec<3>::Constant(14.0);
  arm_params.viscous = Vec<3>::Constant(0.05);
  const Model<3> arm = buildModel(arm_params);
  ControllerParams p = everything();
  Target<3> target{TargetMotion::circle, {0.45, 0.0, 0.25}, Vec<3>::Zero(), 0.04, 0.3};
  std::vector<Obstacle<3>> obstacles;
  for (int i = 0; i < 10; ++i) obstacles.push_back({Vec<3>(0.3 + 0.02 * i, 0.1, 0.25), 0.02});
  ArmTerms<3> terms;
  ControlState<3> state;
  // regular, near an obstacle, at the singularity, outside a joint limit
  for (const Vec<3>& q : {Vec<3>(0.2, 0.3, -1.0), Vec<3>(0.3, 0.1, -0.9), Vec<3>(0.0, 0.2, 0.0),
                          Vec<3>(2.0, 1.6, 0.1)}) {
    const Vec<3> qd(0.1, -0.2, 0.3);
    ControlOutput<3> out;
    EXPECT_EQ(countAllocations([&] {
                out = controlStep<3>(arm, p, target, obstacles, q, qd, 1.0, 0.004, state, terms);
              }),
              0u);
    EXPECT_TRUE(out.tau.allFinite());
  }
  // navigation mode
  state.nav.mode = ControlMode::navigation;
  EXPECT_EQ(countAllocations([&] {
              controlStep<3>(arm, p, target, obstacles, Vec<3>(0.3, 0.1, -0.9), Vec<3>::Zero(), 1.0,
                             0.004, state, terms);
            }),
            0u);
  // the joint-space PD baseline
  p.type = ControllerType::joint_pd;
  p.navigation.enabled = false;
  EXPECT_EQ(countAllocations([&] {
              controlStep<3>(arm, p, target, obstacles, Vec<3>(0.3, 0.1, -0.9), Vec<3>::Zero(), 1.0,
                             0.004, state, terms);
            }),
            0u);
}

TEST(ControllerAllocation, Planar2AllocatesNothing) {
  const Model<2> arm = planar2Model();
  const ControllerParams p = everything();
  const Target<2> target{TargetMotion::fixed, {0.43, 0.3}};
  const std::vector<Obstacle<2>> obstacles = {{Vec<2>(0.38, 0.04), 0.05}, {Vec<2>(0.48, 0.04), 0.05}};
  ArmTerms<2> terms;
  ControlState<2> state;
  EXPECT_EQ(countAllocations([&] {
              for (int k = 0; k < 100; ++k)
                controlStep<2>(arm, p, target, obstacles, Vec<2>(-0.86, 1.53), Vec<2>::Zero(),
                               k * 0.004, 0.004, state, terms);
            }),
            0u);
}

// The simulation loop allocates up front only: the count does not grow with the number of steps.
TEST(ControllerAllocation, SimulationLoopDoesNotAllocatePerStep) {
  auto make = [](double duration) {
    Scenario<3> sc;
    sc.arm = elbow3Parameters();
    sc.start_x = Vec<3>(0.25, 0.25, 0.30);
    sc.start_q = inverseKinematics(buildModel(sc.arm), sc.start_x);
    sc.target.position = Vec<3>(0.5, -0.1, 0.25);
    sc.obstacles = {{Vec<3>(0.4, 0.0, 0.25), 0.05}};
    sc.controller = everything();
    sc.duration = duration;
    return sc;
  };
  const Scenario<3> short_run = make(1.0), long_run = make(10.0);
  const std::size_t a = countAllocations([&] { simulate(short_run); });
  const std::size_t b = countAllocations([&] { simulate(long_run); });
  EXPECT_EQ(a, b) << "allocations grow with the number of steps";
}

}  // namespace
}  // namespace impnav
