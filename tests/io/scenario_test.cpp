// The scenario loader (src/io/scenario.cpp): the contract's keys, defaults, overrides, and for
// every class of bad input a message naming the file, the key and the reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "examples";

// The example of shared/spec/scenario.md, verbatim (comments included).
constexpr const char* kContractExample = R"(name: fig4_2_4                       # optional; default: the file's stem
description: >-                      # optional; what the run shows
  3-DOF arm goes around a sphere on its straight path (thesis Fig. 4.2.4).
robot:
  model: elbow3                      # elbow3 | planar2 (shared/spec/robots.md)
  gravity: [0, 0, -9.81]             # optional override
  payload: 0.0                       # kg at the tool point
  friction: {viscous: 0.0, coulomb: 0.0}
  joint_limits: [[-1.92, 1.92], [-0.47, 1.484], [-2.13, 0.0]]   # optional override
  torque_limits: [14, 14, 14]        # optional; the actuators can never exceed them
start: [0.25, 0.25, 0.30]            # tool point; or {joints: [q1, q2, q3]}
target:
  position: [0.50, -0.10, 0.25]      # a bare list means a static target
  motion:                            # optional
    type: circle                     # static | line | circle
    radius: 0.04                     # circle: in the plane z = const, around `position`
    omega: 0.3                       # rad/s
    # line: velocity: [vx, vy, vz]
obstacles:                           # spheres (elbow3) or circles (planar2)
  - {center: [0.4, 0.0, 0.25], radius: 0.05}
controller:
  type: impedance                    # impedance | joint_pd
  stiffness: 4.0                     # K (joint_pd: Kp)
  damping: 4.0                       # B (joint_pd: Kv)
  repulsion: {gain: 5000, range: 0.05, damping: 0.0}   # Ko, R, Bo; absent = off
  joint_limit_damping: 10.0          # Kq; 0 = off
  saturation: rescale                # none | rescale (none: the actuators clip)
  navigation: {gain: 1.0}            # Kc (planar2) / Ks (elbow3); absent = off
  compensation:                      # what the controller cancels, and how well
    inertia: 1.0                     # scale of the controller's inertia model; "none" = identity
    coriolis: true
    gravity: true
    friction: true
simulation:
  dt: 0.004
  duration: 15.0
  integrator: euler                  # euler (the thesis' A.1.6.2–3) | semi_implicit | rk4
success:
  tolerance: 0.002                   # m: "reached" = within this of the target to the end
)";

// Minimal valid scenes to build error cases on.
constexpr const char* kElbow = "robot: {model: elbow3}\n"
                               "start: [0.30, 0.20, 0.30]\n"
                               "target: [0.50, -0.10, 0.25]\n";
constexpr const char* kPlanar = "robot: {model: planar2}\n"
                                "start: [0.45, 0.10]\n"
                                "target: [0.20, 0.35]\n";

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <int N>
const Scenario<N>& as(const AnyScenario& any) {
  EXPECT_TRUE(std::holds_alternative<Scenario<N>>(any));
  return std::get<Scenario<N>>(any);
}

// The message of the Error that parsing `yaml` throws ("" if it does not throw).
std::string errorOf(const std::string& yaml, const std::string& origin = "x.yaml") {
  try {
    parseScenario(yaml, origin);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------------------------------------
// Valid files

TEST(ScenarioLoad, EveryExampleFileLoads) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(kExamples))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 13u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    AnyScenario any;
    ASSERT_NO_THROW(any = loadScenario(f));
    std::visit(
        [&](const auto& s) {
          EXPECT_EQ(s.source, f.string());
          EXPECT_FALSE(s.description.empty()) << "every example says what it shows";
          if (f.stem() != "13_simulation_settings" && f.stem() != "14_every_key") {
            EXPECT_EQ(s.name, f.stem().string());
          }
          // A loaded scenario can start: start_x and start_q agree.
          if constexpr (std::is_same_v<std::decay_t<decltype(s)>, ChainScenario>) {
            ChainData d = makeChainData(*s.chain);
            chainKinematics(*s.chain, d, s.start_q);
            EXPECT_LT((d.tool_p - s.start_x).norm(), 1e-9);
            for (int i = 0; i < s.dof(); ++i) {
              EXPECT_GE(s.start_q[i], s.chain->joints[i].q_min);
              EXPECT_LE(s.start_q[i], s.chain->joints[i].q_max);
            }
          } else {
            const auto model = buildModel(s.arm);
            EXPECT_LT((toolPosition(model, s.start_q) - s.start_x).norm(), 1e-9);
            EXPECT_TRUE(withinJointLimits(model, s.start_q, 1e-9));
          }
        },
        any);
  }
}

