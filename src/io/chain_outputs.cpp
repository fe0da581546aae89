// trajectory.csv and summary.json of an arm from a file (io/outputs.hpp): the columns and fields
// of the thesis' 3-D arm, with n joints.
#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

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

// A link name as one CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csvField(std::string_view s) {
  if (s.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

void appendHeader(fmt::memory_buffer& buf, int n, bool orientation, bool closest_link) {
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
  if (closest_link) fmt::format_to(out, ",closest_link");
  fmt::format_to(out, "\n");
}

void appendRow(fmt::memory_buffer& buf, const ChainStepRecord& r, int n, bool orientation,
               bool closest_link) {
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
  if (closest_link) fmt::format_to(out, ",{}", csvField(r.closest_link));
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

// An obstacle with the scenario file's keys: a sphere at rest {center, radius} as for the thesis
// arms; the other shapes {shape, ...}; `velocity` when it moves.
nlohmann::ordered_json chainObstacleJson(const ChainObstacle& o) {
  nlohmann::ordered_json j;
  const geometry::Shape& s = o.shape.shape;
  if (const auto* v = std::get_if<geometry::Sphere>(&s)) {
    j["center"] = vecJson<3>(v->center);
    j["radius"] = v->radius;
  } else if (const auto* b = std::get_if<geometry::Box>(&s)) {
    const Eigen::Quaterniond q(b->rotation);
    const double w = q.w() < 0.0 ? -1.0 : 1.0;
    j["shape"] = "box";
    j["center"] = vecJson<3>(b->center);
    j["size"] = vecJson<3>(b->size);
    j["orientation"] = {{"quaternion", {w * q.w(), w * q.x(), w * q.y(), w * q.z()}}};
  } else if (const auto* c = std::get_if<geometry::Capsule>(&s)) {
    j["shape"] = "capsule";
    j["from"] = vecJson<3>(c->a);
    j["to"] = vecJson<3>(c->b);
    j["radius"] = c->radius;
  } else if (const auto* y = std::get_if<geometry::Cylinder>(&s)) {
    j["shape"] = "cylinder";
    j["center"] = vecJson<3>(y->center);
    j["axis"] = vecJson<3>(y->axis);
    j["height"] = y->height;
    j["radius"] = y->radius;
  } else if (const auto* h = std::get_if<geometry::HalfSpace>(&s)) {
    j["shape"] = "plane";
    j["point"] = vecJson<3>(h->point);
    j["normal"] = vecJson<3>(h->normal);
  }
  if (o.moving()) j["velocity"] = vecJson<3>(o.shape.velocity);
  return j;
}

nlohmann::ordered_json chainObstaclesJson(const std::vector<ChainObstacle>& obstacles) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (const ChainObstacle& o : obstacles) a.push_back(chainObstacleJson(o));
  return a;
}

}  // namespace

std::string trajectoryCsv(const ChainSimResult& result) {
  fmt::memory_buffer buf;
  const int n = result.records.empty() ? 0 : static_cast<int>(result.records.front().q.size());
  const bool orientation = !result.records.empty() && result.records.front().has_orientation;
  const bool closest = !result.records.empty() && result.records.front().has_obstacles &&
                       !result.records.front().closest_link.empty();
  appendHeader(buf, n, orientation, closest);
  for (const ChainStepRecord& r : result.records) appendRow(buf, r, n, orientation, closest);
  return fmt::to_string(buf);
}

ChainTrajectoryCsvWriter::ChainTrajectoryCsvWriter(const std::filesystem::path& file, int dof,
                                                   bool orientation, bool closest_link)
    : file_(file), dof_(dof), orientation_(orientation), closest_link_(closest_link) {
  appendHeader(file_.buffer(), dof_, orientation_, closest_link_);
}

ChainTrajectoryCsvWriter::ChainTrajectoryCsvWriter(const std::filesystem::path& file,
                                                   const ChainScenario& sc)
    : ChainTrajectoryCsvWriter(file, sc.dof(), sc.target_orientation.has_value(),
                               sc.hasShapes() && !sc.obstacles.empty()) {}

void ChainTrajectoryCsvWriter::record(const ChainStepRecord& row) {
  appendRow(file_.buffer(), row, dof_, orientation_, closest_link_);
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
  j["obstacles"] = chainObstaclesJson(sc.obstacles);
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
  auto lawJson = [](const RepulsionParams& p) {
    return p.enabled ? nlohmann::ordered_json{{"gain", p.gain}, {"range", p.range},
                                              {"damping", p.damping}}
                     : nlohmann::ordered_json(nullptr);
  };
  ctrl["repulsion"] = lawJson(sc.repulsion.obstacles);
  // The whole-arm options (src/io/scenario_chain.cpp parseChainOptions) are written only when
  // not at their defaults, as before their keys existed.
  if (sc.repulsion.obstacles.enabled && sc.repulsion.coupling == PairCoupling::stacked)
    ctrl["repulsion"]["coupling"] = "stacked";
  ctrl["joint_limit_damping"] = c.joint_limit_damping;
  if (sc.joint_stops && sc.stop_model) ctrl["joint_stops"] = true;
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
  if (c.saturation == Saturation::rescale)  // (absent for none, as before the key existed here)
    ctrl["saturation"] = "rescale";
  if (sc.hasShapes()) ctrl["self_collision"] = lawJson(sc.repulsion.self);
  if (sc.joint_limit_repulsion.enabled)  // (absent when off, as before the key existed)
    ctrl["joint_limit_repulsion"] = lawJson(sc.joint_limit_repulsion);
  if (sc.navigation.enabled) {  // (absent when off, as before the key existed for these arms)
    nlohmann::ordered_json nav = {{"gain", sc.navigation.gain},
                                  {"trap_speed", sc.navigation.trap_speed},
                                  {"trap_time", sc.navigation.trap_time}};
    if (sc.navigation_stall_by_progress) nav["stall"] = "progress";
    if (sc.navigation_every_held_link) nav["held_links"] = "every";
    if (!sc.navigation_link_attraction) nav["link_attraction"] = false;
    ctrl["navigation"] = nav;
  }
  j["controller"] = ctrl;
  j["simulation"] = simulationJson(sc.dt, sc.duration, sc.integrator, sc.record_every);
  j["tolerance"] = sc.tolerance;
  j["rotation_tolerance"] = sc.rotation_tolerance;
  putLateRunMetrics(j, m);
  // Only for an arm whose joints have velocity limits (docs/outputs.md): the thesis arms' and
  // a file's without limits keep their summaries as they were.
  if (m.max_joint_speed_ratio && m.max_joint_speed_joint >= 0 && m.max_joint_speed_joint < n) {
    j["max_joint_speed_ratio"] = *m.max_joint_speed_ratio;
    j["max_joint_speed_joint"] = chain.joints[m.max_joint_speed_joint].name;
    j["joint_speed_limit_exceeded"] = m.joint_speed_limit_steps > 0;
    j["joint_speed_limit_steps"] = m.joint_speed_limit_steps;
  }
  return j;
}

}  // namespace impnav
