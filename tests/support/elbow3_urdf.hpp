// The thesis elbow arm as a URDF, for the tests that compare an arm from a file with the built-in
// elbow3 (model/chain_forward_dynamics_test.cpp, model/elbow3_urdf_test.cpp,
// sim/chain_simulate_test.cpp), and the comparison itself.
#pragma once

#include <cmath>
#include <random>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"
#include "impnav/model/parameters.hpp"

namespace impnav::testsupport {

// The thesis elbow arm (shared spec robots.md / elbow3Parameters) as a URDF: joint 1 about z at
// height L1, joint 2 at the shoulder turned +90 deg about x, joint 3 at L2 along x, tool at L3;
// the joint limits and torque limits of `p` (effort 0: unlimited).
inline std::string elbow3Urdf(const ArmParameters<3>& p) {
  auto link = [&](int i) {
    const LinkParameters& l = p.links[i];
    return fmt::format(
        "<link name=\"link{}\"><inertial><origin xyz=\"{:.17g} 0 0\"/><mass value=\"{:.17g}\"/>"
        "<inertia ixx=\"{:.17g}\" iyy=\"{:.17g}\" izz=\"{:.17g}\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
        "</inertial></link>\n",
        i + 1, l.com, l.mass, l.inertia.x(), l.inertia.y(), l.inertia.z());
  };
  auto joint = [&](int i, const std::string& xyz, const std::string& rpy) {
    return fmt::format(
        "<joint name=\"q{}\" type=\"revolute\"><parent link=\"{}\"/><child link=\"link{}\"/>"
        "<origin xyz=\"{}\" rpy=\"{}\"/><axis xyz=\"0 0 1\"/><limit lower=\"{:.17g}\" "
        "upper=\"{:.17g}\" effort=\"{:.17g}\" velocity=\"10\"/></joint>\n",
        i + 1, i == 0 ? std::string("base") : fmt::format("link{}", i), i + 1, xyz, rpy,
        p.q_min[i], p.q_max[i], std::isfinite(p.tau_max[i]) ? p.tau_max[i] : 0.0);  // 0 = unlimited
  };
  std::string x = "<robot name=\"elbow3\"><link name=\"base\"/>\n";
  x += link(0) + link(1) + link(2) + "<link name=\"tool\"/>\n";
  x += joint(0, fmt::format("0 0 {:.17g}", p.base_height), "0 0 0");
  x += joint(1, "0 0 0", "1.5707963267948966 0 0");
  x += joint(2, fmt::format("{:.17g} 0 0", p.links[1].length), "0 0 0");
  x += fmt::format("<joint name=\"tool_fixed\" type=\"fixed\"><parent link=\"link3\"/><child "
                   "link=\"tool\"/><origin xyz=\"{:.17g} 0 0\"/></joint>\n</robot>\n",
                   p.links[2].length);
  return x;
}

// Expects the chain `c` to be the built-in elbow3 of `p`: at `samples` random states (q, q̇, τ
// uniform in [-2, 2]) its tool point, Jacobian, J̇q̇, mass matrix, bias, forward dynamics and energy
// equal the closed forms (model/kinematics.hpp, model/dynamics.hpp) to 1e-10 or better.
inline void expectChainIsClosedFormElbow3(const Chain& c, const ArmParameters<3>& p, int samples,
                                          unsigned seed) {
  const Model<3> model = buildModel(p);
  ASSERT_EQ(c.dof, 3);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  ChainData d = makeChainData(c);
  for (int s = 0; s < samples; ++s) {
    const Vec<3> q(u(rng), u(rng), u(rng)), qd(u(rng), u(rng), u(rng)), tau(u(rng), u(rng), u(rng));
    chainForwardDynamics(c, d, q, qd, tau);
    chainJacobians(c, d);
    chainJdotQd(c, d, qd);
    EXPECT_LT((d.tool_p - toolPosition(model, q)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((Mat<3>(d.J) - toolJacobian(model, q)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((d.Jdot_qd - toolJdotQd(model, q, qd)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((Mat<3>(d.M) - massMatrix(model, q)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((Vec<3>(d.bias) - bias(model, q, qd)).cwiseAbs().maxCoeff(), 1e-11);
    EXPECT_LT((Vec<3>(d.qdd) - forwardDynamics(model, q, qd, tau)).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_NEAR(chainEnergy(c, d, q, qd), totalEnergy(model, q, qd), 1e-11);
  }
}

}  // namespace impnav::testsupport
