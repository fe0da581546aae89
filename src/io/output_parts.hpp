// What the writers of src/io/outputs.cpp (thesis arms) and src/io/chain_outputs.cpp (arms from
// files) share. Private to src/io.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "impnav/control/flags.hpp"
#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"
#include "impnav/geometry/sphere.hpp"
#include "impnav/sim/integrators.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav::output_detail {

inline constexpr std::size_t kCsvFlushBytes = 1u << 20;  // the writers' buffer [bytes]

template <int N>
nlohmann::ordered_json vecJson(const Vec<N>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < N; ++i) a.push_back(v[i]);
  return a;
}

inline nlohmann::ordered_json optJson(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

inline const char* motionName(TargetMotion m) {
  switch (m) {
    case TargetMotion::fixed: return "static";
    case TargetMotion::line: return "line";
    case TargetMotion::circle: return "circle";
  }
  return "?";
}

// summary.json's run metrics, from `reached` to `error`, in the contract's order
// (docs/outputs.md); `rotation`: an arm from a file (it takes pose targets), whose
// final_rotation_error follows final_error and min_self_clearance min_clearance.
inline void putRunMetrics(nlohmann::ordered_json& j, const RunMetrics& m, bool rotation) {
  j["reached"] = m.reached;
  j["time_to_reach"] = optJson(m.time_to_reach);
  j["final_error"] = m.final_error;
  if (rotation) j["final_rotation_error"] = optJson(m.final_rotation_error);
  j["min_clearance"] = optJson(m.min_clearance);
  if (rotation) j["min_self_clearance"] = optJson(m.min_self_clearance);
  j["max_abs_torque"] = m.max_abs_torque;
  j["torque_limit_exceeded"] = m.torque_limit_exceeded;
  j["max_path_deviation"] = optJson(m.max_path_deviation);
  j["path_length"] = m.path_length;
  j["max_joint_limit_excursion"] = m.max_joint_limit_excursion;
  j["trap_detected"] = m.trap_detected;
  j["navigation_time"] = m.navigation_time;
  j["steps"] = m.steps;
  j["wall_time_s"] = m.wall_time_s;
  // impnav's additions
  j["status"] = m.status;
  if (m.error) {
    j["error"] = {{"step", m.error->step}, {"time", m.error->time}, {"reason", m.error->reason}};
  } else {
    j["error"] = nullptr;
  }
}

// The metrics summary.json lists last: overshoot .. flags_count.
inline void putLateRunMetrics(nlohmann::ordered_json& j, const RunMetrics& m) {
  j["overshoot"] = optJson(m.overshoot);
  j["max_commanded_torque"] = m.max_commanded_torque;
  j["max_tracking_error_last_period"] = optJson(m.max_tracking_error_last_period);
  nlohmann::ordered_json fc;
  for (int b = 0; b < kFlagCount; ++b) fc[flagName(b)] = m.flag_steps[static_cast<std::size_t>(b)];
  j["flags_count"] = fc;
}

// `target`: position, motion and the motion's parameters.
template <int N>
nlohmann::ordered_json targetJson(const Target<N>& t) {
  nlohmann::ordered_json target;
  target["position"] = vecJson<N>(t.position);
  target["motion"] = motionName(t.motion);
  if (t.motion == TargetMotion::circle) {
    target["radius"] = t.radius;
    target["omega"] = t.omega;
  }
  if (t.motion == TargetMotion::line) target["velocity"] = vecJson<N>(t.velocity);
  return target;
}

template <int N>
nlohmann::ordered_json obstaclesJson(const std::vector<Obstacle<N>>& obstacles) {
  nlohmann::ordered_json obs = nlohmann::ordered_json::array();
  for (const Obstacle<N>& o : obstacles)
    obs.push_back({{"center", vecJson<N>(o.center)}, {"radius", o.radius}});
  return obs;
}

inline nlohmann::ordered_json simulationJson(double dt, double duration, Integrator integrator,
                                             int record_every) {
  return {{"dt", dt}, {"duration", duration}, {"integrator", std::string(toString(integrator))},
          {"record_every", record_every}};
}

}  // namespace impnav::output_detail
