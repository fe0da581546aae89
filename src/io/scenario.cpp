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

}  // namespace

namespace scenario_io {

void parseNaming(const Reader& r, const Map& top, const std::string& origin, std::string& name,
                 std::string& description) {
  if (auto v = top.get("name")) {
    name = r.text(*v);
    if (!safeName(name))
      r.fail(*v, fmt::format("\"{}\" is not a safe folder name: it must be 1 to {} bytes of "
                             "UTF-8 (this one is {}; letters beyond ASCII take 2 to 4), without "
                             "'/', '\\' or control characters, and not \".\" or \"..\"",
                             printableExcerpt(name), kMaxNameLength, name.size()));
  } else {
    name = std::filesystem::path(origin).stem().string();
    if (!safeName(name))
      r.fail(top.self().mark, "name", "name",
             fmt::format("the default (the file's stem, \"{}\") is not a safe folder name; set "
                         "name", printableExcerpt(name)));
  }
  if (auto v = top.get("description")) description = r.text(*v);
}

void parseSimulation(const Reader& r, const Map& top, double& dt, double& duration,
                     Integrator& integrator, int& record_every) {
  std::optional<Value> dt_value;
  if (auto v = top.get("simulation")) {
    const Map m(r, *v, {"dt", "duration", "integrator", "record_every"});
    if (auto x = m.get("dt")) {
      dt = r.number(*x, Domain::positive);
      dt_value = x;
    }
    if (auto x = m.get("duration")) duration = r.number(*x, Domain::positive);
    if (auto x = m.get("integrator"))
      integrator = *parseIntegrator(r.choice(*x, {"euler", "semi_implicit", "rk4"}));
    if (auto x = m.get("record_every"))
      record_every = r.integer(*x, 1, kMaxRecordEvery);
    const Value where = dt_value ? *dt_value : m.self();
    const std::string path = dt_value ? where.path : "simulation.dt";
    if (dt > duration)
      r.fail(where.mark, path, path,
             fmt::format("dt = {:g} s is larger than the duration {:g} s", dt, duration));
    if (duration / dt > kMaxSteps)
      r.fail(where.mark, path, path,
             fmt::format("duration / dt = {:.3g} steps is more than the {:g} allowed (the run "
                         "would exhaust memory and time); raise dt or shorten the duration",
                         duration / dt, kMaxSteps));
  }
}

void parseSuccess(const Reader& r, const Map& top, double& tolerance, double* rotation_tolerance) {
  if (auto v = top.get("success")) {
    const Map m(r, *v, {"tolerance", "rotation_tolerance"});
    if (auto x = m.get("tolerance")) tolerance = r.number(*x, Domain::positive);
    if (auto x = m.get("rotation_tolerance")) {
      if (!rotation_tolerance)
        r.fail(*x, "only for arms from files (robot.model panda | ur5e, or robot.file) with an "
                   "orientation target");
      *rotation_tolerance = r.number(*x, Domain::positive);
    }
  }
}

}  // namespace scenario_io

namespace {

template <int N>
Scenario<N> buildScenario(const Reader& r, const Map& top, const Map& robot,
                          const std::string& model_name, const std::string& origin) {
  Scenario<N> s;
  s.source = origin;

  parseNaming(r, top, origin, s.name, s.description);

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

  parseSimulation(r, top, s.dt, s.duration, s.integrator, s.record_every);
  parseSuccess(r, top, s.tolerance, nullptr);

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
  const Value robot_value =
      top.require("robot", "a mapping with model: elbow3 | planar2 | panda | ur5e, or file: PATH");
  const Map robot(r, robot_value,
                  {"model", "base_height", "links", "gravity", "payload", "friction",
                   "joint_limits", "torque_limits", "joint_stops", "file", "tool", "home"});
  if (auto file = robot.get("file")) {
    if (auto m = robot.get("model"))
      r.fail(*m, "give either robot.model or robot.file, not both");
    return buildChainScenario(r, top, robot, origin);
  }
  const std::string model =
      r.choice(robot.require("model", "elbow3 | planar2 | panda | ur5e, or robot.file: PATH"),
               {"elbow3", "planar2", "panda", "ur5e"});
  if (model == "panda" || model == "ur5e") return buildChainScenario(r, top, robot, origin);
  for (std::string_view key : {"tool", "home"})
    if (auto v = robot.get(key))
      r.fail(*v, fmt::format("only for arms from files (robot.model panda | ur5e, or "
                             "robot.file); {} is a built-in arm", model));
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
