// The collision checker of the cluttered-workspace benchmark (docs/benchmark.md): the clearance
// of a chain arm's collision shapes (Chain::shapes, posed by chainKinematics) from a scene of
// static obstacle shapes and between its own non-adjacent links, with impnav's exact signed
// distances (geometry/distance.hpp) and the bounding-sphere broad phase (geometry/broad_phase.hpp).
// The scene generator (scene_families.hpp) and the planner baseline (apps/clutter_bench) ask it
// whether a posture is free; the benchmark's verdict on a recorded trajectory comes from an
// independent checker (FCL, apps/clutter_bench/fcl_judge.hpp), never from this one.
//
// Self pairs: those of the whole-arm repulsion (control/arm_repulsion.hpp): shapes on bodies that
// are neither the same nor adjacent, minus the pairs touching at the zero posture or at the
// `reference` postures (for the benchmark: the arm's home).
//
// Not thread-safe (a workspace inside); one checker per thread. Queries allocate nothing.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/geometry/broad_phase.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain.hpp"

namespace impnav::bench {

struct ArmClearance {
  double obstacles = std::numeric_limits<double>::infinity();  // min link–obstacle distance [m]
  double self = std::numeric_limits<double>::infinity();       // min over the self pairs [m]
  int shape = -1;       // the Chain::shapes index of the closest link shape (-1: no obstacle)
  int obstacle = -1;    // the closest obstacle
};

class ArmCollision {
 public:
  ArmCollision(const Chain& chain, std::vector<geometry::Shape> obstacles,
               std::span<const ChainVec> reference = {});

  // The exact clearances at q: armClearance (control/arm_repulsion.hpp) on every pair, the one
  // clearance computation of the whole-arm repulsion and of the chain simulation's records.
  ArmClearance clearance(const ChainVec& q);

  // True when every link–obstacle pair is farther than `obstacle_margin` [m] and every self pair
  // farther than `self_margin` [m]; stops at the first pair that is not (the planner's validity
  // check: a threshold, cheaper than the smallest distance).
  bool isFree(const ChainVec& q, double obstacle_margin, double self_margin);

  const std::vector<ShapePair>& selfPairs() const { return model_.self_pairs; }
  const std::vector<geometry::Shape>& obstacles() const { return obstacles_; }
  long queries() const { return queries_; }  // clearance + isFree calls so far

 private:
  void pose(const ChainVec& q);

  const Chain& chain_;
  ArmRepulsionModel model_;
  ArmRepulsionData data_;
  ChainData kin_;
  std::vector<geometry::Shape> obstacles_;
  std::vector<geometry::MovingShape> moving_;  // the same, static (armClearance's argument)
  std::vector<geometry::Bound> obstacle_bounds_;
  long queries_ = 0;
};

}  // namespace impnav::bench
