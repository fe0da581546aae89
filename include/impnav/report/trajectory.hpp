// One validating pass over a run's trajectory.csv (docs/outputs.md): the header, the number of
// rows, the range of every numeric column and the first and last rows. The plots use it to lay
// out their axes; gnuplot itself reads the data.
//
// Strict: every row has the header's number of fields; the contract's numeric columns hold
// finite numbers (`clearance` and `sensed_*` may be empty); `t`, `x`, `y`, `target_x`,
// `target_y`, `q1..qn`, `qd1..qdn` and `tau1..taun` must be there. Anything else throws
// impnav::Error("FILE:LINE: reason").
#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace impnav {

struct TrajectoryScan {
  std::filesystem::path file;
  std::vector<std::string> columns;  // header names, in file order
  std::size_t rows = 0;              // data rows
  int task_dims = 0;                 // 2 (x, y) or 3 (x, y, z)
  int joints = 0;                    // n of q1..qn
  std::vector<double> min, max;      // per column over its numbers; NaN if it has none
  std::vector<double> first, last;   // the first and the last data row; NaN where not a number
  std::set<std::string> modes;       // distinct values of `mode`
  // Rows whose sensed point lies within `sense_range` of the tool point (see scanTrajectory).
  std::size_t sensed_in_range = 0;

  // 0-based index of a column, or -1.
  int column(std::string_view name) const;
};

// Scans `csv`. `sense_range` [m]: count the rows whose sensed_* point is within this distance
// of the tool point (infinity: every row with a sensed point).
TrajectoryScan scanTrajectory(const std::filesystem::path& csv,
                              double sense_range = std::numeric_limits<double>::infinity());

}  // namespace impnav