TEST(ScenarioLoad, TheContractExampleVerbatim) {
  const auto any = parseScenario(kContractExample, "scenarios/fig4_2_4.yaml");
  const auto& s = as<3>(any);
  EXPECT_EQ(s.name, "fig4_2_4");
  EXPECT_EQ(s.description,
            "3-DOF arm goes around a sphere on its straight path (thesis Fig. 4.2.4).");
  EXPECT_EQ(s.source, "scenarios/fig4_2_4.yaml");
  EXPECT_EQ(s.arm.kind, ArmKind::elbow3);
  EXPECT_EQ(s.arm.gravity, Vec3(0, 0, -9.81));
  EXPECT_EQ(s.arm.payload, 0.0);
  EXPECT_EQ(s.arm.viscous, Vec<3>::Zero());
  EXPECT_EQ(s.arm.coulomb, Vec<3>::Zero());
  EXPECT_EQ(s.arm.q_min, Vec<3>(-1.92, -0.47, -2.13));
  EXPECT_EQ(s.arm.q_max, Vec<3>(1.92, 1.484, 0.0));
  EXPECT_EQ(s.arm.tau_max, Vec<3>(14, 14, 14));
  EXPECT_EQ(s.start_x, Vec<3>(0.25, 0.25, 0.30));
  const auto model = buildModel(s.arm);
  EXPECT_LT((s.start_q - inverseKinematics(model, s.start_x)).norm(), 1e-15);
  EXPECT_LE(s.start_q[2], 0.0);  // the thesis' branch
  EXPECT_EQ(s.target.motion, TargetMotion::circle);
  EXPECT_EQ(s.target.position, Vec<3>(0.50, -0.10, 0.25));
  EXPECT_EQ(s.target.radius, 0.04);
  EXPECT_EQ(s.target.omega, 0.3);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.obstacles[0].center, Vec<3>(0.4, 0.0, 0.25));
  EXPECT_EQ(s.obstacles[0].radius, 0.05);
  const ControllerParams& c = s.controller;
  EXPECT_EQ(c.type, ControllerType::impedance);
  EXPECT_EQ(c.stiffness, 4.0);
  EXPECT_EQ(c.damping, 4.0);
  EXPECT_TRUE(c.repulsion.enabled);
  EXPECT_EQ(c.repulsion.gain, 5000.0);
  EXPECT_EQ(c.repulsion.range, 0.05);
  EXPECT_EQ(c.repulsion.damping, 0.0);
  EXPECT_EQ(c.joint_limit_damping, 10.0);
  EXPECT_EQ(c.saturation, Saturation::rescale);
  EXPECT_TRUE(c.navigation.enabled);
  EXPECT_EQ(c.navigation.gain, 1.0);
  EXPECT_FALSE(c.compensation.inertia_identity);
  EXPECT_EQ(c.compensation.inertia_scale, 1.0);
  EXPECT_TRUE(c.compensation.coriolis && c.compensation.gravity && c.compensation.friction);
  EXPECT_EQ(s.dt, 0.004);
  EXPECT_EQ(s.duration, 15.0);
  EXPECT_EQ(s.integrator, Integrator::euler);
  EXPECT_EQ(s.tolerance, 0.002);
}

TEST(ScenarioLoad, DefaultsWhenBlocksAreAbsent) {
  const auto any = parseScenario(kPlanar, "some/dir/my_run.yaml");
  const auto& s = as<2>(any);
  EXPECT_EQ(s.name, "my_run");  // the file's stem
  EXPECT_EQ(s.description, "");
  const ArmParameters<2> builtin = planar2Parameters();
  EXPECT_EQ(s.arm.gravity, Vec3::Zero());
  EXPECT_EQ(s.arm.q_min, builtin.q_min);
  EXPECT_EQ(s.arm.q_max, builtin.q_max);
  EXPECT_TRUE(std::isinf(s.arm.tau_max[0]) && std::isinf(s.arm.tau_max[1]));
  EXPECT_EQ(s.target.motion, TargetMotion::fixed);
  EXPECT_TRUE(s.obstacles.empty());
  const ControllerParams c = s.controller;
  const ControllerParams d;
  EXPECT_EQ(c.type, ControllerType::impedance);
  EXPECT_EQ(c.stiffness, 4.0);
  EXPECT_EQ(c.damping, 4.0);
  EXPECT_FALSE(c.repulsion.enabled);
  EXPECT_FALSE(c.navigation.enabled);
  EXPECT_EQ(c.joint_limit_damping, 0.0);
  EXPECT_EQ(c.saturation, Saturation::none);
  EXPECT_EQ(c.compensation.inertia_scale, 1.0);
  EXPECT_FALSE(c.compensation.inertia_identity);
  EXPECT_TRUE(c.compensation.coriolis && c.compensation.gravity && c.compensation.friction);
  EXPECT_EQ(c.singularity.threshold, d.singularity.threshold);
  EXPECT_EQ(c.singularity.max_damping, d.singularity.max_damping);
  EXPECT_EQ(s.dt, 0.004);
  EXPECT_EQ(s.duration, 15.0);
  EXPECT_EQ(s.integrator, Integrator::euler);
  EXPECT_EQ(s.record_every, 1);
  EXPECT_EQ(s.tolerance, 0.002);
  EXPECT_EQ(s.arm.gravity, Vec3::Zero());
}

TEST(ScenarioLoad, RobotOverrides) {
  const auto any = loadScenario(kExamples / "11_robot_overrides.yaml");
  const auto& s = as<3>(any);
  EXPECT_EQ(s.arm.base_height, 0.20);
  EXPECT_EQ(s.arm.links[0].mass, 2.5);
  EXPECT_EQ(s.arm.links[0].inertia, elbow3Parameters().links[0].inertia);  // not given: built-in
  EXPECT_EQ(s.arm.links[1].length, 0.32);
  EXPECT_DOUBLE_EQ(s.arm.links[1].com, 0.16);  // keeps its place: the middle of the link
  EXPECT_EQ(s.arm.links[1].inertia, Vec3(0.001, 0.11, 0.11));
  EXPECT_EQ(s.arm.links[2].com, 0.14);
  EXPECT_EQ(s.arm.links[2].mass, 1.8);
  EXPECT_EQ(s.arm.payload, 0.5);
  EXPECT_EQ(s.arm.viscous, Vec<3>(0.05, 0.05, 0.02));
  EXPECT_EQ(s.arm.coulomb, Vec<3>::Constant(0.01));
  EXPECT_EQ(s.arm.tau_max[0], 14.0);
  EXPECT_TRUE(std::isinf(s.arm.tau_max[1]));  // null: unlimited
  EXPECT_EQ(s.arm.tau_max[2], 14.0);
  EXPECT_NO_THROW(buildModel(s.arm));
}

TEST(ScenarioLoad, Planar2GravityIsInTheArmsPlane) {
  const auto any = loadScenario(kExamples / "12_planar2_vertical.yaml");
  const auto& s = as<2>(any);
  EXPECT_EQ(s.arm.gravity, Vec3(0.0, -9.81, 0.0));
  EXPECT_EQ(s.arm.q_min[1], 0.0);
  EXPECT_EQ(s.arm.q_max[1], 3.0);
}

