// The sections of a scenario file, private to src/io/scenario*.cpp: the robot
// (scenario_robot.cpp), the scene -- start, target, obstacles and the check of the whole
// (scenario_scene.cpp), the controller (scenario_controller.cpp); scenario.cpp reads the file,
// the name and the simulation block and puts the sections together.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/io/yaml_reader.hpp"
#include "impnav/model/model.hpp"
#include "impnav/sim/chain_scenario.hpp"
#include "impnav/sim/scenario.hpp"

namespace impnav::scenario_io {

inline constexpr double kMaxSteps = 5e7;                       // duration / dt beyond this: error
inline constexpr std::uintmax_t kMaxFileBytes = 4u << 20;      // a scenario is a few dozen lines
inline constexpr double kMaxRecordEvery = 1e9;
inline constexpr std::size_t kMaxNameLength = 200;
inline constexpr std::size_t kMaxObstacles = 1000;
inline constexpr double kMaxObstacleExtent = 1e3;              // m: |centre coordinate|, radius
inline constexpr double kTargetSampleSpacing = 5e-4;           // m between checked target positions
inline constexpr double kMaxTargetSamples = 2e5;

using yaml::describe;
using yaml::Domain;
using yaml::Map;
using yaml::plainNumber;
using yaml::Reader;
using yaml::Value;

template <int N>
std::string pointText(const Vec<N>& x) {
  std::string s = "(";
  for (int i = 0; i < N; ++i) s += fmt::format("{}{:g}", i ? ", " : "", x[i]);
  return s + ")";
}

// An N-vector: exactly N numbers (the arm's task-space dimension, or one per joint).
template <int N>
Vec<N> vector(const Reader& r, const Value& v, std::string_view robot, std::string_view what,
              Domain d = Domain::any) {
  const std::vector<double> xs = r.numbers(v, N, robot, what, d);
  Vec<N> out;
  for (int i = 0; i < N; ++i) out[i] = xs[static_cast<std::size_t>(i)];
  return out;
}

// One number for every joint, or a list of N.
template <int N>
Vec<N> perJoint(const Reader& r, const Value& v, std::string_view robot, Domain d) {
  if (v.node.IsSequence()) return vector<N>(r, v, robot, "numbers (one per joint)", d);
  if (!plainNumber(v.node))
    r.fail(v, fmt::format("expected {} for every joint or a list of {}, got {}",
                          yaml::domainText(d), N, describe(v.node)));
  return Vec<N>::Constant(r.number(v, d));
}

// `robot`: the built-in arm `model` with the file's overrides, checked by checkParameters.
template <int N>
ArmParameters<N> parseRobot(const Reader& r, const Map& robot, const std::string& model);

// `start`: a tool point (resolved by inverse kinematics) or {joints: [...]}.
template <int N>
void parseStart(const Reader& r, const Value& v, const Model<N>& model, Scenario<N>& s);

// `target`; returns the Value of the target's position and of its motion block (if any), for
// messages.
// With `orientation` not null the target may have an `orientation` key (arms from files): its
// Value is stored there.
template <int N>
std::pair<Value, std::optional<Value>> parseTarget(const Reader& r, const Value& v,
                                                   const std::string& robot, Target<N>& t,
                                                   std::optional<Value>* orientation = nullptr);

// `obstacles` of a thesis arm: a list of spheres {center, radius} (`shape: sphere` allowed); the
// other shapes and `velocity` are refused naming the key (they are for arms from files).
template <int N>
std::vector<Obstacle<N>> parseObstacles(const Reader& r, const Value& v, const std::string& robot);

// `obstacles` of an arm from a file: spheres ({center, radius}, or shape: sphere), boxes,
// capsules, cylinders and planes, each optionally with a constant `velocity`
// (docs/scenario-format.md). Degenerate shapes fail naming the key.
std::vector<ChainObstacle> parseShapeObstacles(const Reader& r, const Value& v,
                                               const std::string& robot);

// An orientation {quaternion: [w, x, y, z]} or {rpy: [r, p, y]} (fixed axes x-y-z, rad).
Eigen::Quaterniond parseOrientation(const Reader& r, const Value& v);

// The start and every position the target takes must be reachable, within the joint limits and
// outside every obstacle.
template <int N>
void checkScene(const Reader& r, const Model<N>& model, const Scenario<N>& s, const Value& start,
                const Value& position, const std::optional<Value>& motion);

// `controller`.
ControllerParams parseController(const Reader& r, const Map& c);
// `controller.navigation {gain, trap_speed, trap_time}` (the thesis arms' and the chains'), from
// the block's Map (whose allowed keys the caller chose: arms from files have more).
NavigationParams parseNavigation(const Reader& r, const Map& m);

// `name` (default: the file's stem, which must be a safe folder name) and `description`.
void parseNaming(const Reader& r, const Map& top, const std::string& origin, std::string& name,
                 std::string& description);
// `simulation`: dt, duration, integrator, record_every (and their checks together).
void parseSimulation(const Reader& r, const Map& top, double& dt, double& duration,
                     Integrator& integrator, int& record_every);
// `success`: tolerance; rotation_tolerance only where `rotation_tolerance` is not null (arms
// from files).
void parseSuccess(const Reader& r, const Map& top, double& tolerance, double* rotation_tolerance);

// A scenario of an arm from a file (robot.model panda | ur5e, or robot.file): the whole of it,
// scenario_chain.cpp.
ChainScenario buildChainScenario(const Reader& r, const Map& top, const Map& robot,
                                 const std::string& origin);

}  // namespace impnav::scenario_io
