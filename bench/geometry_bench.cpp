// Geometry benchmarks: ns per signedDistance call for every link-shape/obstacle-shape pair, and
// the broad phase on 100 obstacles x 10 link shapes.
//
// Each pair benchmark cycles through 1024 seeded random poses of the pair (shapes 2–30 cm in a
// 50 cm cube: about 85 % apart, 15 % penetrating), so the figure is a mix of the methods' cases.
// BM_BroadPhase_100x10 computes the world bounds of 10 posed link shapes and the candidate pairs
// within R = 0.05 m of 100 obstacles (20 of each kind) spread over a 2 m cube;
// BM_BroadNarrow_100x10 adds the signed distance of every candidate, as a controller step would.
#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <vector>

#include "impnav/geometry/broad_phase.hpp"
#include "impnav/geometry/distance.hpp"

namespace impnav::geometry::bench {
namespace {

class Sampler {
 public:
  explicit Sampler(std::uint64_t seed) : rng_(seed) {}
  double u(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  Vec3 point(double h) { return {u(-h, h), u(-h, h), u(-h, h)}; }
  Vec3 unit() {
    Vec3 v;
    do v = point(1.0);
    while (v.squaredNorm() > 1.0 || v.squaredNorm() < 1e-6);
    return v.normalized();
  }
  Mat3 rotation() {
    return Eigen::Quaterniond(u(-1, 1), u(-1, 1), u(-1, 1), u(-1, 1)).normalized().toRotationMatrix();
  }
  double size() { return u(0.02, 0.3); }
  Shape shape(ShapeKind kind, double h) {
    switch (kind) {
      case ShapeKind::sphere: return Sphere{point(h), 0.5 * size()};
      case ShapeKind::box: return Box{point(h), Vec3(size(), size(), size()), rotation()};
      case ShapeKind::capsule: {
        const Vec3 c = point(h), d = 0.5 * size() * unit();
        return Capsule{c - d, c + d, 0.3 * size()};
      }
      case ShapeKind::cylinder: return Cylinder{point(h), unit(), size(), 0.5 * size()};
      case ShapeKind::halfspace: return HalfSpace{point(0.5 * h), unit()};
    }
    return Sphere{};
  }

 private:
  std::mt19937_64 rng_;
};

void BM_Distance(benchmark::State& state) {
  const auto a_kind = static_cast<ShapeKind>(state.range(0));
  const auto b_kind = static_cast<ShapeKind>(state.range(1));
  Sampler rnd(20261214 + 10 * state.range(0) + state.range(1));
  std::vector<std::pair<Shape, Shape>> pairs;
  for (int k = 0; k < 1024; ++k) pairs.emplace_back(rnd.shape(a_kind, 0.25), rnd.shape(b_kind, 0.25));
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = pairs[i++ & 1023];
    benchmark::DoNotOptimize(signedDistance(a, b));
  }
  state.SetLabel(std::string(shapeName(a_kind)) + "-" + shapeName(b_kind));
}

void pairArgs(benchmark::internal::Benchmark* b) {
  for (int l : {0, 2, 1, 3})        // link: sphere, capsule, box, cylinder
    for (int o : {0, 1, 2, 3, 4})   // obstacle: sphere, box, capsule, cylinder, plane
      b->Args({l, o});
}
BENCHMARK(BM_Distance)->Apply(pairArgs);

struct Scene {
  std::array<LinkShape, 10> links;
  std::array<Bound, 10> local;
  std::array<RigidTransform, 10> poses;
  std::vector<Shape> obstacles;
  std::vector<Bound> obstacle_bounds;
};

Scene makeScene() {
  Sampler rnd(7);
  Scene s;
  for (int i = 0; i < 10; ++i) {
    s.links[i] = Capsule{Vec3(0, 0, -0.1), Vec3(0, 0, 0.1), 0.06};
    s.local[i] = boundOf(s.links[i]);
    s.poses[i] = RigidTransform{rnd.rotation(), Vec3(0.1 * i - 0.5, 0.0, 0.3)};
  }
  for (int j = 0; j < 100; ++j) {
    s.obstacles.push_back(rnd.shape(static_cast<ShapeKind>(j % 5), 1.0));
    s.obstacle_bounds.push_back(boundOf(s.obstacles.back()));
  }
  return s;
}

void BM_BroadPhase_100x10(benchmark::State& state) {
  const Scene s = makeScene();
  std::array<Bound, 10> world;
  std::array<CandidatePair, 1000> out;
  std::size_t n = 0;
  for (auto _ : state) {
    for (int i = 0; i < 10; ++i) world[i] = moved(s.local[i], s.poses[i]);
    n = candidatePairs(world, s.obstacle_bounds, 0.05, out);
    benchmark::DoNotOptimize(n);
  }
  state.counters["candidates"] = static_cast<double>(n);
}
BENCHMARK(BM_BroadPhase_100x10);

void BM_BroadNarrow_100x10(benchmark::State& state) {
  const Scene s = makeScene();
  std::array<Bound, 10> world;
  std::array<Shape, 10> posed_links;
  std::array<CandidatePair, 1000> out;
  std::size_t n = 0;
  for (auto _ : state) {
    for (int i = 0; i < 10; ++i) {
      world[i] = moved(s.local[i], s.poses[i]);
      posed_links[i] = posed(s.links[i], s.poses[i]);
    }
    n = candidatePairs(world, s.obstacle_bounds, 0.05, out);
    double closest = 1e9;
    for (std::size_t q = 0; q < n; ++q)
      closest = std::min(closest, signedDistance(posed_links[out[q].link],
                                                 s.obstacles[out[q].obstacle]).distance);
    benchmark::DoNotOptimize(closest);
  }
  state.counters["candidates"] = static_cast<double>(n);
}
BENCHMARK(BM_BroadNarrow_100x10);

}  // namespace
}  // namespace impnav::geometry::bench