TEST(ScenarioLoad, LinkLengthMovesTheCentreOfMassWithIt) {
  // planar2's links are point masses at their ends: a new length keeps the mass at the end.
  const auto any = parseScenario("robot:\n  model: planar2\n  links: [{length: 0.25}, {}]\n"
                                 "  torque_limits: 3\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n",
                                 "x.yaml");
  const auto& s = as<2>(any);
  EXPECT_EQ(s.arm.links[0].length, 0.25);
  EXPECT_DOUBLE_EQ(s.arm.links[0].com, 0.25);
  EXPECT_EQ(s.arm.links[1].com, 0.3);
  EXPECT_EQ(s.arm.tau_max, Vec<2>(3.0, 3.0));  // one number for every joint
}

TEST(ScenarioLoad, StartAsJointsUsesForwardKinematics) {
  const auto any = loadScenario(kExamples / "07_joint_pd.yaml");
  const auto& s = as<2>(any);
  EXPECT_EQ(s.start_q, Vec<2>(-0.38, 1.15));
  const double x = 0.3 * std::cos(-0.38) + 0.3 * std::cos(-0.38 + 1.15);
  const double y = 0.3 * std::sin(-0.38) + 0.3 * std::sin(-0.38 + 1.15);
  EXPECT_NEAR(s.start_x[0], x, 1e-15);
  EXPECT_NEAR(s.start_x[1], y, 1e-15);
  EXPECT_EQ(s.controller.type, ControllerType::joint_pd);
}

TEST(ScenarioLoad, MovingTargets) {
  {
    const auto any = loadScenario(kExamples / "02_line_target.yaml");
    const auto& s = as<3>(any);
    EXPECT_EQ(s.target.motion, TargetMotion::line);
    EXPECT_EQ(s.target.velocity, Vec<3>(-0.01, 0.02, 0.0));
  }
  {
    const auto any = loadScenario(kExamples / "03_circle_target.yaml");
    const auto& s = as<3>(any);
    EXPECT_EQ(s.target.motion, TargetMotion::circle);
    EXPECT_EQ(s.target.radius, 0.04);
    EXPECT_EQ(s.target.omega, 0.3);
    EXPECT_EQ(s.duration, 30.0);
  }
  // An explicit static motion is the same as a bare list.
  const auto any = parseScenario("robot: {model: planar2}\nstart: [0.45, 0.10]\n"
                                 "target: {position: [0.2, 0.35], motion: {type: static}}\n",
                                 "x.yaml");
  EXPECT_EQ(as<2>(any).target.motion, TargetMotion::fixed);
}

TEST(ScenarioLoad, ControllerVariants) {
  {
    const AnyScenario any = loadScenario(kExamples / "10_compensation_identity_inertia.yaml");
    const auto& s = as<3>(any);
    EXPECT_TRUE(s.controller.compensation.inertia_identity);
  }
  {
    const AnyScenario any = loadScenario(kExamples / "09_compensation_uncompensated_friction.yaml");
    const auto& s = as<3>(any);
    EXPECT_FALSE(s.controller.compensation.coriolis);
    EXPECT_FALSE(s.controller.compensation.friction);
    EXPECT_TRUE(s.controller.compensation.gravity);
    EXPECT_EQ(s.arm.viscous, Vec<3>::Constant(0.1));
  }
  {
    const AnyScenario any = loadScenario(kExamples / "05_navigation.yaml");
    const auto& s = as<2>(any);
    EXPECT_TRUE(s.controller.navigation.enabled);
    EXPECT_EQ(s.controller.navigation.gain, 4.0);
    EXPECT_EQ(s.controller.navigation.trap_speed, 0.025);
    EXPECT_EQ(s.controller.navigation.trap_time, 2.0);
    EXPECT_EQ(s.obstacles.size(), 2u);
  }
  {
    const AnyScenario any = loadScenario(kExamples / "13_simulation_settings.yaml");
    const auto& s = as<3>(any);
    EXPECT_EQ(s.name, "rk4_fine_steps");
    EXPECT_EQ(s.integrator, Integrator::rk4);
    EXPECT_EQ(s.dt, 0.001);
    EXPECT_EQ(s.record_every, 10);
    EXPECT_EQ(s.tolerance, 0.001);
    EXPECT_EQ(s.controller.singularity.threshold, 0.005);
    EXPECT_EQ(s.controller.singularity.max_damping, 0.005);
    EXPECT_TRUE(s.controller.singularity.escape);
  }
}

TEST(ScenarioLoad, AllowedCornerCases) {
  // Overlapping obstacles are allowed (the sensor takes the closest surface point).
  EXPECT_EQ(errorOf(std::string(kElbow) + "obstacles:\n"
                    "  - {center: [0.4, 0.0, 0.25], radius: 0.05}\n"
                    "  - {center: [0.42, 0.0, 0.25], radius: 0.05}\n"),
            "");
  // Rescaling without torque limits has nothing to do, and is allowed; so is rescaling the PD
  // baseline's torques.
  EXPECT_EQ(errorOf(std::string(kElbow) + "controller: {saturation: rescale}\n"), "");
  EXPECT_EQ(errorOf(std::string(kElbow) + "controller: {type: joint_pd, saturation: rescale}\n"),
            "");
  // An empty obstacle list, an explicit tag, integers for doubles, a start at the elbow
  // singularity (q3 = 0) and dt equal to the duration.
  EXPECT_EQ(errorOf(std::string(kElbow) + "obstacles: []\n"), "");
  EXPECT_EQ(errorOf(std::string(kElbow) + "controller: {stiffness: !!float 4}\n"), "");
  EXPECT_EQ(errorOf("robot: {model: elbow3}\nstart: {joints: [0.1, 0.2, 0.0]}\n"
                    "target: [0.5, -0.1, 0.25]\nsimulation: {dt: 1, duration: 1}\n"),
            "");
}

