// Inverse kinematics (src/model/inverse_kinematics.cpp): round trips of the forward kinematics
// over the work volume on the thesis' branch, and the errors for points that cannot be reached
// or would break a joint limit, checked by their text.
#include "impnav/model/inverse_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "impnav/core/error.hpp"
#include "impnav/model/kinematics.hpp"
#include "support/random_states.hpp"

namespace impnav {
namespace {

using testsupport::StateSampler;

// Where the arm is not stretched (|q3| or |q2| above 1e-3 rad) IK recovers q to 1e-9 rad: the
// elbow angle comes from atan2(±sqrt(4 L2² L3² − D²), D), whose rounding error grows like
// eps / |sin q_elbow| towards the boundary of the work volume. Nearer to it only the point is
// compared. The point always comes back to 1e-12 m (a few ulps of the 0.6 m reach).
constexpr double kAngleTol = 1e-9;
constexpr double kPointTol = 1e-12;

// The text of the impnav::Error that f throws.
std::string message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no impnav::Error thrown)";
}

::testing::AssertionResult Says(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

TEST(InverseKinematics, Elbow3RoundTripsOverTheWorkVolume) {
  StateSampler s(31);
  const Model<3> arm = elbow3Model();
  const auto& p = arm.params;
  int compared_angles = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec<3> q;
    for (int i = 0; i < 3; ++i) q[i] = s.uniform(p.q_min[i], p.q_max[i]);
    if (k % 10 == 0) q[2] = -std::abs(s.nearZero());  // near the stretched limit q3 = 0
    if (k % 10 == 1) {                                // on a joint limit
      const int i = s.integer(0, 2);
      q[i] = s.integer(0, 1) ? p.q_min[i] : p.q_max[i];
    }
    const Vec<3> x = toolPosition(arm, q);
    Vec<3> back;
    ASSERT_NO_THROW(back = inverseKinematics(arm, x)) << "q = " << q.transpose();
    ASSERT_LT((toolPosition(arm, back) - x).norm(), kPointTol) << "q = " << q.transpose();
    ASSERT_LE(back[2], 0.0) << "the thesis' branch has q3 <= 0";
    EXPECT_TRUE(withinJointLimits(arm, back, 1e-9));
    if (std::abs(q[2]) > 1e-3) {
      ASSERT_LT((back - q).cwiseAbs().maxCoeff(), kAngleTol)
          << "q = " << q.transpose() << "\nIK = " << back.transpose() << "\n"
          << testsupport::seedText();
      ++compared_angles;
    }
  }
  EXPECT_GT(compared_angles, 15000);
}

TEST(InverseKinematics, Elbow3StretchedAndOnTheLimitCorners) {
  const Model<3> arm = elbow3Model();
  const auto& p = arm.params;
  // q3 = 0 exactly: the point is on the outer sphere (rounding may put it a hair outside).
  for (double q1 : {-1.92, 0.0, 0.7, 1.92})
    for (double q2 : {-0.47, 0.0, 1.0, 1.484}) {
      const Vec<3> q(q1, q2, 0.0);
      const Vec<3> back = inverseKinematics(arm, toolPosition(arm, q));
      EXPECT_LT((back - q).cwiseAbs().maxCoeff(), 1e-7)
          << q.transpose() << " -> " << back.transpose();
    }
  // every corner of the joint box
  for (int corner = 0; corner < 8; ++corner) {
    Vec<3> q;
    for (int i = 0; i < 3; ++i) q[i] = (corner >> i) & 1 ? p.q_max[i] : p.q_min[i];
    const Vec<3> back = inverseKinematics(arm, toolPosition(arm, q));
    EXPECT_LT((back - q).cwiseAbs().maxCoeff(), 1e-7)
        << q.transpose() << " -> " << back.transpose();
  }
}

TEST(InverseKinematics, Planar2RoundTripsOnTheThesisBranch) {
  // The thesis' branch (A.2.1.4–5) is q2 = atan2(C, D) in [0, pi]. q1 stays clear of +-pi, where
  // -pi and pi are the same angle, and q2 clear of pi, where the folded arm's tool is on joint 1
  // and q1 is undefined (L1 = L2).
  StateSampler s(32);
  const Model<2> arm = planar2Model();
  for (int k = 0; k < 20000; ++k) {
    Vec<2> q(s.uniform(-kPi + 1e-6, kPi - 1e-6), s.uniform(0.0, kPi - 1e-3));
    if (k % 10 == 0) q[1] = std::abs(s.nearZero());  // near the stretched singularity q2 = 0
    const Vec<2> x = toolPosition(arm, q);
    const Vec<2> back = inverseKinematics(arm, x);
    ASSERT_LT((toolPosition(arm, back) - x).norm(), kPointTol) << q.transpose();
    ASSERT_GE(back[1], 0.0);
    if (q[1] > 1e-3) {
      ASSERT_LT((back - q).cwiseAbs().maxCoeff(), kAngleTol)
          << "q = " << q.transpose() << "\nIK = " << back.transpose() << "\n"
          << testsupport::seedText();
    }
  }
}

