// Loading and validating scenario files (docs/scenario-format.md).
//
// The YAML is walked along the schema, never the other way round: every mapping is checked for
// unknown and duplicate keys before any of its values is read, every scalar is parsed strictly (no
// quoted numbers, no NaN or infinity, booleans only `true` / `false`), every value is checked
// against its domain, and then the scene as a whole (reachability, joint limits, obstacles over
// the start and over the target's whole path). The first problem found throws
// impnav::Error("<file>: <key path>: <reason> (line L)"); paths index lists from 0.
#include "impnav/io/scenario.hpp"

#include <filesystem>

#include "scenario_parts.hpp"

namespace impnav {
namespace {

using namespace scenario_io;  // NOLINT: the sections this file puts together

bool safeName(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > kMaxNameLength) return false;
  if (!yaml::validUtf8(name)) return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return c == '/' || c == '\\' || u < 32 || u == 127;
  });
}

template <int N>
Scenario<N> buildScenario(const Reader& r, const Map& top, const Map& robot,
                          const std::string& model_name, const std::string& origin) {
  Scenario<N> s;
  s.source = origin;

  if (auto v = top.get("name")) {
    s.name = r.text(*v);
    if (!safeName(s.name))
      r.fail(*v, fmt::format("\"{}\" is not a safe folder name: it must be 1 to {} bytes of "
                             "UTF-8 (this one is {}; letters beyond ASCII take 2 to 4), without "
                             "'/', '\\' or control characters, and not \".\" or \"..\"",
                             printableExcerpt(s.name), kMaxNameLength, s.name.size()));
  } else {
    s.name = std::filesystem::path(origin).stem().string();
    if (!safeName(s.name))
      r.fail(top.self().mark, "name", "name",
             fmt::format("the default (the file's stem, \"{}\") is not a safe folder name; set "
                         "name", printableExcerpt(s.name)));
  }
  if (auto v = top.get("description")) s.description = r.text(*v);

  s.arm = parseRobot<N>(r, robot, model_name);
  if (auto v = robot.get("joint_stops")) s.joint_stops = r.boolean(*v);
  Model<N> model;
  try {
    model = buildModel(s.arm);
  } catch (const Error& e) {
    r.fail(robot.self(), e.what());
  }

  // Blocks whose values do not depend on the others first, then the scene.
  if (auto v = top.get("obstacles")) s.obstacles = parseObstacles<N>(r, *v, model_name);

  if (auto v = top.get("controller")) {
    const Map c(r, *v, {"type", "stiffness", "damping", "repulsion", "joint_limit_damping",
                        "saturation", "navigation", "compensation", "singularity"});
    s.controller = parseController(r, c);
  }

  std::optional<Value> dt_value;
  if (auto v = top.get("simulation")) {
    const Map m(r, *v, {"dt", "duration", "integrator", "record_every"});
    if (auto x = m.get("dt")) {
      s.dt = r.number(*x, Domain::positive);
      dt_value = x;
    }
    if (auto x = m.get("duration")) s.duration = r.number(*x, Domain::positive);
    if (auto x = m.get("integrator"))
      s.integrator = *parseIntegrator(r.choice(*x, {"euler", "semi_implicit", "rk4"}));
    if (auto x = m.get("record_every"))
      s.record_every = r.integer(*x, 1, kMaxRecordEvery);
    const Value where = dt_value ? *dt_value : m.self();
    const std::string path = dt_value ? where.path : "simulation.dt";
    if (s.dt > s.duration)
      r.fail(where.mark, path, path,
             fmt::format("dt = {:g} s is larger than the duration {:g} s", s.dt, s.duration));
    if (s.duration / s.dt > kMaxSteps)
      r.fail(where.mark, path, path,
             fmt::format("duration / dt = {:.3g} steps is more than the {:g} allowed (the run "
                         "would exhaust memory and time); raise dt or shorten the duration",
                         s.duration / s.dt, kMaxSteps));
  }

  if (auto v = top.get("success")) {
    const Map m(r, *v, {"tolerance"});
    if (auto x = m.get("tolerance")) s.tolerance = r.number(*x, Domain::positive);
  }

  const Value start = top.require("start", fmt::format("the tool point (a list of {} numbers) or "
                                                       "{{joints: [...]}}", N));
  parseStart<N>(r, start, model, s);
  const Value target = top.require("target", fmt::format("the target point (a list of {} "
                                                         "numbers) or {{position, motion}}", N));
  const auto [position, motion] = parseTarget<N>(r, target, model_name, s.target);

  checkScene<N>(r, model, s, start, position, motion);
  return s;
}

AnyScenario parse(const std::string& yaml_text, const std::string& origin) {
  const Reader r(origin);
  const YAML::Node root = yaml::loadOneDocument(
      r, yaml_text, "a scenario", "the scenario is empty; it needs at least robot, start and target");
  const Map top(r, r.root(root),
                {"name", "description", "robot", "start", "target", "obstacles", "controller",
                 "simulation", "success"});
  const Value robot_value = top.require("robot", "a mapping with model: elbow3 | planar2");
  const Map robot(r, robot_value,
                  {"model", "base_height", "links", "gravity", "payload", "friction",
                   "joint_limits", "torque_limits", "joint_stops"});
  const std::string model =
      r.choice(robot.require("model", "elbow3 | planar2"), {"elbow3", "planar2"});
  if (model == "elbow3") return buildScenario<3>(r, top, robot, model, origin);
  return buildScenario<2>(r, top, robot, model, origin);
}


}  // namespace

AnyScenario parseScenario(const std::string& yaml_text, const std::string& origin) {
  try {
    return parse(yaml_text, origin);
  } catch (const YAML::Exception& e) {
    // Not expected (values are read through the checks above); still a message, never a crash.
    throw Error(fmt::format("{}: cannot read the YAML: {}", origin, e.what()));
  }
}

std::string readScenarioFile(const std::filesystem::path& file) {
  return yaml::readInputFile(file, "scenario file", kMaxFileBytes);
}

AnyScenario loadScenario(const std::filesystem::path& file) {
  return parseScenario(readScenarioFile(file), file.string());
}

}  // namespace impnav