// ---------------------------------------------------------------------------------------------
// Errors: each names the file, the key and the reason (and the line where there is one).

struct ErrorCase {
  const char* name;
  std::string yaml;
  std::string key;     // the message must start "x.yaml: <key>: " ("" = no key)
  std::string reason;  // regex searched in the message
  int line = 0;        // expected "(line L)", 0 = not checked
};

std::string with(const char* base, const std::string& extra) { return std::string(base) + extra; }

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::vector<ErrorCase> errorCases() {
  const std::string contract = kContractExample;
  return {
      // --- the file as YAML
      {"Malformed", "robot: {model: elbow3\nstart: [1, 2\n", "", "malformed YAML: .+", 0},
      {"MalformedIndent", "robot:\n  model: elbow3\n start: [1]\n", "", "malformed YAML", 3},
      {"Empty", "", "", "the scenario is empty", 0},
      {"OnlyComments", "# nothing\n", "", "the scenario is empty", 0},
      {"TwoDocuments", with(kElbow, "---\nrobot: {model: planar2}\n"), "",
       "the file holds 2 YAML documents \\(separated by ---\\); a scenario is one", 4},
      {"ThreeEmptyDocuments", "---\n---\n---\n", "", "the file holds 3 YAML documents", 2},
      {"StrayComma", ",\n", "", "malformed YAML: unexpected ','", 1},
      {"StrayCommaAfterAList", "[a],\n", "", "malformed YAML: unexpected ','", 1},
      {"RootIsAList", "- robot\n- start\n", "", "expected a mapping with the keys name, ", 1},
      {"RootIsAScalar", "hello\n", "", "expected a mapping .*got \"hello\"", 1},
      // --- unknown and duplicate keys, at every level
      {"UnknownTopKey", with(kElbow, "simulaton: {dt: 0.004}\n"), "simulaton",
       "unknown key \\(did you mean 'simulation'\\?\\); expected one of: name, description, ", 4},
      {"UnknownRobotKey", "robot: {model: elbow3, mass: 3}\nstart: [0.3, 0.2, 0.3]\n"
                          "target: [0.5, -0.1, 0.25]\n",
       "robot.mass", "unknown key; expected one of: model, base_height, links", 1},
      {"UnknownNestedKey", with(kElbow, "controller:\n  repulsion: {gain: 1, rnage: 0.1}\n"),
       "controller.repulsion.rnage", "unknown key \\(did you mean 'range'\\?\\)", 5},
      {"UnknownKeyInAList", with(kElbow, "obstacles:\n  - {center: [0, 0, 1], radius: 0.1}\n"
                                         "  - {centre: [0, 0, 1], radius: 0.1}\n"),
       "obstacles[1].centre", "unknown key \\(did you mean 'center'\\?\\)", 6},
      {"UnknownLinkKey", "robot: {model: elbow3, links: [{}, {lenght: 0.3}, {}]}\n",
       "robot.links[1].lenght", "unknown key \\(did you mean 'length'\\?\\)", 1},
      {"UnknownMotionKey", replaced(contract, "    omega: 0.3 ", "    omgea: 0.3 "),
       "target.motion.omgea", "unknown key", 0},
      {"DuplicateKey", with(kElbow, "controller: {stiffness: 4, stiffness: 5}\n"),
       "controller.stiffness", "duplicate key", 4},
      {"NonScalarKey", with(kElbow, "controller: {[a]: 1}\n"), "controller",
       "a key must be a plain name", 4},
      // --- required keys
      {"MissingRobot", "start: [0.3, 0.2, 0.3]\ntarget: [0.5, -0.1, 0.25]\n", "robot",
       "missing; expected a mapping with model", 1},
      {"MissingModel", "robot: {payload: 1}\nstart: [0.3, 0.2]\ntarget: [0.5, 0.1]\n",
       "robot.model", "missing; expected elbow3 \\| planar2", 1},
      {"BadModel", "robot: {model: elbow4}\n", "robot.model",
       "must be one of elbow3 \\| planar2 \\| panda \\| ur5e, got \"elbow4\" \\(did you mean "
       "'elbow3'\\?\\)", 1},
      {"RobotAsAString", "robot: elbow3\n", "robot", "expected a mapping with the keys model", 1},
      {"MissingStart", "robot: {model: planar2}\ntarget: [0.2, 0.35]\n", "start", "missing", 0},
      {"MissingTarget", "robot: {model: planar2}\nstart: [0.45, 0.1]\n", "target", "missing", 0},
      {"MissingPosition",
       "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget: {motion: {type: static}}\n",
       "target.position", "missing", 0},
      // --- numbers: types, NaN, infinity
      {"NumberIsText", with(kElbow, "controller: {stiffness: abc}\n"), "controller.stiffness",
       "must be a number > 0, got \"abc\"", 4},
      {"NumberIsQuoted", with(kElbow, "controller: {stiffness: \"4\"}\n"),
       "controller.stiffness", "got \"4\" \\(a quoted string, not a number\\)", 4},
      {"NumberIsNaN", with(kElbow, "controller: {damping: .nan}\n"), "controller.damping",
       "must be a number >= 0, got \"\\.nan\" \\(NaN and infinity are not allowed\\)", 4},
      {"NumberIsInf", with(kElbow, "simulation: {duration: .inf}\n"), "simulation.duration",
       "got \"\\.inf\" \\(NaN and infinity", 4},
      {"NumberOverflows", with(kElbow, "simulation: {duration: 1e400}\n"),
       "simulation.duration", "NaN and infinity are not allowed", 4},
      {"NumberIsNull", with(kElbow, "controller:\n  stiffness:\n"), "controller.stiffness",
       "got nothing \\(null\\)", 5},
      {"NumberIsAList", with(kElbow, "success: {tolerance: [1]}\n"), "success.tolerance",
       "got a list of 1 item", 4},
      {"NumberIsAMap", with(kElbow, "success: {tolerance: {a: 1}}\n"), "success.tolerance",
       "got a mapping", 4},
      {"VectorElementIsText", "robot: {model: elbow3}\nstart: [0.3, abc, 0.3]\n", "start[1]",
       "must be a finite number, got \"abc\"", 2},
      {"VectorElementIsNaN", "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget: [.NaN, 0]\n",
       "target[0]", "NaN and infinity are not allowed", 3},
      // --- booleans
      {"BoolYes", with(kElbow, "controller:\n  compensation: {gravity: yes}\n"),
       "controller.compensation.gravity", "must be true or false, got \"yes\"", 5},
      {"BoolOne", with(kElbow, "controller:\n  compensation: {coriolis: 1}\n"),
       "controller.compensation.coriolis", "must be true or false, got 1", 5},
      {"BoolQuoted", with(kElbow, "controller:\n  compensation: {friction: \"true\"}\n"),
       "controller.compensation.friction", "must be true or false", 5},
      // --- dimensions
      {"ObstacleCenterDimension",
       with(kElbow, "obstacles:\n  - {center: [0, 0, 1], radius: 0.1}\n"
                    "  - {center: [0, 0, 1], radius: 0.1}\n  - {center: [0.4, 0], radius: 0.1}\n"),
       "obstacles[2].center", "expected 3 numbers for elbow3, got 2", 7},
      {"StartDimension", "robot: {model: planar2}\nstart: [0.3, 0.2, 0.1]\n", "start",
       "expected 2 numbers \\(the tool point, m\\) for planar2, got 3", 2},
      {"StartScalar", "robot: {model: planar2}\nstart: 0.3\n", "start",
       "expected the tool point \\(a list of 2 numbers\\) or \\{joints: \\[...\\]\\}, got 0.3", 2},
      {"Planar2GravityIs2D", "robot: {model: planar2, gravity: [0, 0, -9.81]}\n",
       "robot.gravity", "expected 2 numbers for planar2, got 3", 1},
      {"JointLimitsCount", "robot: {model: planar2, joint_limits: [[-1, 1]]}\n",
       "robot.joint_limits",
       "expected 2 \\[min, max\\] pairs \\(one per joint\\) for planar2, got 1",
       1},
      {"JointLimitPair", "robot: {model: planar2, joint_limits: [[-1, 1], [0]]}\n",
       "robot.joint_limits[1]", "expected 2 numbers \\[min, max\\]", 1},
      {"LinksCount", "robot: {model: elbow3, links: [{}, {}]}\n", "robot.links",
       "expected 3 links for elbow3, got 2", 1},
      {"TorqueLimitsCount", "robot: {model: elbow3, torque_limits: [14, 14]}\n",
       "robot.torque_limits", "expected 3 torque limits", 1},
      {"InertiaDimension", "robot: {model: planar2, links: [{inertia: [0, 0]}, {}]}\n",
       "robot.links[0].inertia", "expected 3 numbers \\[ixx, iyy, izz\\]", 1},
      {"LineVelocityDimension",
       "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget:\n  position: [0.2, 0.35]\n"
       "  motion: {type: line, velocity: [0, 0, 0]}\n",
       "target.motion.velocity", "expected 2 numbers \\(m/s\\) for planar2, got 3", 5},
      // --- physical domains
      {"RepulsionRange", with(kElbow, "controller:\n  repulsion: {gain: 5000, range: -1}\n"),
       "controller.repulsion.range", "must be a number > 0, got -1", 5},
      {"RepulsionGainMissing", with(kElbow, "controller:\n  repulsion: {range: 0.1}\n"),
       "controller.repulsion.gain", "missing", 5},
      {"RepulsionGainNegative", with(kElbow, "controller:\n  repulsion: {gain: -1, range: 0.1}\n"),
       "controller.repulsion.gain", "must be a number >= 0, got -1", 5},
      {"StiffnessZero", with(kElbow, "controller: {stiffness: 0}\n"), "controller.stiffness",
       "must be a number > 0, got 0", 4},
      {"DampingNegative", with(kElbow, "controller: {damping: -4}\n"), "controller.damping",
       "must be a number >= 0, got -4", 4},
      {"JointLimitDamping", with(kElbow, "controller: {joint_limit_damping: -10}\n"),
       "controller.joint_limit_damping", ">= 0, got -10", 4},
      {"NavigationGainZero",
       with(kElbow, "controller:\n  repulsion: {gain: 1, range: 0.1}\n  navigation: {gain: 0}\n"),
       "controller.navigation.gain", "must be a number > 0, got 0", 6},
      {"TrapTime",
       with(kElbow, "controller:\n  repulsion: {gain: 1, range: 0.1}\n"
                    "  navigation: {gain: 1, trap_time: 0}\n"),
       "controller.navigation.trap_time", "> 0", 6},
      {"ObstacleRadius", with(kElbow, "obstacles:\n  - {center: [0, 0, 1], radius: 0}\n"),
       "obstacles[0].radius", "must be a number > 0, got 0", 5},
      {"ObstacleRadiusMissing", with(kElbow, "obstacles:\n  - {center: [0, 0, 1]}\n"),
       "obstacles[0].radius", "missing", 5},
      {"ObstaclesNotAList", with(kElbow, "obstacles: {center: [0, 0, 1], radius: 1}\n"),
       "obstacles", "expected a list of \\{center, radius\\}, got a mapping", 4},
      {"Mass", "robot: {model: elbow3, links: [{}, {mass: 0}, {}]}\n", "robot.links[1].mass",
       "must be a number > 0, got 0", 1},
      {"Length", "robot: {model: planar2, links: [{length: -0.3}, {}]}\n",
       "robot.links[0].length", "must be a number > 0, got -0.3", 1},
      {"Inertia", "robot: {model: elbow3, links: [{inertia: [0.1, -1, 0.1]}, {}, {}]}\n",
       "robot.links[0].inertia[1]", "must be a number >= 0, got -1", 1},
      {"BaseLinkLength", "robot: {model: elbow3, links: [{length: 0.2}, {}, {}]}\n",
       "robot.links[0].length", "its height is robot.base_height", 1},
      {"BaseHeightOnPlanar2", "robot: {model: planar2, base_height: 0.2}\n", "robot.base_height",
       "only elbow3 has a base height", 1},
      {"BaseHeightNegative", "robot: {model: elbow3, base_height: -0.2}\n", "robot.base_height",
       ">= 0, got -0.2", 1},
      {"Payload", "robot: {model: elbow3, payload: -1}\n", "robot.payload", ">= 0, got -1", 1},
      {"Friction", "robot: {model: elbow3, friction: {viscous: [0, -0.1, 0]}}\n",
       "robot.friction.viscous[1]", ">= 0, got -0.1", 1},
      {"FrictionKey", "robot: {model: elbow3, friction: {static: 1}}\n", "robot.friction.static",
       "unknown key; expected one of: viscous, coulomb", 1},
      {"TorqueLimitZero", "robot: {model: elbow3, torque_limits: [14, 0, 14]}\n",
       "robot.torque_limits[1]", "must be a number > 0, got 0", 1},
      {"TorqueLimitInf", "robot: {model: elbow3, torque_limits: [14, .inf, 14]}\n",
       "robot.torque_limits[1]", "or null for an unlimited joint, got \"\\.inf\"", 1},
      {"JointLimitsOrder", "robot: {model: planar2, joint_limits: [[-1, 1], [2, 1]]}\n",
       "robot.joint_limits[1]", "min must be < max, got \\[2, 1\\]", 1},
      {"GravityNaN", "robot: {model: elbow3, gravity: [0, 0, .nan]}\n", "robot.gravity[2]",
       "NaN", 1},
      // --- choices
      {"ControllerType", with(kElbow, "controller: {type: pd}\n"), "controller.type",
       "must be one of impedance \\| joint_pd, got \"pd\"", 4},
      {"Saturation", with(kElbow, "controller: {saturation: clip}\n"), "controller.saturation",
       "must be one of none \\| rescale", 4},
      {"Integrator", with(kElbow, "simulation: {integrator: rk5}\n"), "simulation.integrator",
       "must be one of euler \\| semi_implicit \\| rk4, got \"rk5\" \\(did you mean 'rk4'\\?\\)",
       4},
      {"MotionType", replaced(contract, "type: circle ", "type: spiral "), "target.motion.type",
       "must be one of static \\| line \\| circle, got \"spiral\"", 15},
      {"InertiaWord", with(kElbow, "controller:\n  compensation: {inertia: half}\n"),
       "controller.compensation.inertia", "must be a number > 0 .* or \"none\", got \"half\"", 5},
      {"InertiaZero", with(kElbow, "controller:\n  compensation: {inertia: 0}\n"),
       "controller.compensation.inertia", "must be a number > 0, got 0", 5},
      {"SingularityThreshold", with(kElbow, "controller:\n  singularity: {threshold: 0}\n"),
       "controller.singularity.threshold", "> 0, got 0", 5},
      // --- target motion
      {"CircleWithoutRadius", replaced(contract, "    radius: 0.04 ", "    # radius: 0.04"),
       "target.motion.radius", "missing; expected a number > 0", 0},
      {"CircleRadiusZero", replaced(contract, "radius: 0.04 ", "radius: 0 "),
       "target.motion.radius", "must be a number > 0, got 0", 16},
      {"CircleWithoutOmega", replaced(contract, "    omega: 0.3 ", "    # omega"),
       "target.motion.omega", "missing", 0},
      {"LineWithoutVelocity", replaced(contract, "type: circle ", "type: line "),
       "target.motion.radius", "only for type circle; this motion is line", 16},
      {"LineMissingVelocity",
       "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget:\n  position: [0.2, 0.35]\n"
       "  motion: {type: line}\n",
       "target.motion.velocity", "missing; expected a list of 2 numbers \\(m/s\\)", 5},
      {"StaticWithVelocity",
       "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget:\n  position: [0.2, 0.35]\n"
       "  motion: {type: static, velocity: [0, 0]}\n",
       "target.motion.velocity", "only for type line; this motion is static", 5},
      {"MotionTypeMissing",
       "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget:\n  position: [0.2, 0.35]\n"
       "  motion: {radius: 0.1}\n",
       "target.motion.type", "missing", 5},
      // --- combinations
      {"NavigationWithJointPd",
       with(kElbow, "controller:\n  type: joint_pd\n  navigation: {gain: 1}\n"),
       "controller.navigation", "joint-space PD baseline .* has no navigation", 6},
      {"RepulsionWithJointPd",
       with(kElbow, "controller:\n  type: joint_pd\n  repulsion: {gain: 1, range: 0.1}\n"),
       "controller.repulsion", "has no repulsion", 6},
      {"SingularityEscape", with(kElbow, "controller:\n  singularity: {escape: on}\n"),
       "controller.singularity.escape", "must be true or false, got \"on\"", 5},
      {"NavigationWithoutRepulsion", with(kElbow, "controller:\n  navigation: {gain: 1}\n"),
       "controller.navigation", "needs controller.repulsion", 5},
      // --- simulation
      {"DtZero", with(kElbow, "simulation: {dt: 0}\n"), "simulation.dt",
       "must be a number > 0, got 0", 4},
      {"DtNegative", with(kElbow, "simulation: {dt: -0.004}\n"), "simulation.dt", "got -0.004", 4},
      {"DtLargerThanDuration", with(kElbow, "simulation: {dt: 2, duration: 1}\n"),
       "simulation.dt", "dt = 2 s is larger than the duration 1 s", 4},
      {"DefaultDtLargerThanDuration", with(kElbow, "simulation: {duration: 0.001}\n"),
       "simulation.dt", "dt = 0.004 s is larger than the duration 0.001 s", 4},
      {"TooManySteps", with(kElbow, "simulation: {dt: 1e-9, duration: 1000}\n"), "simulation.dt",
       "duration / dt = 1e\\+12 steps is more than the 5e\\+07 allowed", 4},
      {"RecordEveryZero", with(kElbow, "simulation: {record_every: 0}\n"),
       "simulation.record_every", "must be an integer from 1 to 1e\\+09, got 0", 4},
      {"RecordEveryFraction", with(kElbow, "simulation: {record_every: 2.5}\n"),
       "simulation.record_every", "must be an integer from 1 to 1e\\+09, got 2.5", 4},
      {"RecordEveryHuge", with(kElbow, "simulation: {record_every: 1e30}\n"),
       "simulation.record_every", "must be an integer from 1 to 1e\\+09", 4},
      {"Tolerance", with(kElbow, "success: {tolerance: 0}\n"), "success.tolerance",
       "must be a number > 0, got 0", 4},
      // --- name and description
      {"NameWithSlash", with(kElbow, "name: ../escape\n"), "name", "is not a safe folder name", 4},
      {"NameDotDot", with(kElbow, "name: ..\n"), "name", "is not a safe folder name", 4},
      {"NameEmpty", with(kElbow, "name: ''\n"), "name", "is not a safe folder name", 4},
      {"NameList", with(kElbow, "name: [a]\n"), "name", "must be a text, got a list", 4},
      {"DescriptionMap", with(kElbow, "description: {a: 1}\n"), "description",
       "must be a text, got a mapping", 4},
      // --- reachability and the work volume
      {"StartOutOfReach", "robot: {model: elbow3}\nstart: [0.9, 0.0, 0.3]\n"
                          "target: [0.5, -0.1, 0.25]\n",
       "start", "point \\(0\\.9, 0, 0\\.3\\) m is out of reach of elbow3", 2},
      {"StartOutsideTheJointLimits", "robot: {model: elbow3}\nstart: [-0.3, 0.05, 0.3]\n"
                                     "target: [0.5, -0.1, 0.25]\n",
       "start", "outside the work volume of elbow3: its joints would be q1 = .* outside "
                "\\[-1\\.92, 1\\.92\\]", 2},
      {"StartJointsOutsideTheLimits", "robot: {model: elbow3}\nstart: {joints: [0, 0, 0.5]}\n"
                                      "target: [0.5, -0.1, 0.25]\n",
       "start.joints", "q3 = 0.5 rad is outside its joint limits \\[-2.13, 0\\]", 2},
      {"StartJointsMissing", "robot: {model: elbow3}\nstart: {position: [0, 0, 0.5]}\n",
       "start.position", "unknown key; expected one of: joints", 2},
      {"TargetOutOfReach", "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget: [0.7, 0.0]\n",
       "target", "point \\(0\\.7, 0\\) m is out of reach of planar2", 3},
      {"TargetOutsideOverriddenLimits",
       "robot: {model: planar2, joint_limits: [[-0.5, 0.5], [0, 3]]}\n"
       "start: [0.45, 0.1]\ntarget: [-0.3, 0.3]\n",
       "target", "outside the work volume of planar2: its joints would be q1", 3},
      {"StartInsideAnObstacle",
       with(kElbow, "obstacles:\n  - {center: [0, 0, 1], radius: 0.1}\n"
                    "  - {center: [0.31, 0.2, 0.3], radius: 0.05}\n"),
       "start",
       "the start point \\(0\\.3, 0\\.2, 0\\.3\\) m is inside \\(or on\\) obstacles\\[1\\]",
       2},
      {"TargetInsideAnObstacle",
       with(kElbow, "obstacles:\n  - {center: [0.5, -0.1, 0.2], radius: 0.1}\n"), "target",
       "the target \\(0\\.5, -0\\.1, 0\\.25\\) m is inside \\(or on\\) obstacles\\[0\\]", 3},
      {"TargetOnAnObstacleSurface",
       with(kPlanar, "obstacles:\n  - {center: [0.2, 0.25], radius: 0.1}\n"), "target",
       "inside \\(or on\\) obstacles\\[0\\]", 3},
      {"LineTargetLeavesTheWorkVolume",
       "robot: {model: planar2}\nstart: [0.45, 0.1]\ntarget:\n  position: [0.2, 0.35]\n"
       "  motion: {type: line, velocity: [0.1, 0]}\n",
       "target.motion",
       "the moving target leaves the work volume at t = 2\\.87\\d* s: point \\(0\\.48.*\\) m is "
       "out of reach of planar2",
       5},
      {"CircleTargetEntersAnObstacle",
       replaced(contract, "center: [0.4, 0.0, 0.25], radius: 0.05",
                "center: [0.5, -0.06, 0.25], radius: 0.01"),
       "target.motion",
       "the target at t = 4\\.4\\d* s .* is inside \\(or on\\) obstacles\\[0\\]", 15},
      {"CircleTargetStartsOutOfReach",
       replaced(contract, "radius: 0.04 ", "radius: 0.2 "), "target.motion",
       "the moving target is outside the work volume at t = 0 s: point \\(0\\.7, -0\\.1, 0\\.25\\) "
       "m is out of reach of elbow3",
       15},
      {"CircleTargetLeavesTheJointLimits",
       replaced(contract, "joint_limits: [[-1.92, 1.92]", "joint_limits: [[-0.2, 1.92]"),
       "target.motion", "leaves the work volume at t = 9\\.9\\d* s: .* its joints would be q1", 15},
  };
}

