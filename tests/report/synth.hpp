// Synthesized run directories (docs/outputs.md) for the report and plot tests: a trajectory.csv
// and a summary.json that look like a real run of planar2 or elbow3 (consistent tool point and
// joints through the closed-form kinematics of shared/spec/robots.md), without the simulator.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace impnav::testing {

struct SynthRun {
  std::string name = "synth";
  int dims = 2;                           // 2: planar2, 3: elbow3
  std::vector<double> start = {0.40, 0.20};
  std::vector<double> target = {0.30, -0.25};
  double duration = 8.0;                  // [s]
  double dt = 0.004;                      // [s]
  double omega = 2.0;                     // approach: critically damped with this ωn [rad/s]
  // One obstacle on the way (radius 0 = none); the path bulges around it by `bulge` [m].
  std::vector<double> obstacle_center;
  double obstacle_radius = 0.0;
  double bulge = 0.0;
  double repulsion_range = 0.1;
  double circle_radius = 0.0;             // > 0: the target moves on a circle around `target`
  double circle_omega = 0.3;
  double stop_at = -1.0;                  // > 0: the run "blows up" at this time (status 3)
  std::vector<double> torque_limits;      // empty = unlimited
  double torque_scale = 1.0;
  double navigation_from = -1.0, navigation_to = -1.0;  // a window in navigation mode
  double overshoot = 0.0;
  bool reached = true;
};

// The two scenes the report and plot tests draw most: planar2 around a circle, elbow3 around a
// sphere (with the straight run they bend away from: obstacle_radius = 0, bulge = 0).
inline SynthRun planarAroundCircle(std::string name) {
  SynthRun s;
  s.name = std::move(name);
  s.obstacle_center = {0.35, -0.02};
  s.obstacle_radius = 0.05;
  s.bulge = 0.09;
  return s;
}

inline SynthRun spatialAroundSphere(std::string name) {
  SynthRun s;
  s.name = std::move(name);
  s.dims = 3;
  s.start = {0.25, 0.25, 0.30};
  s.target = {0.50, -0.10, 0.25};
  s.obstacle_center = {0.4, 0.0, 0.25};
  s.obstacle_radius = 0.05;
  s.bulge = 0.07;
  s.repulsion_range = 0.05;
  return s;
}

