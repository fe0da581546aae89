// trajectory.csv and summary.json of an arm from a file (io/outputs.hpp): the columns and fields
// of the thesis' 3-D arm, with n joints.
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "impnav/control/flags.hpp"
#include "impnav/io/outputs.hpp"
#include "output_parts.hpp"

namespace impnav {
namespace {

using namespace output_detail;  // NOLINT: shared with outputs.cpp

constexpr const char* kAxis[3] = {"x", "y", "z"};

// The pose columns (docs/poses.md), after the others, when the target has an orientation.
constexpr const char* kQuat[4] = {"w", "x", "y", "z"};

void appendHeader(fmt::memory_buffer& buf, int n, bool orientation) {
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "t");
  for (const char* a : kAxis) fmt::format_to(out, ",{}", a);
  for (const char* a : kAxis) fmt::format_to(out, ",target_{}", a);
  for (const char* col : {"q", "qd", "tau"})
    for (int i = 0; i < n; ++i) fmt::format_to(out, ",{}{}", col, i + 1);
  fmt::format_to(out, ",clearance,mode");
  for (const char* a : kAxis) fmt::format_to(out, ",sensed_{}", a);
  fmt::format_to(out, ",flags");
  if (orientation) {
    for (const char* a : kQuat) fmt::format_to(out, ",quat_{}", a);
    for (const char* a : kQuat) fmt::format_to(out, ",target_quat_{}", a);
    fmt::format_to(out, ",rot_error");
  }
  fmt::format_to(out, "\n");
}

void appendRow(fmt::memory_buffer& buf, const ChainStepRecord& r, int n, bool orientation) {
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "{}", r.t);
  for (int i = 0; i < 3; ++i) fmt::format_to(out, ",{}", r.x[i]);
  for (int i = 0; i < 3; ++i) fmt::format_to(out, ",{}", r.target[i]);
  for (const ChainVec* v : {&r.q, &r.qd, &r.tau})
    for (int i = 0; i < n; ++i) fmt::format_to(out, ",{}", (*v)[i]);
  if (r.has_obstacles)
    fmt::format_to(out, ",{}", r.clearance);
  else
    fmt::format_to(out, ",");
  fmt::format_to(out, ",{}", toString(r.mode));
  for (int i = 0; i < 3; ++i) {
    if (r.has_obstacles)
      fmt::format_to(out, ",{}", r.sensed[i]);
    else
      fmt::format_to(out, ",");
  }
  fmt::format_to(out, ",{}", flagsText(r.flags));
  if (orientation) {
    for (int i = 0; i < 4; ++i) fmt::format_to(out, ",{}", r.quat[i]);
    for (int i = 0; i < 4; ++i) fmt::format_to(out, ",{}", r.target_quat[i]);
    fmt::format_to(out, ",{}", r.rot_error);
  }
  fmt::format_to(out, "\n");
}

nlohmann::ordered_json chainVecJson(const ChainVec& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::ordered_json finiteOrNull(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::string trajectoryCsv(const ChainSimResult& result) {
  fmt::memory_buffer buf;
  const int n = result.records.empty() ? 0 : static_cast<int>(result.records.front().q.size());
  const bool orientation = !result.records.empty() && result.records.front().has_orientation;
  appendHeader(buf, n, orientation);
  for (const ChainStepRecord& r : result.records) appendRow(buf, r, n, orientation);
  return fmt::to_string(buf);
}

ChainTrajectoryCsvWriter::ChainTrajectoryCsvWriter(const std::filesystem::path& file, int dof,
                                                   bool orientation)
    : file_(file), dof_(dof), orientation_(orientation) {
  appendHeader(file_.buffer(), dof_, orientation_);
}

void ChainTrajectoryCsvWriter::record(const ChainStepRecord& row) {
  appendRow(file_.buffer(), row, dof_, orientation_);
  file_.rowDone();
}

nlohmann::ordered_json summaryJson(const ChainScenario& sc, const ChainSimResult& result) {
  return summaryJson(sc, result.metrics);
}

nlohmann::ordered_json summaryJson(const ChainScenario& sc, const RunMetrics& m) {
  const Chain& chain = *sc.chain;
  const int n = chain.dof;
  nlohmann::ordered_json j;
  j["scenario"] = sc.name;
  j["robot"] = sc.robot;
  putRunMetrics(j, m, true);
  j["description"] = sc.description;
  j["dof"] = n;
  j["robot_file"] = sc.robot_file;
  j["tool"] = chain.tool_link;
  j["start"] = vecJson<3>(sc.start_x);
  j["start_joints"] = chainVecJson(sc.start_q);
  nlohmann::ordered_json target = targetJson<3>(sc.target);
  if (sc.target_orientation) {
    const Eigen::Quaterniond& qt = *sc.target_orientation;
    target["orientation"] = {{"quaternion", {qt.w(), qt.x(), qt.y(), qt.z()}}};
  }
  j["target"] = target;
  j["obstacles"] = obstaclesJson<3>(sc.obstacles);
  nlohmann::ordered_json limits = nlohmann::ordered_json::array();
  nlohmann::ordered_json tl = nlohmann::ordered_json::array();
  for (int i = 0; i < n; ++i) {
    const ChainJoint& jt = chain.joints[i];
    limits.push_back({finiteOrNull(jt.q_min), finiteOrNull(jt.q_max)});
    tl.push_back(finiteOrNull(jt.effort_limit));
  }
  j["joint_limits"] = limits;
  j["torque_limits"] = tl;
  const ChainImpedanceParams& c = sc.controller;
  nlohmann::ordered_json ctrl;
  ctrl["type"] = "impedance";
  ctrl["stiffness"] = c.stiffness;
  ctrl["damping"] = c.damping;
  ctrl["repulsion"] = nullptr;
  ctrl["joint_limit_damping"] = c.joint_limit_damping;
  ctrl["nullspace"] = {{"posture", c.posture.size() == n ? chainVecJson(c.posture)
                                                         : nlohmann::ordered_json(nullptr)},
                       {"stiffness", c.nullspace_stiffness},
                       {"damping", c.nullspace_damping}};
  if (sc.orientation_gains.given)
    ctrl["orientation"] = {{"stiffness", sc.orientation_gains.stiffness},
                           {"damping", sc.orientation_gains.damping}};
  else
    ctrl["orientation"] = nullptr;
  ctrl["compensation"] = {{"coriolis", c.coriolis}, {"gravity", c.gravity}};
  j["controller"] = ctrl;
  j["simulation"] = simulationJson(sc.dt, sc.duration, sc.integrator, sc.record_every);
  j["tolerance"] = sc.tolerance;
  j["rotation_tolerance"] = sc.rotation_tolerance;
  putLateRunMetrics(j, m);
  return j;
}

}  // namespace impnav
