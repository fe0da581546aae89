// What one run of a sweep gave, how it is classified, and the rates over many runs
// (docs/sweeps.md, "Rates").
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "impnav/sim/simulate.hpp"

namespace impnav {

// What one run gave.
struct SweepOutcome {
  int status = 0;             // 0 ran to its end, 2 invalid scenario (not run), 3 blew up
  std::string error;          // the reason for status 2 or 3, "" otherwise
  RunMetrics metrics;         // runs with status 0 or 3
  bool stuck = false;         // not reached, and still over the last `stuck.window` seconds
  int obstacles = 0;          // obstacles in the run's scenario
  std::vector<double> start, target;  // the run's start tool point and initial target [m]
};

// Classification of an outcome (docs/sweeps.md, "Rates"). Invalid runs (status 2) are none.
bool sweepCollided(const SweepOutcome& o);  // min_clearance < 0: the tool entered an obstacle
bool sweepSucceeded(const SweepOutcome& o); // ran to its end, reached, never collided
bool sweepTrapped(const SweepOutcome& o);   // trap_detected, or stuck without reaching
bool sweepTimedOut(const SweepOutcome& o);  // ran to its end, not reached, not stuck

// Rates over the valid runs (status 0 or 3); nullopt when there is none.
struct SweepStats {
  long runs = 0;              // all runs, invalid ones included
  long valid = 0;             // status 0 or 3
  long invalid = 0;           // status 2
  long failed = 0;            // status 3 (blew up)
  long succeeded = 0, collided = 0, trapped = 0, trap_detected = 0, stuck = 0, reached = 0,
       timed_out = 0;
  std::optional<double> success_rate, collision_rate, trap_rate, trap_detected_rate, stuck_rate,
      reached_rate, timeout_rate, failure_rate;
  std::optional<double> mean_time_to_reach;     // over the runs that reached [s]
  std::optional<double> mean_time_to_success;   // over the successful runs [s]
  std::optional<double> mean_min_clearance;     // over valid runs with obstacles [m]
  long steps = 0;             // simulated steps, all runs
  double run_seconds = 0.0;   // sum of the runs' simulate() wall times [s]
};

SweepStats computeSweepStats(std::span<const SweepOutcome> outcomes);

// The same, one outcome at a time (a sweep of millions of runs keeps no outcome): add() them in
// run order and stats() gives what computeSweepStats would, to the last bit.
class SweepTally {
 public:
  void add(const SweepOutcome& o);
  SweepStats stats() const;

 private:
  SweepStats s_;
  double reach_time_ = 0.0, success_time_ = 0.0, clearance_ = 0.0;
  long with_clearance_ = 0;
};

}  // namespace impnav
