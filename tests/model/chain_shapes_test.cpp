// linkShapeOf / bodyPose / poseChainShapes (src/model/chain_shapes.cpp) on the bundled Panda:
// the file's numbers by hand at q = 0, rigid motion with the body at random postures (distances
// between a body's shapes and the tool point kept), the base's shapes never moving.
#include <gtest/gtest.h>

#include <random>
#include <variant>
#include <vector>

#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"

namespace impnav {
namespace {

std::vector<geometry::Shape> posedAt(const Chain& arm, const ChainVec& q, ChainData& kin) {
  std::vector<geometry::LinkShape> local;
  for (const ChainShape& s : arm.shapes) local.push_back(linkShapeOf(s));
  std::vector<geometry::Shape> out(arm.shapes.size());
  chainKinematics(arm, kin, q);
  poseChainShapes(arm, kin, local, out);
  return out;
}

TEST(ChainShapes, PandaLink1CapsuleAtZeroIsTheFilesNumbers) {
  // panda.urdf: joint1 at z = 0.333; link1's capsule: cylinder r 0.09, length 0.283 at
  // z = −0.1915 in link1 (with its two end spheres): at q = 0 the core runs from z = 0 to 0.283.
  const Chain arm = loadBundledArm("panda");
  ChainData kin = makeChainData(arm);
  const auto posed = posedAt(arm, ChainVec::Zero(7), kin);
  ASSERT_EQ(arm.shapes[1].link, "panda_link1");
  const auto& c = std::get<geometry::Capsule>(posed[1]);
  const Vec3 lo = c.a.z() < c.b.z() ? c.a : c.b, hi = c.a.z() < c.b.z() ? c.b : c.a;
  EXPECT_LT((lo - Vec3(0, 0, 0.333 - 0.1915 - 0.1415)).norm(), 1e-12);
  EXPECT_LT((hi - Vec3(0, 0, 0.333 - 0.1915 + 0.1415)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(c.radius, 0.09);
  // the base's capsule (link0, body −1): cylinder along x at (−0.075, 0, 0.06)
  ASSERT_EQ(arm.shapes[0].body, -1);
  const auto& b = std::get<geometry::Capsule>(posed[0]);
  EXPECT_LT((0.5 * (b.a + b.b) - Vec3(-0.075, 0, 0.06)).norm(), 1e-12);
  EXPECT_LT(std::abs(std::abs((b.b - b.a).normalized().x()) - 1.0), 1e-12);
}

Vec3 centreOf(const geometry::Shape& s) {
  const auto& c = std::get<geometry::Capsule>(s);
  return 0.5 * (c.a + c.b);
}

TEST(ChainShapes, ShapesMoveRigidlyWithTheirBodies) {
  const Chain arm = loadBundledArm("panda");
  ChainData kin = makeChainData(arm), kin0 = makeChainData(arm);
  const auto ref = posedAt(arm, ChainVec::Zero(7), kin0);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int s = 0; s < 20; ++s) {
    ChainVec q(7);
    for (int i = 0; i < 7; ++i) q[i] = u(rng);
    const auto posed = posedAt(arm, q, kin);
    for (std::size_t i = 0; i < arm.shapes.size(); ++i) {
      const int b = arm.shapes[i].body;
      const auto& c = std::get<geometry::Capsule>(posed[i]);
      const auto& c0 = std::get<geometry::Capsule>(ref[i]);
      EXPECT_NEAR((c.b - c.a).norm(), arm.shapes[i].length, 1e-12);
      // in the body frame, the same at every posture
      const geometry::RigidTransform x = bodyPose(kin, b), x0 = bodyPose(kin0, b);
      EXPECT_LT((x.rotation.transpose() * (c.a - x.translation) -
                 x0.rotation.transpose() * (c0.a - x0.translation)).norm(), 1e-12);
      if (b < 0) {
        EXPECT_EQ((c.a - c0.a).norm(), 0.0);
      }
      // the shapes of the last body keep their distance to the tool point
      if (b == arm.dof - 1) {
        EXPECT_NEAR((centreOf(posed[i]) - kin.tool_p).norm(),
                    (centreOf(ref[i]) - kin0.tool_p).norm(), 1e-12);
      }
      // and pairs of shapes on one body keep theirs
      for (std::size_t j = i + 1; j < arm.shapes.size(); ++j)
        if (arm.shapes[j].body == b) {
          EXPECT_NEAR((centreOf(posed[i]) - centreOf(posed[j])).norm(),
                      (centreOf(ref[i]) - centreOf(ref[j])).norm(), 1e-12);
        }
    }
  }
}

TEST(ChainShapes, EveryKindBecomesItsGeometryShape) {
  ChainShape s;
  s.origin = Vec3(0.1, 0.2, 0.3);
  s.rotation = Eigen::AngleAxisd(0.5, Vec3::UnitX()).toRotationMatrix();
  s.radius = 0.05;
  s.length = 0.2;
  s.size = Vec3(0.1, 0.2, 0.3);
  s.kind = ChainShape::Kind::sphere;
  EXPECT_EQ(std::get<geometry::Sphere>(linkShapeOf(s)).center, s.origin);
  s.kind = ChainShape::Kind::cylinder;
  const auto cyl = std::get<geometry::Cylinder>(linkShapeOf(s));
  EXPECT_LT((cyl.axis - s.rotation.col(2)).norm(), 1e-15);
  EXPECT_EQ(cyl.height, 0.2);
  s.kind = ChainShape::Kind::box;
  const auto box = std::get<geometry::Box>(linkShapeOf(s));
  EXPECT_EQ(box.size, s.size);
  EXPECT_EQ(box.rotation, s.rotation);
  s.kind = ChainShape::Kind::capsule;
  const auto cap = std::get<geometry::Capsule>(linkShapeOf(s));
  EXPECT_LT((cap.b - cap.a - 0.2 * s.rotation.col(2)).norm(), 1e-15);
}

}  // namespace
}  // namespace impnav
