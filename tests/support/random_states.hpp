// Seeded random states of the arms for the physics tests, near-singular poses included.
//
// The seed is fixed (kDefaultSeed) so that a failure reproduces; set IMPNAV_TEST_SEED=<integer>
// to explore other states. Tests print the seed in their failure messages (seedText()).
// Free of GoogleTest.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

#include "impnav/core/types.hpp"
#include "impnav/model/parameters.hpp"

namespace impnav::testsupport {

inline constexpr std::uint64_t kDefaultSeed = 19900501;  // any fixed value

inline std::uint64_t testSeed() {
  if (const char* s = std::getenv("IMPNAV_TEST_SEED"); s && *s)
    return static_cast<std::uint64_t>(std::strtoull(s, nullptr, 10));
  return kDefaultSeed;
}

inline std::string seedText() { return "IMPNAV_TEST_SEED=" + std::to_string(testSeed()); }

class StateSampler {
 public:
  // `salt` keeps the streams of different tests independent for one seed.
  explicit StateSampler(std::uint64_t salt = 0) : rng_(testSeed() * 0x9E3779B97F4A7C15ull + salt) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

  template <int N>
  Vec<N> uniformVec(double lo, double hi) {
    Vec<N> v;
    for (int i = 0; i < N; ++i) v[i] = uniform(lo, hi);
    return v;
  }

  // A small signed offset, |d| in [1e-12, 1e-3] log-uniformly, or exactly 0 one time in eight.
  double nearZero() {
    if (integer(0, 7) == 0) return 0.0;
    const double mag = std::pow(10.0, uniform(-12.0, -3.0));
    return integer(0, 1) ? mag : -mag;
  }

  // Joint angles: mostly uniform over [-pi, pi], a third of them near a singular pose of the arm
  // (elbow3: q3 ~ 0 stretched, or the tool point near the z0 axis; planar2: q2 ~ 0 or ~ +-pi).
  template <int N>
  Vec<N> angles(const ArmParameters<N>& p) {
    Vec<N> q = uniformVec<N>(-kPi, kPi);
    const int kind = integer(0, 5);
    if constexpr (N == 3) {
      if (kind == 0) {
        q[2] = nearZero();
      } else if (kind == 1) {
        // L2 cos q2 + L3 cos(q2 + q3) = 0 puts the tool on the z0 axis.
        const double L2 = p.links[1].length, L3 = p.links[2].length;
        const double c = -L2 * std::cos(q[1]) / L3;
        if (std::abs(c) <= 1.0)
          q[2] = (integer(0, 1) ? 1.0 : -1.0) * std::acos(c) - q[1] + nearZero();
      }
    } else {
      (void)p;
      if (kind == 0) q[1] = nearZero();
      if (kind == 1) q[1] = (integer(0, 1) ? kPi : -kPi) + nearZero();
    }
    return q;
  }

  // Joint rates [rad/s]: usually moderate, sometimes fast, sometimes exactly zero.
  template <int N>
  Vec<N> rates() {
    const int kind = integer(0, 9);
    if (kind == 0) return Vec<N>::Zero();
    if (kind == 1) return uniformVec<N>(-10.0, 10.0);
    return uniformVec<N>(-3.0, 3.0);
  }

  template <int N>
  Vec<N> torques() {
    return uniformVec<N>(-5.0, 5.0);
  }

  // Gravity of any direction and magnitude up to ~15 m/s^2 (planar2: in its plane).
  template <int N>
  Vec3 gravity() {
    Vec3 g = uniformVec<3>(-10.0, 10.0);
    if constexpr (N == 2) g.z() = 0.0;
    return g;
  }

  // The default arm with its physical parameters perturbed (lengths, masses, COMs, inertias,
  // base height, payload, gravity): the tests then hold for "a later arm is data".
  template <int N>
  ArmParameters<N> perturbed(ArmParameters<N> p) {
    for (int i = 0; i < N; ++i) {
      auto& l = p.links[i];
      if (l.length > 0.0) l.length *= uniform(0.5, 2.0);
      l.mass *= uniform(0.3, 3.0);
      l.com = uniform(-0.2, 1.2) * (l.length > 0.0 ? l.length : 0.1);
      // principal inertias satisfying the triangle inequality (a physical body)
      const double a = uniform(0.01, 0.2), b = uniform(0.01, 0.2);
      const double c = uniform(std::abs(a - b), a + b);
      l.inertia = Vec3(a, b, c) * uniform(0.1, 1.0);
    }
    if constexpr (N == 3) p.base_height = uniform(0.0, 0.5);
    p.payload = integer(0, 1) ? uniform(0.0, 3.0) : 0.0;
    p.gravity = gravity<N>();
    return p;
  }

 private:
  std::mt19937_64 rng_;
};

}  // namespace impnav::testsupport
