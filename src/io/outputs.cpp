#include "impnav/io/outputs.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "output_parts.hpp"

namespace impnav {
namespace {

using namespace output_detail;  // NOLINT: shared with chain_outputs.cpp

template <int N>
void appendCsvHeader(fmt::memory_buffer& buf) {
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "t");
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",{}", kAxis[i]);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",target_{}", kAxis[i]);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",q{}", i + 1);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",qd{}", i + 1);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",tau{}", i + 1);
  fmt::format_to(out, ",clearance,mode");
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",sensed_{}", kAxis[i]);
  fmt::format_to(out, ",flags\n");
}

template <int N>
void appendCsvRow(fmt::memory_buffer& buf, const StepRecord<N>& r) {
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "{}", r.t);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",{}", r.x[i]);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",{}", r.target[i]);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",{}", r.q[i]);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",{}", r.qd[i]);
  for (int i = 0; i < N; ++i) fmt::format_to(out, ",{}", r.tau[i]);
  if (r.has_obstacles)
    fmt::format_to(out, ",{}", r.clearance);
  else
    fmt::format_to(out, ",");
  fmt::format_to(out, ",{}", toString(r.mode));
  for (int i = 0; i < N; ++i) {
    if (r.has_obstacles)
      fmt::format_to(out, ",{}", r.sensed[i]);
    else
      fmt::format_to(out, ",");
  }
  fmt::format_to(out, ",{}\n", flagsText(r.flags));
}

}  // namespace

template <int N>
std::string trajectoryCsv(const SimResult<N>& result) {
  fmt::memory_buffer buf;
  appendCsvHeader<N>(buf);
  for (const StepRecord<N>& r : result.records) appendCsvRow<N>(buf, r);
  return fmt::to_string(buf);
}

BufferedCsvFile::BufferedCsvFile(const std::filesystem::path& file) : file_(file) {
  f_ = std::fopen(file.c_str(), "wb");
  if (!f_) throw Error(fmt::format("{}: cannot write: {}", file.string(), std::strerror(errno)));
  buf_.reserve(kCsvFlushBytes + 4096);
}

BufferedCsvFile::~BufferedCsvFile() {
  if (f_) std::fclose(f_);
}

void BufferedCsvFile::rowDone() {
  ++rows_;
  if (buf_.size() >= kCsvFlushBytes) flush();
}

void BufferedCsvFile::flush() {
  if (!f_) throw Error(fmt::format("{}: written after it was closed", file_.string()));
  const bool ok = std::fwrite(buf_.data(), 1, buf_.size(), f_) == buf_.size();
  bytes_ += buf_.size();
  buf_.clear();
  if (!ok) throw Error(fmt::format("{}: write failed: {}", file_.string(), std::strerror(errno)));
}

void BufferedCsvFile::close() {
  flush();
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!closed) throw Error(fmt::format("{}: write failed: {}", file_.string(), std::strerror(errno)));
}

template <int N>
TrajectoryCsvWriter<N>::TrajectoryCsvWriter(const std::filesystem::path& file) : file_(file) {
  appendCsvHeader<N>(file_.buffer());
}

template <int N>
void TrajectoryCsvWriter<N>::record(const StepRecord<N>& row) {
  appendCsvRow<N>(file_.buffer(), row);
  file_.rowDone();
}

std::uint64_t expectedTrajectoryBytes(int dof, bool obstacles, long rows, bool orientation) {
  // Measured on the bundled scenarios: 189..226 bytes a row for planar2 and 277..309 for elbow3
  // without obstacles, 249..257 and 350..384 with them; the upper ends, rounded up.
  // Arms from files (more joints): 19 bytes a number (the longest rows of the Panda and UR5e
  // examples: 543 and 499 bytes; 735 with the 9 pose columns quat_*, target_quat_*, rot_error).
  const double numbers = 7.0 + 3.0 * dof + (obstacles ? 4.0 : 0.0) + (orientation ? 9.0 : 0.0);
  const double per_row = dof == 2   ? (obstacles ? 280.0 : 230.0)
                         : dof == 3 ? (obstacles ? 390.0 : 310.0)
                                    : 19.0 * numbers + 40.0;
  return static_cast<std::uint64_t>(per_row * static_cast<double>(std::max(rows, 0L)));
}

template <int N>
nlohmann::ordered_json summaryJson(const Scenario<N>& sc, const SimResult<N>& result) {
  return summaryJson(sc, result.metrics);
}

template <int N>
nlohmann::ordered_json summaryJson(const Scenario<N>& sc, const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["robot"] = sc.arm.name;
  putRunMetrics(j, m, false);
  j["description"] = sc.description;
  j["dof"] = N;
  j["start"] = vecJson<N>(sc.start_x);
  j["start_joints"] = vecJson<N>(sc.start_q);
  j["target"] = targetJson<N>(sc.target);
  j["obstacles"] = obstaclesJson<N>(sc.obstacles);
  nlohmann::ordered_json limits = nlohmann::ordered_json::array(), tl = nlohmann::ordered_json::array();
  for (int i = 0; i < N; ++i) {
    limits.push_back({sc.arm.q_min[i], sc.arm.q_max[i]});
    tl.push_back(std::isfinite(sc.arm.tau_max[i]) ? nlohmann::ordered_json(sc.arm.tau_max[i])
                                                  : nlohmann::ordered_json(nullptr));
  }
  j["joint_limits"] = limits;
  j["torque_limits"] = tl;
  const ControllerParams& c = sc.controller;
  nlohmann::ordered_json ctrl;
  ctrl["type"] = c.type == ControllerType::impedance ? "impedance" : "joint_pd";
  ctrl["stiffness"] = c.stiffness;
  ctrl["damping"] = c.damping;
  if (c.repulsion.enabled)
    ctrl["repulsion"] = {{"gain", c.repulsion.gain}, {"range", c.repulsion.range},
                         {"damping", c.repulsion.damping}};
  else
    ctrl["repulsion"] = nullptr;
  ctrl["joint_limit_damping"] = c.joint_limit_damping;
  ctrl["saturation"] = c.saturation == Saturation::rescale ? "rescale" : "none";
  if (c.navigation.enabled)
    ctrl["navigation"] = {{"gain", c.navigation.gain}, {"trap_speed", c.navigation.trap_speed},
                          {"trap_time", c.navigation.trap_time}};
  else
    ctrl["navigation"] = nullptr;
  ctrl["compensation"] = {
      {"inertia", c.compensation.inertia_identity ? nlohmann::ordered_json("none")
                                                  : nlohmann::ordered_json(c.compensation.inertia_scale)},
      {"coriolis", c.compensation.coriolis},
      {"gravity", c.compensation.gravity},
      {"friction", c.compensation.friction}};
  j["controller"] = ctrl;
  j["simulation"] = simulationJson(sc.dt, sc.duration, sc.integrator, sc.record_every);
  j["tolerance"] = sc.tolerance;
  putLateRunMetrics(j, m);
  return j;
}

template std::string trajectoryCsv(const SimResult<2>&);
template std::string trajectoryCsv(const SimResult<3>&);
template nlohmann::ordered_json summaryJson(const Scenario<2>&, const SimResult<2>&);
template nlohmann::ordered_json summaryJson(const Scenario<3>&, const SimResult<3>&);
template nlohmann::ordered_json summaryJson(const Scenario<2>&, const RunMetrics&);
template nlohmann::ordered_json summaryJson(const Scenario<3>&, const RunMetrics&);
template class TrajectoryCsvWriter<2>;
template class TrajectoryCsvWriter<3>;

}  // namespace impnav
