// The proximity sensor (control/obstacles.hpp) and the line-of-sight test (navigation.hpp)
// against brute force over seeded random scenes: the sensor skips the square root of obstacles
// that cannot win, and that shortcut must never change its answer.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "impnav/control/navigation.hpp"
#include "impnav/control/obstacles.hpp"
#include "support/random_states.hpp"

namespace impnav {
namespace {

using testsupport::StateSampler;

template <int N>
std::vector<Obstacle<N>> randomScene(StateSampler& rng) {
  std::vector<Obstacle<N>> obs(static_cast<std::size_t>(rng.integer(1, 40)));
  for (auto& o : obs) {
    o.center = rng.uniformVec<N>(-1.0, 1.0);
    o.radius = rng.uniform(0.01, 0.6);  // large ones overlap and contain the tool point
  }
  // Exact ties and duplicates, which the rule resolves to the first listed.
  if (obs.size() > 3) obs[obs.size() - 1] = obs[1];
  return obs;
}

// The closest surface point by the definition: every obstacle, square roots and all.
template <int N>
SensedPoint<N> bruteForce(const std::vector<Obstacle<N>>& obs, const Vec<N>& x) {
  SensedPoint<N> best;
  for (int i = 0; i < static_cast<int>(obs.size()); ++i) {
    const double dist = (x - obs[i].center).norm() - obs[i].radius;
    if (best.valid && !(dist < best.distance - 1e-12)) continue;
    best.valid = true;
    best.index = i;
    best.distance = dist;
  }
  return best;
}

template <int N>
void sensorMatchesBruteForce(std::uint64_t salt) {
  StateSampler rng(salt);
  for (int scene = 0; scene < 2000; ++scene) {
    const std::vector<Obstacle<N>> obs = randomScene<N>(rng);
    const Vec<N> x = rng.uniformVec<N>(-1.2, 1.2);
    const SensedPoint<N> s = senseClosest<N>(obs, x);
    const SensedPoint<N> ref = bruteForce<N>(obs, x);
    ASSERT_TRUE(s.valid);
    ASSERT_EQ(s.index, ref.index) << "scene " << scene << ", " << testsupport::seedText();
    EXPECT_EQ(s.distance, ref.distance);
    const Obstacle<N>& o = obs[static_cast<std::size_t>(s.index)];
    EXPECT_NEAR(s.normal.norm(), 1.0, 1e-14);
    EXPECT_NEAR((s.point - o.center).norm(), o.radius, 1e-14);
    EXPECT_NEAR((x - s.point).dot(s.normal), s.distance, 1e-14);  // signed, along the normal
  }
}

TEST(Sensor, SpheresMatchBruteForce) { sensorMatchesBruteForce<3>(301); }
TEST(Sensor, CirclesMatchBruteForce) { sensorMatchesBruteForce<2>(302); }

TEST(Sensor, ToolAtACentreGetsADefinedNormal) {
  const std::vector<Obstacle<2>> obs = {{Vec<2>(0.3, 0.1), 0.05}};
  const SensedPoint<2> s = senseClosest<2>(obs, Vec<2>(0.3, 0.1));
  EXPECT_EQ(s.distance, -0.05);
  EXPECT_EQ(s.normal, Vec<2>::UnitX());
}

// The segment a→b is blocked exactly when some obstacle has a point of the segment inside or
// on its surface; checked against dense sampling of the segment, away from grazing contacts.
template <int N>
void lineOfSightMatchesSampling(std::uint64_t salt) {
  StateSampler rng(salt);
  int blocked = 0, clear = 0;
  for (int scene = 0; scene < 400; ++scene) {
    const std::vector<Obstacle<N>> obs = randomScene<N>(rng);
    const Vec<N> a = rng.uniformVec<N>(-1.2, 1.2), b = rng.uniformVec<N>(-1.2, 1.2);
    double margin = 1e300;  // min over obstacles of (segment distance − radius)
    for (const auto& o : obs) {
      double d = 1e300;
      for (int k = 0; k <= 4000; ++k) {  // spacing < 1 mm: the sampled distance is < 0.5 mm long
        const Vec<N> p = a + (b - a) * (k / 4000.0);
        d = std::min(d, (p - o.center).norm());
      }
      margin = std::min(margin, d - o.radius);
    }
    if (std::abs(margin) < 2e-3) continue;  // grazing: sampling cannot decide
    const bool clear_ref = margin > 0.0;
    EXPECT_EQ(lineOfSightClear<N>(obs, a, b), clear_ref) << "scene " << scene;
    ++(clear_ref ? clear : blocked);
  }
  EXPECT_GT(blocked, 20);
  EXPECT_GT(clear, 20);
}

TEST(LineOfSight, SpheresMatchSampling) { lineOfSightMatchesSampling<3>(303); }
TEST(LineOfSight, CirclesMatchSampling) { lineOfSightMatchesSampling<2>(304); }

TEST(LineOfSight, DegenerateSegmentIsThePoint) {
  const std::vector<Obstacle<3>> obs = {{Vec<3>(0, 0, 0), 0.1}};
  EXPECT_FALSE(lineOfSightClear<3>(obs, Vec<3>(0.05, 0, 0), Vec<3>(0.05, 0, 0)));
  EXPECT_TRUE(lineOfSightClear<3>(obs, Vec<3>(0.2, 0, 0), Vec<3>(0.2, 0, 0)));
}

}  // namespace
}  // namespace impnav
