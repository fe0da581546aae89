// Scenarios of arms from files (src/io/scenario_chain.cpp): robot {model: panda | ur5e} or
// {file, tool, home, gravity, payload}, the start by joints or by IK, the target with an
// orientation, the chain controller's keys; and every bad input: one Error "FILE: KEY: reason".
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "support/elbow3_urdf.hpp"
#include "support/scenario_errors.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPanda = "robot: {model: panda}\n"
                               "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n";
constexpr const char* kTarget = "target: [0.45, 0.15, 0.40]\n";

ChainScenario chainOf(const AnyScenario& any) {
  EXPECT_TRUE(std::holds_alternative<ChainScenario>(any));
  return std::get<ChainScenario>(any);
}

Vec3 toolAt(const ChainScenario& s, const ChainVec& q) {
  ChainData d = makeChainData(*s.chain);
  chainKinematics(*s.chain, d, q);
  return d.tool_p;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(IMPNAV_TEST_TMP) / "scenario_chain" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

TEST(ScenarioChain, BundledPandaWithJointsStart) {
  const ChainScenario s = chainOf(parseScenario(std::string(kPanda) + kTarget, "p.yaml"));
  EXPECT_EQ(s.robot, "panda");
  EXPECT_EQ(s.dof(), 7);
  EXPECT_EQ(s.chain->tool_link, "panda_hand_tcp");
  EXPECT_EQ(fs::path(s.robot_file).filename(), "panda.urdf");
  EXPECT_EQ(s.start_q[3], -2.356);
  EXPECT_LT((toolAt(s, s.start_q) - s.start_x).norm(), 1e-15);
  EXPECT_EQ(s.target.position, Vec3(0.45, 0.15, 0.40));
  EXPECT_FALSE(s.target_orientation);
  EXPECT_EQ(s.rotation_tolerance, 0.01);
  EXPECT_EQ(s.chain->gravity, Vec3(0, 0, -9.81));
}

TEST(ScenarioChain, CartesianStartIsSolvedWithinTheLimitsNearHome) {
  const ChainScenario s = chainOf(parseScenario(
      "robot: {model: ur5e, home: [0, -1.57, 1.57, -1.57, -1.57, 0]}\n"
      "start: [-0.45, -0.20, 0.45]\ntarget: [-0.45, 0.10, 0.35]\n", "u.yaml"));
  EXPECT_EQ(s.dof(), 6);
  EXPECT_LT((toolAt(s, s.start_q) - Vec3(-0.45, -0.20, 0.45)).norm(), 1e-9);
  for (int i = 0; i < 6; ++i) {
    EXPECT_GE(s.start_q[i], s.chain->joints[i].q_min);
    EXPECT_LE(s.start_q[i], s.chain->joints[i].q_max);
  }
  // The seed's branch: elbow and wrist as in home (within half a radian each).
  EXPECT_LT((s.start_q - s.home).cwiseAbs().maxCoeff(), 0.5) << s.start_q.transpose();
}

TEST(ScenarioChain, EveryChainKeyIsRead) {
  const ChainScenario s = chainOf(parseScenario(
      std::string("robot: {model: panda, gravity: [0, 0, -9.8], payload: 0.5, joint_stops: false}\n"
                  "start: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n"
                  "target:\n  position: [0.45, 0.15, 0.40]\n  orientation: {rpy: [3.14159, 0, 0]}\n"
                  "obstacles: [{center: [0.6, 0.4, 0.4], radius: 0.05}]\n"
                  "controller:\n  stiffness: 9\n  damping: 6\n  joint_limit_damping: 5\n"
                  "  nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785], stiffness: 2, damping: 4}\n"
                  "  orientation: {stiffness: 5, damping: 4.5}\n"
                  "  compensation: {coriolis: false, gravity: true}\n"
                  "simulation: {dt: 0.001, duration: 2, integrator: rk4, record_every: 5}\n"
                  "success: {tolerance: 0.001, rotation_tolerance: 0.02}\n"),
      "every.yaml"));
  EXPECT_EQ(s.chain->gravity, Vec3(0, 0, -9.8));
  EXPECT_FALSE(s.joint_stops);
  EXPECT_EQ(s.obstacles.size(), 1u);
  EXPECT_EQ(s.controller.stiffness, 9.0);
  EXPECT_EQ(s.controller.damping, 6.0);
  EXPECT_EQ(s.controller.joint_limit_damping, 5.0);
  EXPECT_EQ(s.controller.nullspace_stiffness, 2.0);
  EXPECT_EQ(s.controller.nullspace_damping, 4.0);
  EXPECT_EQ(s.controller.posture.size(), 7);
  EXPECT_FALSE(s.controller.coriolis);
  EXPECT_TRUE(s.orientation_gains.given);
  EXPECT_EQ(s.orientation_gains.stiffness, 5.0);
  EXPECT_EQ(s.orientation_gains.damping, 4.5);
  ASSERT_TRUE(s.target_orientation);
  // rpy (pi, 0, 0): half a turn about x.
  EXPECT_NEAR(std::abs(s.target_orientation->x()), 1.0, 1e-5);
  EXPECT_EQ(s.integrator, Integrator::rk4);
  EXPECT_EQ(s.record_every, 5);
  EXPECT_EQ(s.tolerance, 0.001);
  EXPECT_EQ(s.rotation_tolerance, 0.02);
  // The payload is a point mass at the tool point, on the last body.
  const ChainScenario plain = chainOf(parseScenario(std::string(kPanda) + kTarget, "p.yaml"));
  EXPECT_NEAR(s.chain->bodies[6].mass - plain.chain->bodies[6].mass, 0.5, 1e-12);
}

// Cartesian Rescaling: the thesis arms' key, for arms from files too (default none).
TEST(ScenarioChain, SaturationRescaleIsRead) {
  const ChainScenario plain = chainOf(parseScenario(std::string(kPanda) + kTarget, "p.yaml"));
  EXPECT_EQ(plain.controller.saturation, Saturation::none);
  const ChainScenario none = chainOf(parseScenario(
      std::string(kPanda) + kTarget + "controller: {saturation: none}\n", "n.yaml"));
  EXPECT_EQ(none.controller.saturation, Saturation::none);
  const ChainScenario s = chainOf(parseScenario(
      std::string(kPanda) + "target: {position: [0.45, 0.15, 0.40], orientation: {rpy: [3.14159, 0, 0]}}\n"
                            "controller: {stiffness: 9, saturation: rescale}\n", "r.yaml"));
  EXPECT_EQ(s.controller.saturation, Saturation::rescale);
  EXPECT_EQ(s.controller.stiffness, 9.0);
}

TEST(ScenarioChain, AQuaternionIsNormalised) {
  const ChainScenario s = chainOf(parseScenario(
      std::string(kPanda) + "target: {position: [0.45, 0.15, 0.40], "
                            "orientation: {quaternion: [0, 0.7071, 0.7071, 0]}}\n", "q.yaml"));
  ASSERT_TRUE(s.target_orientation);
  EXPECT_NEAR(s.target_orientation->norm(), 1.0, 1e-15);
  EXPECT_NEAR(s.target_orientation->y(), std::sqrt(0.5), 1e-15);
}

TEST(ScenarioChain, AFileIsRelativeToTheScenario) {
  const fs::path dir = scratch("relative");
  writeText(dir / "arms" / "elbow.urdf", testsupport::elbow3Urdf(elbow3Parameters()));
  writeText(dir / "s.yaml", "robot: {file: arms/elbow.urdf}\nstart: {joints: [0.3, 0.5, -1]}\n"
                            "target: [0.5, -0.1, 0.25]\n");
  const ChainScenario s = chainOf(loadScenario(dir / "s.yaml"));
  EXPECT_EQ(s.robot, "elbow");
  EXPECT_EQ(s.dof(), 3);
  EXPECT_EQ(s.chain->tool_link, "tool");
  EXPECT_EQ(s.name, "s");
}

using testsupport::expectScenarioError;

TEST(ScenarioChain, BadRobot) {
  expectScenarioError("robot: {model: panda, file: a.urdf}\n", "robot.model", "either robot.model or robot.file");
  expectScenarioError("robot: {file: nosuch.urdf}\n", "robot.file", "no such file");
  expectScenarioError("robot: {file: \"\"}\n", "robot.file", "empty");
  expectScenarioError("robot: {model: panda, tool: nosuchlink}\n", "robot.tool", "nosuchlink");
  expectScenarioError("robot: {model: panda, links: []}\n", "robot.links", "only for the thesis arms");
  expectScenarioError("robot: {model: ur5e, torque_limits: 5}\n", "robot.torque_limits", "only for the thesis arms");
  expectScenarioError("robot: {model: elbow3, tool: t}\n", "robot.tool", "only for arms from files");
  expectScenarioError("robot: {model: elbow3, home: [0, 0, 0]}\n", "robot.home", "only for arms from files");
  expectScenarioError("robot: {model: panda, home: [0, 0]}\n", "robot.home", "expected 7");
  expectScenarioError("robot: {model: panda, home: [0, 0, 0, 0, 0, 0, 0]}\n", "robot.home",
              "q4 = 0 rad is outside the limits of joint 'panda_joint4'");
  expectScenarioError("robot: {model: panda, payload: -1}\n", "robot.payload", ">= 0");
  expectScenarioError("robot: {model: panda, payload: 1e6}\n", "robot.payload", "at most");
  expectScenarioError("robot: {model: panda, gravity: [0, 0]}\n", "robot.gravity", "expected 3");
  const fs::path dir = scratch("bad_file");
  writeText(dir / "zero_axis.urdf",
            "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><mass value=\"1\"/>"
            "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
            "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
            "<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"
            "</joint></robot>\n");
  expectScenarioError("robot: {file: zero_axis.urdf}\n", "robot.file", "joint 'j1': axis is zero",
              (dir / "s.yaml").string());
  fs::create_directories(dir / "folder.urdf");
  expectScenarioError("robot: {file: folder.urdf}\n", "robot.file", "not a regular file",
              (dir / "s.yaml").string());
  writeText(dir / "text.urdf", "hello\n");
  expectScenarioError("robot: {file: text.urdf}\n", "robot.file", "not a robot file",
              (dir / "s.yaml").string());
}

TEST(ScenarioChain, BadStartAndTarget) {
  expectScenarioError("robot: {model: panda}\nstart: {joints: [0, 0, 0]}\n", "start.joints", "expected 7");
  expectScenarioError("robot: {model: panda}\nstart: {joints: [0, -0.785, 0, -2.356, 0, 1.571, 5]}\n",
              "start.joints", "q7 = 5 rad is outside the limits");
  expectScenarioError("robot: {model: panda}\nstart: [2, 0, 0.5]\n", "start",
              "the start point (2, 0, 0.5) m cannot be reached by panda");
  expectScenarioError("robot: {model: panda}\nstart: fast\n", "start", "expected the tool point");
  expectScenarioError(std::string(kPanda) + "target: [0, 0, 3]\n", "target", "cannot be reached by panda");
  expectScenarioError(std::string(kPanda) + "target: {position: [0.45, 0.15, 0.4], motion: {type: line, "
                                    "velocity: [1, 0, 0]}}\n",
              "target.motion", "the moving target at t = ");
  expectScenarioError(std::string(kPanda) + kTarget + "obstacles: [{center: [0.45, 0.15, 0.4], radius: 0.02}]\n",
              "target", "inside (or on) obstacles[0]");
  expectScenarioError(std::string(kPanda) + kTarget + "obstacles: [{center: [0.307, 0, 0.487], radius: 0.02}]\n",
              "start", "the start point");
}

TEST(ScenarioChain, BadOrientation) {
  const std::string p = std::string(kPanda) + "target:\n  position: [0.45, 0.15, 0.40]\n";
  expectScenarioError(p + "  orientation: {quaternion: [1, 1, 0, 0]}\n", "target.orientation.quaternion",
              "not a unit quaternion: its norm is 1.41421");
  expectScenarioError(p + "  orientation: {quaternion: [1, 0, 0]}\n", "target.orientation.quaternion",
              "expected 4");
  expectScenarioError(p + "  orientation: {quaternion: [1, 0, 0, 0], rpy: [0, 0, 0]}\n",
              "target.orientation.rpy", "either quaternion or rpy");
  expectScenarioError(p + "  orientation: {}\n", "target.orientation", "expected {quaternion");
  expectScenarioError(p + "  orientation: {rpy: [0, 0, 1000]}\n", "target.orientation.rpy", "100 rad");
  expectScenarioError(std::string(kPanda) + kTarget + "controller: {orientation: {stiffness: 4}}\n",
              "controller.orientation", "needs target.orientation");
  expectScenarioError("robot: {model: elbow3}\nstart: [0.3, 0.2, 0.3]\ntarget: [0.5, -0.1, 0.25]\n"
              "success: {rotation_tolerance: 0.1}\n",
              "success.rotation_tolerance", "only for arms from files");
  expectScenarioError("robot: {model: elbow3}\nstart: [0.3, 0.2, 0.3]\n"
              "target: {position: [0.5, -0.1, 0.25], orientation: {rpy: [0, 0, 0]}}\n",
              "target.orientation", "unknown key");
}

TEST(ScenarioChain, BadController) {
  const std::string p = std::string(kPanda) + kTarget;
  expectScenarioError(p + "controller: {repulsion: {range: 0.1}}\n", "controller.repulsion.gain",
              "missing");
  expectScenarioError(p + "controller: {navigation: {gain: 1}}\n", "controller.navigation",
              "needs controller.repulsion");
  expectScenarioError(p + "controller: {repulsion: {gain: 3000, range: 0.05}, navigation: {}}\n",
              "controller.navigation.gain", "missing");
  expectScenarioError(p + "controller: {repulsion: {gain: 3000, range: 0.05}, navigation: {gain: 1, "
                  "trap_time: 0}}\n",
              "controller.navigation.trap_time", "> 0");
  expectScenarioError(p + "controller: {saturation: clip}\n", "controller.saturation",
              "must be one of none | rescale");
  expectScenarioError(p + "controller: {singularity: {threshold: 0.01}}\n", "controller.singularity",
              "not available");
  expectScenarioError(p + "controller: {type: joint_pd}\n", "controller.type", "impedance controller only");
  expectScenarioError(p + "controller: {compensation: {inertia: 2}}\n", "controller.compensation.inertia",
              "not available");
  expectScenarioError(p + "controller: {compensation: {friction: true}}\n", "controller.compensation.friction",
              "not available");
  expectScenarioError(p + "controller: {nullspace: {posture: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}}\n",
              "controller.nullspace.stiffness", "a posture needs the stiffness");
  expectScenarioError(p + "controller: {nullspace: {stiffness: 2}}\n", "controller.nullspace.posture",
              "pulls toward a posture (7 joint positions");
  expectScenarioError(p + "controller: {nullspace: {posture: [0, 0], stiffness: 2}}\n",
              "controller.nullspace.posture", "expected 7");
  expectScenarioError(p + "controller: {nullspace: {damping: -1}}\n", "controller.nullspace.damping", ">= 0");
  expectScenarioError(p + "controller: {nullspace: {dampign: 1}}\n", "controller.nullspace.dampign",
              "did you mean 'damping'");
  expectScenarioError(p + "controller: {stiffness: 0}\n", "controller.stiffness", "> 0");
}

}  // namespace
}  // namespace impnav