namespace detail {

inline std::vector<double> ik(int dims, const std::vector<double>& p) {
  if (dims == 2) {  // planar2, L1 = L2 = 0.3, q2 >= 0
    const double l1 = 0.3, l2 = 0.3;
    const double c2 = std::clamp((p[0] * p[0] + p[1] * p[1] - l1 * l1 - l2 * l2) / (2 * l1 * l2),
                                 -1.0, 1.0);
    const double q2 = std::acos(c2);
    const double q1 = std::atan2(p[1], p[0]) - std::atan2(l2 * std::sin(q2), l1 + l2 * c2);
    return {q1, q2};
  }
  // elbow3: L1 = 0.19, L2 = L3 = 0.3, elbow-down branch q3 <= 0
  const double l1 = 0.19, l2 = 0.3, l3 = 0.3;
  const double r = std::hypot(p[0], p[1]), h = p[2] - l1;
  const double c3 = std::clamp((r * r + h * h - l2 * l2 - l3 * l3) / (2 * l2 * l3), -1.0, 1.0);
  const double q3 = -std::acos(c3);
  const double q2 = std::atan2(h, r) - std::atan2(l3 * std::sin(q3), l2 + l3 * std::cos(q3));
  return {std::atan2(p[1], p[0]), q2, q3};
}

inline nlohmann::json vec(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace detail

// Writes DIR/trajectory.csv and DIR/summary.json; returns DIR.
inline std::filesystem::path writeSynthRun(const std::filesystem::path& dir, const SynthRun& s) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  const int n = s.dims;
  const char* axis[] = {"x", "y", "z"};
  const bool obstacle = s.obstacle_radius > 0.0;

  std::ofstream csv(dir / "trajectory.csv", std::ios::binary | std::ios::trunc);
  csv << "t";
  for (int d = 0; d < n; ++d) csv << ',' << axis[d];
  for (int d = 0; d < n; ++d) csv << ",target_" << axis[d];
  for (int j = 1; j <= n; ++j) csv << ",q" << j;
  for (int j = 1; j <= n; ++j) csv << ",qd" << j;
  for (int j = 1; j <= n; ++j) csv << ",tau" << j;
  csv << ",clearance,mode";
  for (int d = 0; d < n; ++d) csv << ",sensed_" << axis[d];
  csv << ",flags\n";

  const long steps = std::lround(s.duration / s.dt);
  std::vector<double> q_prev = detail::ik(n, s.start), qd(static_cast<std::size_t>(n), 0.0);
  double min_clear = 1e9, max_dev = 0.0, length = 0.0, t_reach = -1.0, final_error = 0.0;
  std::vector<double> max_tau(static_cast<std::size_t>(n), 0.0), p_prev = s.start;
  long rows = 0;
  std::vector<double> p(static_cast<std::size_t>(n)), goal(static_cast<std::size_t>(n));
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * s.dt;
    if (s.stop_at > 0.0 && t > s.stop_at) break;
    // progress along the segment: critically damped approach, optional overshoot
    const double w = s.omega;
    double a = 1.0 - (1.0 + w * t) * std::exp(-w * t);
    a += s.overshoot * std::sin(std::min(t * w / 4.0, 3.14159265)) * std::exp(-0.3 * t);
    if (!s.reached) a *= 0.7;
    for (int d = 0; d < n; ++d) {
      goal[d] = s.target[d];
      if (s.circle_radius > 0.0 && d < 2)
        goal[d] += s.circle_radius * (d == 0 ? std::cos(s.circle_omega * t) - 1.0
                                             : std::sin(s.circle_omega * t));
      p[d] = s.start[d] + a * (goal[d] - s.start[d]);
    }
    if (obstacle && s.bulge != 0.0) {  // sideways bulge in the x–y plane, largest mid-way
      const double dx = s.target[0] - s.start[0], dy = s.target[1] - s.start[1];
      const double len = std::hypot(dx, dy);
      const double bump = s.bulge * std::sin(3.14159265 * std::clamp(a, 0.0, 1.0));
      p[0] += -dy / len * bump;
      p[1] += dx / len * bump;
    }
    const std::vector<double> q = detail::ik(n, p);
    for (int j = 0; j < n; ++j) qd[j] = k == 0 ? 0.0 : (q[j] - q_prev[j]) / s.dt;
    std::vector<double> tau(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
      tau[j] = s.torque_scale * (0.8 / (j + 1)) * std::exp(-w * t) * (1.0 - w * t) *
                   std::cos(0.7 * j + 0.3) + (n == 3 && j > 0 ? 2.9 - 0.8 * j : 0.0);
      if (!s.torque_limits.empty()) tau[j] = std::clamp(tau[j], -s.torque_limits[j],
                                                        s.torque_limits[j]);
      max_tau[j] = std::max(max_tau[j], std::abs(tau[j]));
    }
    double clearance = 0.0;
    std::vector<double> sensed(static_cast<std::size_t>(n));
    if (obstacle) {
      double r2 = 0.0;
      for (int d = 0; d < n; ++d) r2 += (p[d] - s.obstacle_center[d]) * (p[d] - s.obstacle_center[d]);
      const double r = std::sqrt(r2);
      clearance = r - s.obstacle_radius;
      for (int d = 0; d < n; ++d)
        sensed[d] = s.obstacle_center[d] + (p[d] - s.obstacle_center[d]) * s.obstacle_radius / r;
      min_clear = std::min(min_clear, clearance);
    }
    const bool nav = t >= s.navigation_from && t < s.navigation_to;
    csv << fmt::format("{}", t);
    for (int d = 0; d < n; ++d) csv << fmt::format(",{}", p[d]);
    for (int d = 0; d < n; ++d) csv << fmt::format(",{}", goal[d]);
    for (int j = 0; j < n; ++j) csv << fmt::format(",{}", q[j]);
    for (int j = 0; j < n; ++j) csv << fmt::format(",{}", qd[j]);
    for (int j = 0; j < n; ++j) csv << fmt::format(",{}", tau[j]);
    csv << (obstacle ? fmt::format(",{}", clearance) : std::string(","));
    csv << (nav ? ",navigation" : ",impedance");
    for (int d = 0; d < n; ++d) csv << (obstacle ? fmt::format(",{}", sensed[d]) : std::string(","));
    csv << (nav ? ",trap\n" : ",\n");

    double e2 = 0.0, step2 = 0.0;
    for (int d = 0; d < n; ++d) {
      e2 += (p[d] - goal[d]) * (p[d] - goal[d]);
      step2 += (p[d] - p_prev[d]) * (p[d] - p_prev[d]);
    }
    final_error = std::sqrt(e2);
    length += std::sqrt(step2);
    if (final_error > 0.002) t_reach = -1.0;
    else if (t_reach < 0.0) t_reach = t;
    // deviation from the straight segment start→target
    double seg2 = 0.0, proj = 0.0;
    for (int d = 0; d < n; ++d) {
      seg2 += (s.target[d] - s.start[d]) * (s.target[d] - s.start[d]);
      proj += (p[d] - s.start[d]) * (s.target[d] - s.start[d]);
    }
    const double u = std::clamp(proj / seg2, 0.0, 1.0);
    double dev2 = 0.0;
    for (int d = 0; d < n; ++d) {
      const double c = s.start[d] + u * (s.target[d] - s.start[d]);
      dev2 += (p[d] - c) * (p[d] - c);
    }
    max_dev = std::max(max_dev, std::sqrt(dev2));
    q_prev = q;
    p_prev = p;
    ++rows;
  }
  csv.close();

