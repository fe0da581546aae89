// The state report behind `impnav inspect` and impnav.inspect (src/io/inspect.cpp): the values are
// the model's algorithms', the shapes follow the arm, and bad input is one Error naming the option.
#include "impnav/io/inspect.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

std::string messageOf(const auto& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Inspect, Elbow3IsTheModelsAlgorithms) {
  InspectArmOptions o;
  o.robot = "elbow3";
  o.viscous = 0.3;
  const InspectArm arm = InspectArm::load(o);
  EXPECT_EQ(arm.dof(), 3);
  EXPECT_EQ(arm.dim(), 3);
  EXPECT_FALSE(arm.isChain());
  const std::vector<double> q{0.3, -0.7, 1.1}, qd{0.5, -1.2, 2.0}, tau{1.0, -2.0, 0.5};
  const InspectResult r = arm.inspect(q, qd, tau);
  ArmParameters<3> p = elbow3Parameters();
  p.viscous.setConstant(0.3);
  const Model<3> m = buildModel(p);
  const Vec<3> vq(q.data()), vqd(qd.data()), vtau(tau.data());
  EXPECT_EQ(r.x, Eigen::VectorXd(toolPosition(m, vq)));
  EXPECT_EQ(r.J, Eigen::MatrixXd(toolJacobian(m, vq)));
  EXPECT_EQ(r.M, Eigen::MatrixXd(massMatrix(m, vq)));
  EXPECT_EQ(r.bias, Eigen::VectorXd(bias(m, vq, vqd)));
  EXPECT_EQ(r.qdd, Eigen::VectorXd(forwardDynamics(m, vq, vqd, vtau)));
  EXPECT_FALSE(r.has_frame);
}

TEST(Inspect, Planar2GravityInThePlaneChangesTheBias) {
  InspectArmOptions o;
  o.robot = "planar2";
  const std::vector<double> q{0.4, 1.3}, zero{0.0, 0.0};
  const InspectResult level = InspectArm::load(o).inspect(q, zero, zero);
  o.gravity = std::vector<double>{0.0, -9.81};
  const InspectResult r = InspectArm::load(o).inspect(q, zero, zero);
  ASSERT_EQ(r.x.size(), 2);
  ASSERT_EQ(r.J.rows(), 2);
  EXPECT_GT((r.bias - level.bias).norm(), 0.1);  // planar2's default gravity is along -z
}

TEST(Inspect, ChainArmHasTheToolFrame) {
  InspectArmOptions o;
  o.robot = "panda";
  o.payload = 0.5;
  const InspectArm arm = InspectArm::load(o);
  ASSERT_EQ(arm.dof(), 7);
  EXPECT_TRUE(arm.isChain());
  const std::vector<double> q{0.1, -0.4, 0.2, -2.0, 0.3, 1.6, 0.7}, z(7, 0.0);
  const InspectResult r = arm.inspect(q, z, z);
  ASSERT_TRUE(r.has_frame);
  Chain c = loadBundledArm("panda");
  addPointMassToLastBody(c, 0.5, c.tool_origin);
  ChainData d = makeChainData(c);
  ChainVec cq(7);
  for (int i = 0; i < 7; ++i) cq[i] = q[i];
  chainForwardDynamics(c, d, cq, ChainVec::Zero(7), ChainVec::Zero(7));
  chainJacobians(c, d);
  EXPECT_EQ(r.x, Eigen::VectorXd(d.tool_p));
  EXPECT_EQ(r.R, d.tool_R);
  EXPECT_EQ(r.Jr, Eigen::MatrixXd(d.Jr));
  EXPECT_EQ(r.qdd, Eigen::VectorXd(d.qdd));
}

TEST(Inspect, BadInputNamesTheOption) {
  InspectArmOptions o;
  o.robot = "elbow3";
  const InspectArm arm = InspectArm::load(o);
  const std::vector<double> two{0.1, 0.2}, three{0.1, 0.2, 0.3}, huge{1e200, 1e200, 1e200};
  EXPECT_EQ(messageOf([&] { arm.inspect(two, three, three); }),
            "--q: expected 3 comma-separated numbers, got 2");
  EXPECT_EQ(messageOf([&] { arm.inspect(three, three, two); }),
            "--tau: expected 3 comma-separated numbers, got 2");
  EXPECT_NE(messageOf([&] { arm.inspect(three, huge, three); }).find("is not finite at q = "),
            std::string::npos);
  o.tool = "x";
  EXPECT_EQ(messageOf([&] { InspectArm::load(o); }),
            "--tool: elbow3 has a fixed tool point; --tool is for arms from files");
  o = {};
  o.robot = "planar2";
  o.gravity = std::vector<double>{0.0, 0.0, -9.81};
  EXPECT_EQ(messageOf([&] { InspectArm::load(o); }),
            "--gravity: expected 2 comma-separated numbers, got 3");
  o = {};
  o.robot = "no-such-arm";
  EXPECT_NE(messageOf([&] { InspectArm::load(o); }).find("--robot: unknown robot 'no-such-arm'"),
            std::string::npos);
  o.robot = "ur5e";
  o.payload = -1.0;
  EXPECT_EQ(messageOf([&] { InspectArm::load(o); }),
            "--payload: must be a finite number >= 0 kg, got -1");
}

}  // namespace
}  // namespace impnav
