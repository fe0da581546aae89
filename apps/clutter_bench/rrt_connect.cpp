#include "rrt_connect.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <ctime>

#include "impnav/bench/arm_collision.hpp"

namespace impnav::clutter {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

double threadSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

RrtOutcome planRrtConnect(const bench::BenchArm& arm, const bench::BenchProblem& pb,
                          const RrtSettings& s) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const Chain& chain = *arm.chain;
  const int n = chain.dof;
  const double cpu0 = threadSeconds();
  const auto wall0 = std::chrono::steady_clock::now();
  RrtOutcome out;

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  for (int i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned>(i), chain.joints[i].q_min);
    bounds.setHigh(static_cast<unsigned>(i), chain.joints[i].q_max);
  }
  space->setBounds(bounds);
  const auto seed = static_cast<std::uint_fast32_t>(pb.seed & 0xffffffffULL) | 1u;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* sp) { return std::make_shared<SeededSampler>(sp, seed); });

  bench::ArmCollision check(chain, pb.obstacles, std::vector<ChainVec>{arm.home});
  ChainVec q(n);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&](const ob::State* st) {
    const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < n; ++i) q[i] = v[i];
    ++out.checks;
    return si->satisfiesBounds(st) && check.isFree(q, s.margin, s.self_margin);
  });
  si->setStateValidityCheckingResolution(s.resolution);
  si->setup();

  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < n; ++i) {
    start[static_cast<unsigned>(i)] = pb.start_q[i];
    goal[static_cast<unsigned>(i)] = pb.target_q[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerTerminationCondition ptc([&] {
    if (out.checks >= s.check_budget) return true;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count() >
        s.max_seconds) {
      out.wall_limit = true;
      return true;
    }
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  out.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (out.solved) {
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (const ob::State* st : path->getStates()) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      ChainVec w(n);
      for (int i = 0; i < n; ++i) w[i] = v[i];
      out.path.push_back(w);
    }
  }
  out.plan_seconds = threadSeconds() - cpu0;
  return out;
}

}  // namespace impnav::clutter