  using nlohmann::json;
  json j;
  j["scenario"] = s.name;
  j["robot"] = n == 2 ? "planar2" : "elbow3";
  const bool blew_up = s.stop_at > 0.0;
  j["reached"] = !blew_up && t_reach >= 0.0;
  j["time_to_reach"] = (!blew_up && t_reach >= 0.0) ? json(t_reach) : json(nullptr);
  j["final_error"] = final_error;
  j["min_clearance"] = obstacle ? json(min_clear) : json(nullptr);
  j["max_abs_torque"] = detail::vec(max_tau);
  j["torque_limit_exceeded"] = false;
  j["max_path_deviation"] = s.circle_radius > 0.0 ? json(nullptr) : json(max_dev);
  j["path_length"] = length;
  j["max_joint_limit_excursion"] = 0.0;
  j["trap_detected"] = s.navigation_from >= 0.0;
  j["navigation_time"] = s.navigation_from >= 0.0 ? s.navigation_to - s.navigation_from : 0.0;
  j["steps"] = rows;
  j["wall_time_s"] = 0.01;
  j["status"] = blew_up ? 3 : 0;
  j["error"] = blew_up ? json{{"step", rows}, {"time", s.stop_at},
                              {"reason", "state not finite (q2 = nan)"}}
                       : json(nullptr);
  j["description"] = "synthesized for the report tests";
  j["dof"] = n;
  j["start"] = detail::vec(s.start);
  j["start_joints"] = detail::vec(detail::ik(n, s.start));
  j["target"] = {{"position", detail::vec(s.target)},
                 {"motion", s.circle_radius > 0.0 ? "circle" : "static"}};
  json obstacles = json::array();
  if (obstacle)
    obstacles.push_back({{"center", detail::vec(s.obstacle_center)},
                         {"radius", s.obstacle_radius}});
  j["obstacles"] = obstacles;
  j["joint_limits"] = n == 2 ? json::parse("[[-3.14159, 3.14159], [-3.14159, 3.14159]]")
                             : json::parse("[[-1.92, 1.92], [-0.47, 1.484], [-2.13, 0.0]]");
  json limits = json::array();
  for (int k = 0; k < n; ++k)
    limits.push_back(s.torque_limits.empty() ? json(nullptr) : json(s.torque_limits[k]));
  j["torque_limits"] = limits;
  j["controller"] = {{"type", "impedance"}, {"stiffness", 4.0}, {"damping", 4.0}};
  if (obstacle)
    j["controller"]["repulsion"] = {{"gain", 500.0}, {"range", s.repulsion_range},
                                    {"damping", 20.0}};
  j["simulation"] = {{"dt", s.dt}, {"duration", s.duration}, {"integrator", "euler"}};
  j["tolerance"] = 0.002;
  j["overshoot"] = s.circle_radius > 0.0 ? json(nullptr) : json(s.overshoot * 0.05);
  j["max_commanded_torque"] = detail::vec(max_tau);
  j["flags_count"] = {{"rescaled", 0}, {"saturated", 0}};
  std::ofstream(dir / "summary.json", std::ios::binary | std::ios::trunc) << j.dump(2) << "\n";
  return dir;
}

}  // namespace impnav::testing