TEST(InverseKinematics, PerturbedArmsRoundTrip) {
  // Other lengths and base heights (L2 != L3, so the inner radius |L2 - L3| is > 0). With
  // L3 > L2 a pose within the limits can put the tool behind the z0 axis (r = L2 cos q2 +
  // L3 cos(q2 + q3) < 0); the thesis' IK takes q1 = atan2(y, x), i.e. always r >= 0, so such a
  // pose comes back as the other, equally valid solution (q1 ± pi): there only the point is
  // compared.
  StateSampler s(33);
  int behind = 0;
  for (int n = 0; n < 30; ++n) {
    const Model<3> arm = buildModel(s.perturbed(elbow3Parameters()));
    const double L2 = arm.params.links[1].length, L3 = arm.params.links[2].length;
    for (int k = 0; k < 200; ++k) {
      Vec<3> q;
      for (int i = 0; i < 3; ++i) q[i] = s.uniform(arm.params.q_min[i], arm.params.q_max[i]);
      q[2] = std::min(q[2], -1e-3);
      const Vec<3> x = toolPosition(arm, q);
      Vec<3> back;
      ASSERT_TRUE(inverseKinematicsUnchecked(arm, x, back)) << q.transpose();
      ASSERT_LT((toolPosition(arm, back) - x).norm(), kPointTol) << q.transpose();
      const double r = L2 * std::cos(q[1]) + L3 * std::cos(q[1] + q[2]);
      if (r > 1e-3) {
        ASSERT_LT((back - q).cwiseAbs().maxCoeff(), kAngleTol) << q.transpose();
      } else {
        ++behind;
      }
    }
  }
  EXPECT_LT(behind, 3000);  // most samples are compared by angle
}

TEST(InverseKinematics, UnreachablePointThrowsNamingThePoint) {
  const Model<3> arm = elbow3Model();
  // 0.81 m from the shoulder, beyond L2 + L3 = 0.6
  const std::string m = message([&] { inverseKinematics(arm, Vec<3>(0.81, 0.0, 0.19)); });
  EXPECT_TRUE(Says(m, "(0.81, 0, 0.19)"));
  EXPECT_TRUE(Says(m, "out of reach"));
  EXPECT_TRUE(Says(m, "elbow3"));
  // just outside the sphere, not just grossly outside
  const std::string m2 = message([&] { inverseKinematics(arm, Vec<3>(0.0, 0.0, 0.19 + 0.6001)); });
  EXPECT_TRUE(Says(m2, "(0, 0, 0.7901)"));
  EXPECT_TRUE(Says(m2, "out of reach"));

  const Model<2> p2 = planar2Model();
  const std::string m3 = message([&] { inverseKinematics(p2, Vec<2>(-0.5, 0.4)); });
  EXPECT_TRUE(Says(m3, "(-0.5, 0.4)"));
  EXPECT_TRUE(Says(m3, "out of reach"));
  EXPECT_TRUE(Says(m3, "planar2"));
  // a non-finite point is refused too, and named
  const std::string m4 = message([&] { inverseKinematics(p2, Vec<2>(std::nan(""), 0.1)); });
  EXPECT_TRUE(Says(m4, "nan"));
  EXPECT_TRUE(Says(m4, "0.1"));
}

TEST(InverseKinematics, ReachablePointOutsideTheJointLimitsThrowsAndSaysWhich) {
  const Model<3> arm = elbow3Model();
  // Behind the base: q1 = pi, beyond q1_max = 1.92.
  const std::string m = message([&] { inverseKinematics(arm, Vec<3>(-0.4, 0.0, 0.19)); });
  EXPECT_TRUE(Says(m, "(-0.4, 0, 0.19)"));
  EXPECT_TRUE(Says(m, "outside"));
  EXPECT_TRUE(Says(m, "q1 = 3.1416"));
  EXPECT_TRUE(Says(m, "[-1.92, 1.92]"));
  EXPECT_FALSE(Says(m, "out of reach"));
  // Far below the shoulder in front: needs q2 < -0.47.
  const std::string m2 = message([&] { inverseKinematics(arm, Vec<3>(0.2, 0.0, -0.3)); });
  EXPECT_TRUE(Says(m2, "(0.2, 0, -0.3)"));
  EXPECT_TRUE(Says(m2, "q2 = "));
  EXPECT_TRUE(Says(m2, "[-0.47, 1.484]"));
  // The unchecked version still reports where the joints would be.
  Vec<3> q;
  ASSERT_TRUE(inverseKinematicsUnchecked(arm, Vec<3>(-0.4, 0.0, 0.19), q));
  EXPECT_NEAR(q[0], kPi, 1e-15);
  EXPECT_FALSE(withinJointLimits(arm, q));
  EXPECT_LT((toolPosition(arm, q) - Vec<3>(-0.4, 0.0, 0.19)).norm(), kPointTol);

  // planar2 with a scenario's tighter limits
  auto p = planar2Parameters();
  p.q_max = Vec<2>(1.0, 2.0);
  const Model<2> p2 = buildModel(p);
  const Vec<2> x = toolPosition(p2, Vec<2>(1.5, 0.5));  // q1 = 1.5 > 1
  const std::string m3 = message([&] { inverseKinematics(p2, x); });
  EXPECT_TRUE(Says(m3, "q1 = 1.5000"));
  EXPECT_TRUE(Says(m3, "outside"));
}

}  // namespace
}  // namespace impnav