class ScenarioError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(ScenarioError, NamesTheFileTheKeyAndTheReason) {
  const ErrorCase& c = GetParam();
  const std::string message = errorOf(c.yaml, "scenarios/x.yaml");
  ASSERT_FALSE(message.empty()) << "no error for:\n" << c.yaml;
  const std::string prefix =
      c.key.empty() ? "scenarios/x.yaml: " : "scenarios/x.yaml: " + c.key + ": ";
  EXPECT_EQ(message.rfind(prefix, 0), 0u)
      << "expected the prefix '" << prefix << "' in\n  " << message;
  EXPECT_TRUE(std::regex_search(message, std::regex(c.reason)))
      << "expected /" << c.reason << "/ in\n  " << message;
  if (c.line > 0) {
    const std::regex line("\\(line " + std::to_string(c.line) + "[,)]");
    EXPECT_TRUE(std::regex_search(message, line))
        << "expected (line " << c.line << ") in\n  " << message;
  }
}

INSTANTIATE_TEST_SUITE_P(ScenarioErrors, ScenarioError, ::testing::ValuesIn(errorCases()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(ScenarioFile, MissingFileDirectoryAndStem) {
  const fs::path tmp = fs::path(IMPNAV_TEST_TMP) / "scenario_test";
  fs::create_directories(tmp);
  try {
    loadScenario(tmp / "nope.yaml");
    FAIL() << "no error for a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("nope.yaml: cannot read the scenario file"),
              std::string::npos) << e.what();
  }
  try {
    loadScenario(tmp);
    FAIL() << "no error for a directory";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  const fs::path file = tmp / "from_the_stem.yaml";
  std::ofstream(file) << kPlanar;
  const auto any = loadScenario(file);
  EXPECT_EQ(as<2>(any).name, "from_the_stem");
  EXPECT_EQ(as<2>(any).source, file.string());
  // An error in a loaded file names that file.
  std::ofstream(file) << kPlanar << "controller: {stiffness: -1}\n";
  try {
    loadScenario(file);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": controller.stiffness: ", 0), 0u)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// Garbage never crashes the loader: corrupted variants of every example either load or throw
// impnav::Error with the origin in front.

TEST(ScenarioRobustness, CorruptedFilesThrowOnlyImpnavErrors) {
  std::vector<std::string> bases{kContractExample, kElbow, kPlanar};
  for (const auto& entry : fs::directory_iterator(kExamples))
    if (entry.path().extension() == ".yaml") bases.push_back(readText(entry.path()));
  const std::string alphabet = ":-[]{},#&*!|>'\"%@`?\n\t .0123456789e+abnullinftrue~\\\x01\xff";
  const std::vector<std::string> tokens{".nan", "-.inf", "1e308", "1e999", "~", "null", "[]",
                                        "{}", "\"\"", "*a", "&a", "!!str", "---", "[[[[", "-0",
                                        "0x10", "1_000", "true", "9999999999999999999999"};
  // Fixed seed; a failure prints the variant. IMPNAV_FUZZ_ITERATIONS=n runs n variants per file
  // (default 150) and IMPNAV_FUZZ_DUMP=FILE writes each variant there before it is parsed, so
  // that a variant that kills the process can be recovered.
  std::mt19937 rng(20260213u);
  const char* iterations_env = std::getenv("IMPNAV_FUZZ_ITERATIONS");
  const int iterations = iterations_env ? std::max(1, std::atoi(iterations_env)) : 150;
  const char* dump = std::getenv("IMPNAV_FUZZ_DUMP");
  int loaded = 0, rejected = 0;
  for (const std::string& base : bases) {
    for (int k = 0; k < iterations; ++k) {
      std::string text = base;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !text.empty(); ++e) {
        const std::size_t at = rng() % text.size();
        switch (rng() % 6) {
          case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
          case 1: text.erase(at, 1 + rng() % 8); break;
          case 2: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
          case 3: text.resize(at); break;
          case 4: text.insert(at, tokens[rng() % tokens.size()]); break;
          default: {  // replace the number at `at` (if any) by a token
            std::size_t b = at, end = at;
            while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) ||
                                         text[end] == '.'))
              ++end;
            text.replace(b, end - b, tokens[rng() % tokens.size()]);
          }
        }
      }
      if (dump) std::ofstream(dump, std::ios::binary) << text;
      try {
        parseScenario(text, "fuzz.yaml");
        ++loaded;
      } catch (const Error& e) {
        ++rejected;
        ASSERT_EQ(std::string(e.what()).rfind("fuzz.yaml: ", 0), 0u) << e.what();
        ASSERT_EQ(std::string(e.what()).find('\n'), std::string::npos)
            << "not one line: " << e.what();
      } catch (const std::exception& e) {
        FAIL() << "not an impnav::Error: " << e.what() << "\nfor:\n" << text;
      }
    }
  }
  EXPECT_GT(rejected, 0);
  RecordProperty("corrupted_loaded", loaded);
  RecordProperty("corrupted_rejected", rejected);
}

TEST(ScenarioRobustness, HostileStructures) {
  // Deep nesting, alias reuse, long lines and control bytes: an Error, never a crash or a hang.
  const std::vector<std::string> texts{
      std::string(5000, '[') + std::string(5000, ']'),
      "robot: &r {model: elbow3}\nstart: *r\ntarget: *r\n",
      "robot: {model: elbow3}\nname: \"a\\x01b\"\nstart: [0.3, 0.2, 0.3]\n"
      "target: [0.5, -0.1, 0.25]\n",
      std::string("robot: {model: \0elbow3}\n", 24),
      "robot: {model: elbow3}\nobstacles: [" + std::string(20000, ',') + "]\n",
      with(kElbow, "description: " + std::string(100000, 'x') + "\n"),
      "? [a, b]\n: 1\n",
      "\"multi\\nline key\": 1\n",
      "robot: !!binary aGVsbG8=\n",
  };
  for (const std::string& t : texts) {
    try {
      parseScenario(t, "hostile.yaml");
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("hostile.yaml: ", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos)
          << "not one line: " << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an impnav::Error: " << e.what();
    }
  }
}

}  // namespace
}  // namespace impnav
