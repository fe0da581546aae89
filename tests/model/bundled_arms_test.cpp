// The bundled arms (robots/panda.urdf, robots/ur5e.urdf through src/model/bundled_arms.cpp)
// against independent MJCF models written by hand from the same tables
// (tests/model/data/panda_dh.xml: Franka's modified DH; ur5e_dh.xml: UR's standard DH, in DH
// frames, with UR's CoMs as published), run in MuJoCo: tool point and rotation to 1e-9, M, bias
// and q̈ to 1e-6 relative; and the published numbers (flange at q = 0, masses, limits).
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <random>
#include <sstream>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_loader.hpp"
#include "support/chain_helpers.hpp"

namespace impnav {
namespace {

using namespace testsupport;

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

void compareWithMujoco(const Chain& c, const std::string& xml, const char* site) {
  MujocoChain mj(slurp(std::string(IMPNAV_SOURCE_DIR) + "/tests/model/data/" + xml));
  ASSERT_EQ(mj.nv(), c.dof);
  std::mt19937 rng(77);
  double worst_x = 0.0, worst_M = 0.0, worst_b = 0.0, worst_a = 0.0;
  for (int s = 0; s < 40; ++s) {
    Eigen::VectorXd q(c.dof), qd(c.dof), tau(c.dof);
    for (int i = 0; i < c.dof; ++i) {
      std::uniform_real_distribution<double> in(std::max(c.joints[i].q_min, -3.0),
                                                std::min(c.joints[i].q_max, 3.0));
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      q[i] = in(rng);
      qd[i] = 1.5 * u(rng);
      tau[i] = 5.0 * u(rng);
    }
    ChainState st(c, q, qd, tau);
    mj.forward(q, qd, tau);
    worst_x = std::max(worst_x, (st.d.tool_p - mj.site(site)).cwiseAbs().maxCoeff());
    worst_x = std::max(worst_x, (st.d.tool_R - mj.siteRotation(site)).cwiseAbs().maxCoeff());
    const Eigen::MatrixXd M = st.d.M;
    worst_M = std::max(worst_M, maxAbs(M - mj.M()) / maxAbs(M));
    const Eigen::VectorXd b = st.d.bias, a = st.d.qdd;
    worst_b = std::max(worst_b, (b - mj.bias()).cwiseAbs().maxCoeff() / (1.0 + b.cwiseAbs().maxCoeff()));
    worst_a = std::max(worst_a, (a - mj.qdd()).cwiseAbs().maxCoeff() / (1.0 + a.cwiseAbs().maxCoeff()));
  }
  std::printf("%s vs %s: x/R %.3g, M %.3g, bias %.3g, qdd %.3g\n", c.source.c_str(), xml.c_str(),
              worst_x, worst_M, worst_b, worst_a);
  EXPECT_LT(worst_x, 1e-9);
  EXPECT_LT(worst_M, 1e-6);
  EXPECT_LT(worst_b, 1e-6);
  EXPECT_LT(worst_a, 1e-6);
}

TEST(BundledArms, PandaEqualsTheModelFromFrankasDhTable) {
  const Chain c = loadBundledArm("panda");
  ASSERT_EQ(c.dof, 7);
  EXPECT_EQ(c.base_link, "panda_link0");
  EXPECT_EQ(c.tool_link, "panda_hand_tcp");
  compareWithMujoco(c, "panda_dh.xml", "tcp");
}

TEST(BundledArms, PandaPublishedNumbers) {
  const Chain c = loadBundledArm("panda");
  double mass = 0.0;
  for (int i = 0; i < c.dof; ++i) mass += c.bodies[i].mass;
  EXPECT_NEAR(mass, 16.062132 + 0.73 + 2 * 0.015, 1e-12);  // links 1-7 (Gaz) + hand + fingers
  const double tau_max[7] = {87, 87, 87, 87, 12, 12, 12};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(c.joints[i].effort_limit, tau_max[i]);
  EXPECT_EQ(c.joints[3].q_min, -3.0718);
  EXPECT_EQ(c.joints[3].q_max, -0.0698);
  const auto& welded = c.bodies[6].welded;
  for (const char* l : {"panda_link8", "panda_hand", "panda_hand_tcp", "panda_leftfinger",
                        "panda_rightfinger"})
    EXPECT_NE(std::find(welded.begin(), welded.end(), l), welded.end()) << l;
  ChainData d = makeChainData(c);
  chainKinematics(c, d, ChainVec::Zero(7));
  EXPECT_LT((d.tool_p - Vec3(0.088, 0.0, 0.926 - 0.1034)).norm(), 1e-12);  // TCP below the flange
  const Chain flange = loadBundledArm("panda", {"panda_link8", std::nullopt});
  chainKinematics(flange, d, ChainVec::Zero(7));
  EXPECT_LT((d.tool_p - Vec3(0.088, 0.0, 0.926)).norm(), 1e-12);  // panda.md: flange at q = 0
  int capsules = 0;
  for (const ChainShape& s : c.shapes) {
    EXPECT_EQ(s.kind, ChainShape::Kind::capsule) << s.link;  // every cylinder + 2 spheres merged
    capsules += s.kind == ChainShape::Kind::capsule;
  }
  EXPECT_EQ(capsules, 12);  // franka_ros's A1 .. A12
  for (int i = 0; i < 7; ++i) {
    bool has = false;
    for (const ChainShape& s : c.shapes) has = has || s.body == i;
    EXPECT_TRUE(has) << "body " << i << " has no collision geometry";
  }
}

TEST(BundledArms, Ur5eEqualsTheModelFromUrsDhTable) {
  const Chain c = loadBundledArm("ur5e");
  ASSERT_EQ(c.dof, 6);
  EXPECT_EQ(c.base_link, "base");
  EXPECT_EQ(c.tool_link, "tool0");
  compareWithMujoco(c, "ur5e_dh.xml", "flange");
}

TEST(BundledArms, Ur5ePublishedNumbers) {
  const Chain c = loadBundledArm("ur5e");
  double mass = 0.0;
  for (int i = 0; i < c.dof; ++i) mass += c.bodies[i].mass;
  EXPECT_NEAR(mass, 17.7, 1e-12);
  const double tau_max[6] = {150, 150, 150, 28, 28, 28};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(c.joints[i].effort_limit, tau_max[i]);
  ChainData d = makeChainData(c);
  chainKinematics(c, d, ChainVec::Zero(6));
  EXPECT_LT((d.tool_p - Vec3(-0.8172, -0.2329, 0.0628)).norm(), 1e-12);  // ur5e.md, derived
  int capsules = 0, cylinders = 0;
  for (const ChainShape& s : c.shapes) {
    capsules += s.kind == ChainShape::Kind::capsule;
    cylinders += s.kind == ChainShape::Kind::cylinder;
  }
  EXPECT_EQ(capsules, 8);   // menagerie's M1 .. M8
  EXPECT_EQ(cylinders, 2);  // M9 (flat ends) and the base
  EXPECT_EQ(c.shapes.size(), 10u);
  for (int i = 0; i < 6; ++i) {
    bool has = false;
    for (const ChainShape& s : c.shapes) has = has || s.body == i;
    EXPECT_TRUE(has) << "body " << i << " has no collision geometry";
  }
}

TEST(BundledArms, UnknownNameIsAClearError) {
  try {
    loadBundledArm("kuka");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no bundled arm 'kuka' (bundled: panda, ur5e)"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace impnav
