// robots/elbow3.urdf, the thesis elbow arm with capsule collision shapes for the whole-arm path
// (docs/trap-escape.md): its chain kinematics and dynamics equal the built-in elbow3's closed forms
// (model/dynamics.hpp, model/kinematics.hpp) at random states, and its collision shapes are the
// three capsules the file's comment states, the forearm's ending at the tool point.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "impnav/model/parameters.hpp"
#include "support/elbow3_urdf.hpp"

namespace impnav {
namespace {

const std::filesystem::path kFile = std::filesystem::path(IMPNAV_SOURCE_DIR) / "robots/elbow3.urdf";

TEST(Elbow3Urdf, ChainDynamicsEqualTheClosedFormElbow3) {
  const ArmParameters<3> p = elbow3Parameters();
  const Chain c = loadChainFile(kFile);
  ASSERT_EQ(c.dof, 3);
  EXPECT_EQ(c.tool_link, "tool");
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(c.joints[i].q_min, p.q_min[i]);
    EXPECT_EQ(c.joints[i].q_max, p.q_max[i]);
    EXPECT_FALSE(std::isfinite(c.joints[i].effort_limit));  // as the thesis arm: none
  }
  testsupport::expectChainIsClosedFormElbow3(c, p, 100, 14);
}

TEST(Elbow3Urdf, ThreeCapsulesTheForearmsEndingAtTheTool) {
  const Chain c = loadChainFile(kFile);
  ASSERT_EQ(c.shapes.size(), 3u);
  const double radius[3] = {0.04, 0.03, 0.02};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(c.shapes[i].kind, ChainShape::Kind::capsule);
    EXPECT_EQ(c.shapes[i].body, static_cast<int>(i));
    EXPECT_DOUBLE_EQ(c.shapes[i].radius, radius[i]);
  }
  // at random postures the forearm capsule's far tip (axis end + radius along it) is the tool
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  ChainData d = makeChainData(c);
  for (int s = 0; s < 20; ++s) {
    chainKinematics(c, d, Vec<3>(u(rng), u(rng), u(rng)));
    const auto cap = std::get<geometry::Capsule>(
        geometry::posed(linkShapeOf(c.shapes[2]), bodyPose(d, c.shapes[2].body)));
    const Vec3 far = (cap.a - d.tool_p).norm() > (cap.b - d.tool_p).norm() ? cap.b : cap.a;
    const Vec3 near = far == cap.a ? cap.b : cap.a;
    EXPECT_LT((far + cap.radius * (far - near).normalized() - d.tool_p).norm(), 1e-12);
  }
  // the column reaches from the floor (z = 0) to the shoulder (z = L1 = 0.19)
  chainKinematics(c, d, Vec<3>::Zero());
  const auto col = std::get<geometry::Capsule>(
      geometry::posed(linkShapeOf(c.shapes[0]), bodyPose(d, c.shapes[0].body)));
  EXPECT_NEAR(std::min(col.a.z(), col.b.z()) - col.radius, 0.0, 1e-12);
  EXPECT_NEAR(std::max(col.a.z(), col.b.z()) + col.radius, 0.19, 1e-12);
}

}  // namespace
}  // namespace impnav
