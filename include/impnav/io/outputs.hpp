// Writers of a run's files: trajectory.csv and summary.json (docs/outputs.md).
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "impnav/io/atomic_file.hpp"  // writeFileAtomically, for the writers of these files
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {

// trajectory.csv as text (header + rows).
template <int N>
std::string trajectoryCsv(const SimResult<N>& result);

// summary.json as a JSON object (contract fields first, then impnav's additions).
template <int N>
nlohmann::ordered_json summaryJson(const Scenario<N>& scenario, const SimResult<N>& result);
template <int N>
nlohmann::ordered_json summaryJson(const Scenario<N>& scenario, const RunMetrics& metrics);

// A CSV file written through a 1 MiB buffer (the trajectory writers below). Throws impnav::Error
// when the file cannot be written.
class BufferedCsvFile {
 public:
  explicit BufferedCsvFile(const std::filesystem::path& file);
  ~BufferedCsvFile();  // closes the file (without reporting errors: call close())
  BufferedCsvFile(const BufferedCsvFile&) = delete;
  BufferedCsvFile& operator=(const BufferedCsvFile&) = delete;

  fmt::memory_buffer& buffer() { return buf_; }  // append the header or a row here
  void rowDone();   // counts a row; writes the buffer out when it is full
  void close();     // writes what is buffered and closes; throws impnav::Error on a failed write
  long rows() const { return rows_; }
  std::uint64_t bytesWritten() const { return bytes_; }  // so far, to the file [bytes]

 private:
  void flush();
  std::filesystem::path file_;
  std::FILE* f_ = nullptr;
  fmt::memory_buffer buf_;
  long rows_ = 0;
  std::uint64_t bytes_ = 0;
};

// trajectory.csv written while the run goes on (a TrajectorySink for simulate()): the header at
// once, then the rows through a 1 MiB buffer, so memory stays bounded whatever the run's length.
// The bytes are those of trajectoryCsv(). Throws impnav::Error when the file cannot be written.
template <int N>
class TrajectoryCsvWriter final : public TrajectorySink<N> {
 public:
  explicit TrajectoryCsvWriter(const std::filesystem::path& file);
  void record(const StepRecord<N>& row) override;
  void close() { file_.close(); }
  long rows() const { return file_.rows(); }
  std::uint64_t bytesWritten() const { return file_.bytesWritten(); }

 private:
  BufferedCsvFile file_;
};

// The same files for an arm from a file (src/io/chain_outputs.cpp): the columns of a 3-D arm
// with n joints (t, x, y, z, target_x..z, q1..qn, qd1..qdn, tau1..taun, clearance, mode,
// sensed_x..z, flags, and with an orientation target quat_w..z, target_quat_w..z, rot_error;
// with obstacles and collision shapes closest_link: `clearance` is then the whole arm's);
// summary.json with `dof` = n, `robot_file`, `tool`, `final_rotation_error` (null without an
// orientation target), `min_self_clearance` (null without collision shapes).
std::string trajectoryCsv(const ChainSimResult& result);
nlohmann::ordered_json summaryJson(const ChainScenario& scenario, const RunMetrics& metrics);
nlohmann::ordered_json summaryJson(const ChainScenario& scenario, const ChainSimResult& result);

class ChainTrajectoryCsvWriter final : public ChainTrajectorySink {
 public:
  // `orientation`: the target has one (the pose columns are written).
  // `closest_link`: the arm has collision shapes and the scene obstacles (docs/outputs.md).
  ChainTrajectoryCsvWriter(const std::filesystem::path& file, int dof, bool orientation = false,
                           bool closest_link = false);
  // The columns the scenario's run writes.
  ChainTrajectoryCsvWriter(const std::filesystem::path& file, const ChainScenario& scenario);
  void record(const ChainStepRecord& row) override;
  void close() { file_.close(); }
  long rows() const { return file_.rows(); }
  std::uint64_t bytesWritten() const { return file_.bytesWritten(); }

 private:
  BufferedCsvFile file_;
  int dof_;
  bool orientation_;
  bool closest_link_;
};

// About how many bytes trajectory.csv of `rows` rows takes (an upper estimate) [bytes];
// `orientation`: an arm from a file with a pose target (the columns quat_*, target_quat_*,
// rot_error).
std::uint64_t expectedTrajectoryBytes(int dof, bool obstacles, long rows,
                                      bool orientation = false);

}  // namespace impnav
