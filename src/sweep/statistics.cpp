// Classification of a sweep's outcomes and the rates over them
// (include/impnav/sweep/statistics.hpp).
#include "impnav/sweep/statistics.hpp"

namespace impnav {

bool sweepCollided(const SweepOutcome& o) {
  return o.status != 2 && o.metrics.min_clearance && *o.metrics.min_clearance < 0.0;
}
bool sweepSucceeded(const SweepOutcome& o) {
  return o.status == 0 && o.metrics.reached && !sweepCollided(o);
}
bool sweepTrapped(const SweepOutcome& o) {
  return o.status != 2 && (o.metrics.trap_detected || (o.stuck && !o.metrics.reached));
}
bool sweepTimedOut(const SweepOutcome& o) {
  return o.status == 0 && !o.metrics.reached && !o.stuck;
}

void SweepTally::add(const SweepOutcome& o) {
  SweepStats& s = s_;
  ++s.runs;
  if (o.status == 2) {
    ++s.invalid;
    return;
  }
  ++s.valid;
  if (o.status == 3) ++s.failed;
  if (sweepSucceeded(o)) {
    ++s.succeeded;
    if (o.metrics.time_to_reach) success_time_ += *o.metrics.time_to_reach;
  }
  if (sweepCollided(o)) ++s.collided;
  if (sweepTrapped(o)) ++s.trapped;
  if (o.metrics.trap_detected) ++s.trap_detected;
  if (o.stuck && !o.metrics.reached) ++s.stuck;
  if (sweepTimedOut(o)) ++s.timed_out;
  if (o.metrics.reached) {
    ++s.reached;
    if (o.metrics.time_to_reach) reach_time_ += *o.metrics.time_to_reach;
  }
  if (o.metrics.min_clearance) {
    clearance_ += *o.metrics.min_clearance;
    ++with_clearance_;
  }
  s.steps += o.metrics.steps;
  s.run_seconds += o.metrics.wall_time_s;
}

SweepStats SweepTally::stats() const {
  SweepStats s = s_;
  if (s.valid > 0) {
    const auto rate = [&](long k) { return static_cast<double>(k) / static_cast<double>(s.valid); };
    s.success_rate = rate(s.succeeded);
    s.collision_rate = rate(s.collided);
    s.trap_rate = rate(s.trapped);
    s.trap_detected_rate = rate(s.trap_detected);
    s.stuck_rate = rate(s.stuck);
    s.reached_rate = rate(s.reached);
    s.timeout_rate = rate(s.timed_out);
    s.failure_rate = rate(s.failed);
  }
  if (s.reached > 0) s.mean_time_to_reach = reach_time_ / static_cast<double>(s.reached);
  if (s.succeeded > 0) s.mean_time_to_success = success_time_ / static_cast<double>(s.succeeded);
  if (with_clearance_ > 0) s.mean_min_clearance = clearance_ / static_cast<double>(with_clearance_);
  return s;
}

SweepStats computeSweepStats(std::span<const SweepOutcome> outcomes) {
  SweepTally t;
  for (const SweepOutcome& o : outcomes) t.add(o);
  return t.stats();
}

}  // namespace impnav
