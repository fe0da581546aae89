// loadUrdfString / urdfLinkTree (src/model/urdf_loader.cpp) and the checks of buildChain
// (src/model/link_tree.cpp) they go through: every bad-file case gives one impnav::Error line
// that starts with the file and names the link or joint and the reason; what the loader folds
// (fixed joints, welded side links) and reads (limits, friction, collision primitives).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"

namespace impnav {
namespace {

// A two-joint arm with a placeholder for every piece a case changes.
struct Parts {
  std::string joint1_type = "revolute";
  std::string joint1_origin = "0 0 0.1";
  std::string joint1_axis = "0 0 1";
  std::string joint1_limit = "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>";
  std::string link1_inertial =
      "<inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.02\" "
      "izz=\"0.02\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  std::string joint2_parent = "link1";
  std::string extra;
};

std::string urdf(const Parts& p) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"two\">\n<link name=\"base\"/>\n<link name=\"link1\">" +
         p.link1_inertial +
         "</link>\n<link name=\"link2\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" iyy=\"0.02\" izz=\"0.02\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
         "<joint name=\"j1\" type=\"" + p.joint1_type + "\"><parent link=\"base\"/><child link=\"link1\"/>"
         "<origin xyz=\"" + p.joint1_origin + "\"/><axis xyz=\"" + p.joint1_axis + "\"/>" +
         p.joint1_limit + "</joint>\n"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"" + p.joint2_parent +
         "\"/><child link=\"link2\"/><origin xyz=\"0.3 0 0\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-2\" upper=\"2\" effort=\"5\" velocity=\"3\"/></joint>\n" +
         p.extra + "</robot>\n";
}

// The message of loading `text`, checked to be one line starting with the file.
std::string errorOf(const std::string& text, const ChainOptions& options = {}) {
  try {
    loadUrdfString(text, "arm.urdf", options);
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("arm.urdf: ", 0), 0u) << m;
    for (char ch : m)
      EXPECT_FALSE(static_cast<unsigned char>(ch) < 32 || ch == 127) << "control byte in: " << m;
    return m;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

#define EXPECT_HAS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

TEST(UrdfLoader, GoodArmLoads) {
  const Chain c = loadUrdfString(urdf(Parts{}), "arm.urdf");
  EXPECT_EQ(c.dof, 2);
  EXPECT_EQ(c.base_link, "base");
  EXPECT_EQ(c.tool_link, "link2");
  EXPECT_EQ(c.joints[0].name, "j1");
  EXPECT_EQ(c.joints[1].axis, Vec3(0, 1, 0));
  EXPECT_EQ(c.joints[1].q_min, -2.0);
  EXPECT_EQ(c.joints[1].effort_limit, 5.0);
  EXPECT_EQ(c.joints[1].velocity_limit, 3.0);
  EXPECT_EQ(c.gravity, Vec3(0, 0, -9.81));
}

TEST(UrdfLoader, NotXml) {
  EXPECT_HAS(errorOf("this is not xml <<<"), "not a valid URDF");
  EXPECT_HAS(errorOf("<mujoco/>"), "not a valid URDF");
}

TEST(UrdfLoader, ControlBytesFromTheFileDoNotReachTheMessage) {
  // found by fuzz_urdf: urdfdom quotes the bad number, control byte and all
  Parts p;
  p.joint1_origin = std::string("0 0 0.1\x01");
  EXPECT_HAS(errorOf(urdf(p)), "not a valid URDF");
  Parts q;
  q.joint1_axis = "0 0 0";
  std::string text = urdf(q);
  text.replace(text.find("name=\"j1\""), 9, "name=\"j\x02\"");
  EXPECT_HAS(errorOf(text), "joint 'j?': axis is zero");
}

TEST(UrdfLoader, NoSuchToolLinkListsTheLinks) {
  const std::string m = errorOf(urdf(Parts{}), {"gripper", std::nullopt});
  EXPECT_HAS(m, "no link 'gripper' for the tool");
  EXPECT_HAS(m, "link1");
}

TEST(UrdfLoader, SeveralEndsNeedATool) {
  Parts p;
  p.extra = "<link name=\"camera\"/><joint name=\"cam\" type=\"fixed\"><parent link=\"link1\"/>"
            "<child link=\"camera\"/></joint>";
  const std::string m = errorOf(urdf(p));
  EXPECT_HAS(m, "2 end links");
  EXPECT_HAS(m, "camera");
  EXPECT_HAS(m, "link2");
  EXPECT_EQ(loadUrdfString(urdf(p), "arm.urdf", {"link2", std::nullopt}).dof, 2);
}

TEST(UrdfLoader, FloatingAndPlanarJointsAreRefused) {
  for (const char* type : {"floating", "planar"}) {
    Parts p;
    p.joint1_type = type;
    const std::string m = errorOf(urdf(p));
    EXPECT_HAS(m, "joint 'j1'");
    EXPECT_HAS(m, std::string("type '") + type + "'");
  }
}

TEST(UrdfLoader, ZeroAxis) {
  Parts p;
  p.joint1_axis = "0 0 0";
  EXPECT_HAS(errorOf(urdf(p)), "joint 'j1': axis is zero");
}

TEST(UrdfLoader, NonFiniteAndAbsurdNumbers) {
  for (const char* origin : {"nan 0 0", "inf 0 0", "0 0 1e300"}) {
    Parts p;
    p.joint1_origin = origin;
    const std::string m = errorOf(urdf(p));
    EXPECT_HAS(m, "j1");
  }
  Parts far;
  far.joint1_origin = "0 2000 0";
  EXPECT_HAS(errorOf(urdf(far)), "joint 'j1': origin (0, 2000, 0) is not finite or more than 1 km away");
  Parts heavy;
  heavy.link1_inertial = "<inertial><mass value=\"1e9\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  EXPECT_HAS(errorOf(urdf(heavy)), "link 'link1': mass 1000000000 kg is absurd");
}

TEST(UrdfLoader, MasslessLinkThatMovesAlone) {
  Parts p;
  p.link1_inertial = "";
  EXPECT_HAS(errorOf(urdf(p)), "link 'link1' moves alone (joint 'j1') but its mass is 0 kg");
  // The same link is fine when a massive link is welded to it.
  p.extra = "<link name=\"motor\"><inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" "
            "iyy=\"0.001\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
            "<joint name=\"m\" type=\"fixed\"><parent link=\"link1\"/><child link=\"motor\"/>"
            "<origin xyz=\"0.05 0 0\"/></joint>";
  const Chain c = loadUrdfString(urdf(p), "arm.urdf", {"link2", std::nullopt});
  EXPECT_DOUBLE_EQ(c.bodies[0].mass, 0.5);
  EXPECT_LT((c.bodies[0].com - Vec3(0.05, 0, 0)).norm(), 1e-15);
  ASSERT_EQ(c.bodies[0].welded.size(), 1u);
  EXPECT_EQ(c.bodies[0].welded[0], "motor");
}

TEST(UrdfLoader, NegativeMass) {
  Parts p;
  p.link1_inertial = "<inertial><mass value=\"-1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  EXPECT_HAS(errorOf(urdf(p)), "link 'link1': mass is negative");
}

TEST(UrdfLoader, InertiaNotPositiveDefiniteOrBreakingTheTriangleInequality) {
  Parts p;
  p.link1_inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"-0.01\" iyy=\"0.02\" izz=\"0.02\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  EXPECT_HAS(errorOf(urdf(p)), "link 'link1': inertia is not positive definite");
  p.link1_inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.05\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  EXPECT_HAS(errorOf(urdf(p)), "link 'link1': inertia violates the triangle inequality");
  p.link1_inertial = "<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0.02\" ixz=\"0\" iyz=\"0\"/></inertial>";
  EXPECT_HAS(errorOf(urdf(p)), "link 'link1': inertia is not positive definite");
}

TEST(UrdfLoader, ReversedLimits) {
  Parts p;
  p.joint1_limit = "<limit lower=\"1\" upper=\"-1\" effort=\"10\" velocity=\"2\"/>";
  EXPECT_HAS(errorOf(urdf(p)), "joint 'j1': limits are reversed (lower 1 > upper -1)");
  p.joint1_limit = "<limit lower=\"0\" upper=\"1\" effort=\"-10\" velocity=\"2\"/>";
  EXPECT_HAS(errorOf(urdf(p)), "joint 'j1': effort limit must be > 0");
}

TEST(UrdfLoader, TwoParentsOrAMissingParent) {
  Parts p;
  p.extra = "<joint name=\"j3\" type=\"fixed\"><parent link=\"base\"/><child link=\"link2\"/></joint>";
  EXPECT_HAS(errorOf(urdf(p)), "link 'link2' has two parents (joints 'j2' and 'j3')");
  Parts q;
  q.joint2_parent = "ghost";
  const std::string m = errorOf(urdf(q));
  EXPECT_HAS(m, "ghost");
  EXPECT_HAS(m, "j2");
  Parts r;
  r.extra = "<link name=\"loose\"/>";
  const std::string m2 = errorOf(urdf(r));
  EXPECT_HAS(m2, "loose");
}

// Found by fuzz_urdf: joints that form a cycle, or a link that is its own parent. urdfdom leaks
// what it built for these (fuzz/lsan.supp); impnav must still refuse them with one line.
TEST(UrdfLoader, JointCycleIsRefused) {
  const std::string joints =
      "<link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
      "<joint name=\"j2\" type=\"revolute\"><parent link=\"PARENT\"/><child link=\"CHILD\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>";
  auto robot = [&](const std::string& parent, const std::string& child) {
    std::string j = joints;
    j.replace(j.find("PARENT"), 6, parent);
    j.replace(j.find("CHILD"), 5, child);
    return "<robot name=\"r\">" + j + "</robot>";
  };
  EXPECT_HAS(errorOf(robot("b", "a")), "root link");  // a -> b -> a: no link is the root
  EXPECT_HAS(errorOf(robot("b", "b")), "link 'b' has two parents");  // b is its own parent
}

TEST(UrdfLoader, ContinuousJointHasNoLimitsAndFrictionIsRead) {
  Parts p;
  p.joint1_type = "continuous";
  p.joint1_limit = "<dynamics damping=\"0.3\" friction=\"0.2\"/>";
  const Chain c = loadUrdfString(urdf(p), "arm.urdf");
  EXPECT_EQ(c.joints[0].type, ChainJointType::continuous);
  EXPECT_TRUE(std::isinf(c.joints[0].q_max));
  EXPECT_EQ(c.joints[0].viscous, 0.3);
  EXPECT_EQ(c.joints[0].coulomb, 0.2);
}

TEST(UrdfLoader, FixedJointsOnThePathFoldIntoTheNextJointAndTheTool) {
  // base -fixed(0,0,0.5)-> plate -j1-> link1 -j2-> link2 -fixed(0.2,0,0) rpy yaw 90-> tcp
  Parts p;
  std::string text = urdf(p);
  const std::string j1 = "<parent link=\"base\"/><child link=\"link1\"/>";
  text.replace(text.find(j1), j1.size(), "<parent link=\"plate\"/><child link=\"link1\"/>");
  text.replace(text.find("</robot>"), 8,
               "<link name=\"plate\"/><joint name=\"mount\" type=\"fixed\"><parent link=\"base\"/>"
               "<child link=\"plate\"/><origin xyz=\"0 0 0.5\"/></joint><link name=\"tcp\"/>"
               "<joint name=\"t\" type=\"fixed\"><parent link=\"link2\"/><child link=\"tcp\"/>"
               "<origin xyz=\"0.2 0 0\" rpy=\"0 0 1.5707963267948966\"/></joint></robot>");
  const Chain c = loadUrdfString(text, "arm.urdf");
  EXPECT_EQ(c.tool_link, "tcp");
  EXPECT_LT((c.joints[0].origin - Vec3(0, 0, 0.6)).norm(), 1e-15);
  EXPECT_LT((c.tool_origin - Vec3(0.2, 0, 0)).norm(), 1e-15);
  ChainData d = makeChainData(c);
  chainKinematics(c, d, ChainVec::Zero(2));
  EXPECT_LT((d.tool_p - Vec3(0.5, 0, 0.6)).norm(), 1e-15);
  EXPECT_LT((d.tool_R.col(0) - Vec3(0, 1, 0)).norm(), 1e-15);
}

TEST(UrdfLoader, CollisionPrimitivesAreReadIntoTheirBodies) {
  Parts p;
  p.link1_inertial +=
      "<collision><origin xyz=\"0.1 0 0\"/><geometry><sphere radius=\"0.05\"/></geometry></collision>"
      "<collision><geometry><box size=\"0.1 0.2 0.3\"/></geometry></collision>"
      "<collision><geometry><mesh filename=\"link1.stl\"/></geometry></collision>";
  const Chain c = loadUrdfString(urdf(p), "arm.urdf");
  ASSERT_EQ(c.shapes.size(), 2u);  // the mesh is not a primitive
  EXPECT_EQ(c.shapes[0].body, 0);
  EXPECT_EQ(c.shapes[0].kind, ChainShape::Kind::sphere);
  EXPECT_EQ(c.shapes[0].radius, 0.05);
  EXPECT_EQ(c.shapes[1].size, Vec3(0.1, 0.2, 0.3));
}

TEST(UrdfLoader, MoreThanEightJointsAreRefused) {
  std::string x = "<robot name=\"long\"><link name=\"l0\"/>";
  for (int i = 1; i <= 9; ++i)
    x += "<link name=\"l" + std::to_string(i) + "\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" "
         "iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link><joint name=\"j" +
         std::to_string(i) + "\" type=\"continuous\"><parent link=\"l" + std::to_string(i - 1) +
         "\"/><child link=\"l" + std::to_string(i) + "\"/><origin xyz=\"0.1 0 0\"/></joint>";
  x += "</robot>";
  EXPECT_HAS(errorOf(x), "has 9 movable joints; impnav takes 1 to 8");
}

}  // namespace
}  // namespace impnav
