// What the benchmark records per problem and method, and its outputs (docs/benchmark.md):
// OUT/results.csv (a row per problem and method), OUT/summary.json (per arm, family and method),
// OUT/success.png and OUT/times.png (gnuplot; the data files and scripts beside them).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "impnav/bench/scene_families.hpp"

namespace impnav::clutter {

struct MethodResult {
  std::string method;
  bool success = false;         // reached, no collision (FCL), no joint beyond its limits
  std::string failure;          // "" or why not: collision, joint_limit, blew_up, stalled (at rest short of the target), not_reached (still moving at the end), no_plan, wall_limit
  bool reached = false;
  bool collided = false;
  bool joint_limit = false;
  double final_error = 0.0;     // [m]
  double clearance = 0.0;       // FCL, min over the judged postures, capped at 5 cm [m]
  double self_clearance = 0.0;  // [m]
  double time_to_reach = -1.0;  // [s] (-1: not reached)
  double end_time = 0.0;        // the run's length (reactive) or the path's time (planner) [s]
  long work = 0;                // control steps (reactive) or state-validity checks (planner)
  double path_length = 0.0;     // joint-space length of the motion [rad]
  double compute_seconds = 0.0; // the method's own compute for the problem [s]
  bool trap_detected = false;   // the impnav methods: a trap was declared
  double navigation_s = 0.0;    // time spent navigating [s]
  double per_step_us = 0.0;     // per control step (reactive) [µs]; 0 for the planner
};

struct ProblemResult {
  bench::BenchProblem problem;
  std::vector<MethodResult> methods;
};

struct RunInfo {
  std::string command;
  int threads = 1;
  double wall_seconds = 0.0;
  std::vector<std::string> methods;
  std::string settings_json;    // the methods' settings, as JSON text
};

void writeResultsCsv(const std::filesystem::path& file, const std::vector<ProblemResult>& results);
void writeSummaryJson(const std::filesystem::path& file, const std::vector<ProblemResult>& results,
                      const RunInfo& info);
// The pictures; returns "" or what went wrong (gnuplot missing: the CSV and JSON stay).
std::string writePictures(const std::filesystem::path& dir, const std::vector<ProblemResult>& results,
                          const RunInfo& info);

}  // namespace impnav::clutter
