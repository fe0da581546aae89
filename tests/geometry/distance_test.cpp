// signedDistance against FCL and against exact certificates, for every link-shape/obstacle-shape
// pair, on 10,000 seeded random poses per pair (separated, penetrating and touching ones).
//
// What is compared, and why:
//  * Certificate (no oracle): for convex A, B the signed distance is the maximum over unit n of
//    gap(n) = −h_A(n) − h_B(−n) (h: support value, written here from the textbook formulas). The
//    result's own normal must attain its distance, gap(normal) = distance, no other direction
//    (random ones) may exceed it, and the witness points must lie on the surfaces (exact SDFs)
//    with point_b − point_a = distance·normal. Together: a feasible pair and a separating
//    direction at the same value, i.e. the exact answer, apart or penetrating.
//    Tolerance 1e-9 m for the closed forms and the polytope pairs (capsule–box, box–box), whose
//    GJK/EPA terminate exactly. Pairs with a cylinder on the GJK/EPA path (capsule– when the
//    capsule's segment meets the cylinder, box–, cylinder–cylinder) converge on a curved surface
//    (capsule–cylinder with the segment apart is exact: CapsuleCylinder.* below): they stop at a relative gap of 1e-10 or when
//    rounding stalls them (cap-to-face contacts converge slowly). For them at least 95 % of the
//    pairs must meet 1e-9 m and every pair kCurvedTolerance = 2e-4 m (measured worst 1.1e-4 m,
//    docs/geometry.md; this is the known limit of the method, not FCL's).
//  * FCL distance when apart: FCL's closed forms (sphere–sphere, –capsule, –box, –cylinder,
//    capsule–capsule) at 1e-11 m (relative to 1 + distance): its sphere–cylinder rounds to 6e-12
//    where ours meets the certificate to 1e-14. Its GJK pairs (libccd) stop when an
//    iteration changes the distance by less than DistanceRequest::distance_tolerance; at the
//    default 1e-6 they are off by up to millimetres here (measured), so the test asks for 1e-12,
//    where FCL agrees to ~1e-7, and compares at 1e-6 m. Half-spaces are 20 m boxes for FCL's
//    distance (it has no GJK support for them).
//  * FCL's sign: its collide() (half-spaces as fcl::Halfspace) must agree with ours whenever
//    |distance| > 1e-6.
//  * FCL's penetration depth: see PenetrationDepthAgainstFcl.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "geometry/fcl_oracle.hpp"
#include "impnav/geometry/distance.hpp"
#include "support/alloc_counter.hpp"
#include "support/random_states.hpp"

namespace impnav::geometry {
namespace {

using testsupport::pointSdf;
using testsupport::ShapeSampler;
using testsupport::supportValue;

constexpr int kPairsPerCase = 10000;
constexpr double kCurvedTolerance = 2e-4;  // [m] see the header comment

// gap(n) = −h_A(n) − h_B(−n), n unit from A toward B; a half-space B has finite h_B only along
// its normal.
double gap(const Shape& a, const Shape& b, const Vec3& n) {
  double hb;
  if (kindOf(b) == ShapeKind::halfspace) {
    const auto& h = std::get<HalfSpace>(b);
    if ((-n - h.normal).norm() > 1e-9) return -std::numeric_limits<double>::infinity();
    hb = h.normal.dot(h.point);
  } else {
    hb = supportValue(b, -n);
  }
  return -supportValue(a, n) - hb;
}

bool fclClosedForm(ShapeKind a, ShapeKind b) {
  auto is = [&](ShapeKind x, ShapeKind y) { return (a == x && b == y) || (a == y && b == x); };
  return is(ShapeKind::sphere, ShapeKind::sphere) || is(ShapeKind::sphere, ShapeKind::capsule) ||
         is(ShapeKind::sphere, ShapeKind::box) || is(ShapeKind::sphere, ShapeKind::cylinder) ||
         is(ShapeKind::capsule, ShapeKind::capsule);
}

struct PairCase {
  ShapeKind link;
  ShapeKind obstacle;
};

std::string caseName(const testing::TestParamInfo<PairCase>& info) {
  return std::string(shapeName(info.param.link)) + "_" + shapeName(info.param.obstacle);
}

std::vector<PairCase> allPairs() {
  std::vector<PairCase> out;
  for (ShapeKind l : {ShapeKind::sphere, ShapeKind::capsule, ShapeKind::box, ShapeKind::cylinder})
    for (ShapeKind o : {ShapeKind::sphere, ShapeKind::box, ShapeKind::capsule, ShapeKind::cylinder,
                        ShapeKind::halfspace})
      out.push_back({l, o});
  return out;
}

class DistancePair : public testing::TestWithParam<PairCase> {};

// The witnesses and normal of r are consistent: on the surfaces, difference = distance·normal,
// and the normal's gap is the distance.
// Returns the largest violation [m].
double expectConsistent(const Shape& a, const Shape& b, const DistanceResult& r, double tol,
                        const char* what, int k) {
  EXPECT_TRUE(std::isfinite(r.distance)) << what << " #" << k;
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12) << what << " #" << k;
  const double e = std::max({(r.point_b - r.point_a - r.distance * r.normal).norm(),
                             std::abs(pointSdf(a, r.point_a)), std::abs(pointSdf(b, r.point_b)),
                             std::abs(gap(a, b, r.normal) - r.distance)});
  EXPECT_LE(e, tol) << what << " #" << k << ": d " << r.distance << " sdf_a "
                    << pointSdf(a, r.point_a) << " sdf_b " << pointSdf(b, r.point_b) << " gap "
                    << gap(a, b, r.normal);
  return e;
}

// Pairs that run GJK/EPA (no closed form): capsule–box, box–box and those with a cylinder.
bool gjkPath(ShapeKind a, ShapeKind b) {
  auto has = [&](ShapeKind x) { return a == x || b == x; };
  if (has(ShapeKind::halfspace) || has(ShapeKind::sphere)) return false;
  return has(ShapeKind::box) || has(ShapeKind::cylinder);
}

bool curved(ShapeKind a, ShapeKind b) {
  const bool cyl = a == ShapeKind::cylinder || b == ShapeKind::cylinder;
  const bool other_point = a == ShapeKind::sphere || b == ShapeKind::sphere;
  const bool plane = a == ShapeKind::halfspace || b == ShapeKind::halfspace;
  return cyl && !other_point && !plane;
}

TEST_P(DistancePair, AgreesWithFclAndCertificates) {
  const PairCase pc = GetParam();
  ShapeSampler rnd(impnav::testsupport::testSeed() + 31 * static_cast<int>(pc.link) +
                   7 * static_cast<int>(pc.obstacle));
  const bool exact_fcl = fclClosedForm(pc.link, pc.obstacle);
  const double fcl_tol_abs = exact_fcl ? 1e-11 : 1e-6;
  const bool halfspace = pc.obstacle == ShapeKind::halfspace;
  const double tol = curved(pc.link, pc.obstacle) ? kCurvedTolerance : 1e-9;
  double worst_fcl = 0.0, worst_upper = -1.0, worst_other_dir = -1.0, worst_touch = 0.0;
  double worst_cert = 0.0;
  int separated = 0, penetrating = 0, sign_checked = 0, above_1e9 = 0;
  for (int k = 0; k < kPairsPerCase; ++k) {
    const Shape a = rnd.shape(pc.link);
    const Shape b = rnd.shape(pc.obstacle);
    const DistanceResult r = signedDistance(a, b);
    const double e = expectConsistent(a, b, r, tol, "pair", k);
    worst_cert = std::max(worst_cert, e);
    above_1e9 += e > 1e-9;
    // (b, a) is the mirror image.
    const DistanceResult rs = signedDistance(b, a);
    EXPECT_NEAR(rs.distance, r.distance, tol) << "swapped #" << k;
    // No direction separates better than ours: random ones and the axis through the centres.
    for (int q = 0; q < 8 && !halfspace; ++q)
      worst_other_dir = std::max(worst_other_dir, gap(a, b, rnd.unit()) - r.distance);
    EXPECT_LE(worst_other_dir, tol) << "a direction separates better #" << k;
    if (r.distance > 1e-6) {
      ++separated;
      // FCL models a half-space as a 20 m box here; its GJK tolerance is relative to that size.
      const testsupport::FclDistance f = testsupport::fclDistance(a, b, false, 1e-12);
      worst_fcl = std::max(worst_fcl, std::abs(f.distance - r.distance));
      EXPECT_NEAR(f.distance, r.distance, fcl_tol_abs * (1.0 + r.distance)) << "FCL distance #" << k;
      // Ours is the minimum: no feasible pair (FCL's witnesses, if on the surfaces) is closer.
      if (std::abs(pointSdf(a, f.point_a)) < 1e-12 && std::abs(pointSdf(b, f.point_b)) < 1e-12) {
        const double upper = (f.point_b - f.point_a).norm();
        worst_upper = std::max(worst_upper, r.distance - upper);
        // (FCL's points may sit 1e-12 inside their shapes: 1e-11)
        EXPECT_LE(r.distance, upper + (curved(pc.link, pc.obstacle) ? tol : 1e-11))
            << "FCL witness pair closer #" << k;
      }
    } else if (r.distance < -1e-6) {
      ++penetrating;
    }
    if (std::abs(r.distance) > 1e-6) {
      ++sign_checked;
      EXPECT_EQ(testsupport::fclCollide(a, b), r.distance < 0.0) << "FCL sign #" << k << " d "
                                                                 << r.distance;
    }
    // Touching: B moved along −distance·normal touches A.
    const Shape bt = translated(b, -r.distance * r.normal);
    const DistanceResult rt = signedDistance(a, bt);
    worst_touch = std::max(worst_touch, std::abs(rt.distance));
    EXPECT_NEAR(rt.distance, 0.0, tol) << "touching #" << k;
    EXPECT_LE(std::abs(pointSdf(a, rt.point_a)), tol) << "touching #" << k;
    EXPECT_LE(std::abs(pointSdf(bt, rt.point_b)), tol) << "touching #" << k;
    // Known limit (docs/geometry.md): at exact contact the GJK pairs' normal is not reliable (the
    // witnesses' difference is rounding noise), so its certificate is checked for the closed
    // forms only.
    if (!gjkPath(pc.link, pc.obstacle)) expectConsistent(a, bt, rt, tol, "touching", k);
  }
  EXPECT_LE(above_1e9, curved(pc.link, pc.obstacle) ? kPairsPerCase / 20 : 0);
  EXPECT_GT(separated, kPairsPerCase / 10);
  if (!halfspace) {
    EXPECT_GT(penetrating, kPairsPerCase / 20);
  }
  std::printf("[geometry] %-9s %-9s apart %5d penetrating %5d | certificate worst %.1e, "
              "%d > 1e-9 | |ours-FCL| worst %.1e (tol %.0e) | ours - FCL pair %.1e | "
              "touch %.1e\n",
              shapeName(pc.link), shapeName(pc.obstacle), separated, penetrating, worst_cert,
              above_1e9, worst_fcl, fcl_tol_abs, worst_upper, worst_touch);
  EXPECT_GT(sign_checked, kPairsPerCase / 2);
}

// Penetration depth against FCL's signed distance (libccd EPA; its documentation: "the computed
// penetration depth is within tolerance (1e-6) to the true depth"). FCL's EPA answers with a face
// of a polytope inside A − B, so its depth is a lower bound: FCL's signed distance >= the true one
// >= ours (ours is gap(normal), a lower bound of the true signed distance, by the certificate).
// So ours <= FCL's + 1e-9 always, and FCL − ours <= 1e-5 (FCL's tolerance, with the margin of its
// own stopping test). Sphere–sphere is left out: FCL's signed distance reports depths off by up to
// 1.1e-3 m there (measured); ours is the closed form r_a + r_b − |c_a − c_b|, which the
// certificate in AgreesWithFclAndCertificates checks to 1e-15.
TEST_P(DistancePair, PenetrationDepthAgainstFcl) {
  const PairCase pc = GetParam();
  if (pc.obstacle == ShapeKind::halfspace) GTEST_SKIP() << "FCL has no signed distance for planes";
  if (pc.link == ShapeKind::sphere && pc.obstacle == ShapeKind::sphere)
    GTEST_SKIP() << "FCL's sphere-sphere depth is off by up to 1e-3 m (see above)";
  ShapeSampler rnd(impnav::testsupport::testSeed() + 1000 + 31 * static_cast<int>(pc.link) +
                   7 * static_cast<int>(pc.obstacle));
  double worst = 0.0, worst_over = -1.0;
  int compared = 0;
  for (int k = 0; compared < 2000 && k < 100000; ++k) {
    const Shape a = rnd.shape(pc.link, 0.08);
    const Shape b = rnd.shape(pc.obstacle, 0.08);
    const DistanceResult r = signedDistance(a, b);
    if (!(r.distance < -1e-4)) continue;
    ++compared;
    const testsupport::FclDistance f = testsupport::fclDistance(a, b, true);
    worst = std::max(worst, std::abs(f.distance - r.distance));
    worst_over = std::max(worst_over, r.distance - f.distance);
    EXPECT_LE(r.distance, f.distance + 1e-9) << "deeper than FCL's lower bound #" << k;
    EXPECT_LE(f.distance - r.distance, 1e-5) << "FCL depth #" << k;
  }
  EXPECT_EQ(compared, 2000);
  std::printf("[geometry] %-9s %-9s penetrating %d: |ours-FCL| worst %.1e, ours-FCL max %.1e\n",
              shapeName(pc.link), shapeName(pc.obstacle), compared, worst, worst_over);
}

// No heap allocation in any pair, apart, touching or penetrating (the first call included).
TEST_P(DistancePair, AllocatesNothing) {
  const PairCase pc = GetParam();
  ShapeSampler rnd(impnav::testsupport::testSeed() + 2000);
  std::vector<std::pair<Shape, Shape>> cases;
  for (int k = 0; k < 200; ++k) cases.emplace_back(rnd.shape(pc.link), rnd.shape(pc.obstacle));
  double sum = 0.0;
  EXPECT_EQ(impnav::testsupport::countAllocations([&] {
              for (const auto& [a, b] : cases) sum += signedDistance(a, b).distance;
            }),
            0u);
  EXPECT_TRUE(std::isfinite(sum));
}

INSTANTIATE_TEST_SUITE_P(Geometry, DistancePair, testing::ValuesIn(allPairs()), caseName);

// Capsule–cylinder where the capsule's core segment misses the cylinder: the closed form (side
// and cap minima) or the bracketed root of the convex distance's slope along the segment
// (distance.cpp, segmentCylinderApart), not GJK. On 10,000 random pairs whose cores are apart
// (the capsules' radii make some of them touch and penetrate), and on each pair moved to touch:
// the certificate (witnesses on the surfaces, difference = distance·normal, the normal's support
// gap = the distance, no random direction separating better) at 1e-12 m like the closed forms
// (measured worst 2.4e-14 m);
// FCL's distance (GJK, libccd at tolerance 1e-12: ~1e-7 accurate on curved pairs) at 1e-6 m; and
// FCL's witness pair, where on the surfaces, never closer than ours (+1e-11: ours is the
// minimum). The GJK path it replaces met 1e-9 on 95 % of such pairs and 2e-4 m on every one.
TEST(CapsuleCylinder, ExactWhereTheCoreSegmentMissesTheCylinder) {
  ShapeSampler rnd(impnav::testsupport::testSeed() + 4242);
  int pairs = 0, touching = 0, penetrating = 0, compared = 0;
  double worst_cert = 0.0, worst_fcl = 0.0, worst_upper = -1.0, worst_touch = 0.0;
  for (int k = 0; pairs < kPairsPerCase && k < 10 * kPairsPerCase; ++k) {
    const Shape a = rnd.shape(ShapeKind::capsule);
    const Shape b = rnd.shape(ShapeKind::cylinder);
    const double radius = std::get<Capsule>(a).radius;
    const DistanceResult r = signedDistance(a, b);
    if (!(r.distance + radius > 1e-9)) continue;  // the core segment meets the cylinder: GJK/EPA
    ++pairs;
    penetrating += r.distance < 0.0;
    worst_cert = std::max(worst_cert, expectConsistent(a, b, r, 1e-12, "capsule-cylinder", k));
    for (int q = 0; q < 8; ++q) {
      const double better = gap(a, b, rnd.unit()) - r.distance;
      EXPECT_LE(better, 1e-12) << "a direction separates better #" << k;
      worst_cert = std::max(worst_cert, better);
    }
    EXPECT_NEAR(signedDistance(b, a).distance, r.distance, 1e-15) << "swapped #" << k;
    if (r.distance > 1e-6) {
      ++compared;
      const testsupport::FclDistance f = testsupport::fclDistance(a, b, false, 1e-12);
      worst_fcl = std::max(worst_fcl, std::abs(f.distance - r.distance));
      EXPECT_NEAR(f.distance, r.distance, 1e-6) << "FCL distance #" << k;
      if (std::abs(pointSdf(a, f.point_a)) < 1e-12 && std::abs(pointSdf(b, f.point_b)) < 1e-12) {
        worst_upper = std::max(worst_upper, r.distance - (f.point_b - f.point_a).norm());
        EXPECT_LE(r.distance, (f.point_b - f.point_a).norm() + 1e-11) << "FCL pair closer #" << k;
      }
    }
    // moved to touch: B along −distance·normal (still on the exact path: the cores stay apart)
    const Shape bt = translated(b, -r.distance * r.normal);
    const DistanceResult rt = signedDistance(a, bt);
    ++touching;
    worst_touch = std::max(worst_touch, std::abs(rt.distance));
    EXPECT_NEAR(rt.distance, 0.0, 1e-12) << "touching #" << k;
    worst_cert = std::max(worst_cert, expectConsistent(a, bt, rt, 1e-12, "touching", k));
  }
  EXPECT_EQ(pairs, kPairsPerCase);
  EXPECT_GT(penetrating, kPairsPerCase / 100);
  EXPECT_GT(compared, kPairsPerCase / 2);
  std::printf("[geometry] capsule-cylinder, core segment apart: %d pairs (%d capsules penetrating), "
              "%d touching | certificate worst %.1e | |ours-FCL| worst %.1e over %d | ours - FCL "
              "pair %.1e | touch %.1e\n",
              pairs, penetrating, touching, worst_cert, worst_fcl, compared, worst_upper, worst_touch);
}

}  // namespace
}  // namespace impnav::geometry

namespace impnav::geometry {
namespace {

// Box–cylinder and cylinder–cylinder where closedFormDistance answers (distance.cpp:
// boxCylinderApart, cylinderCylinderApart): apart, with the contact on a box face, a cap's face
// or a cylinder's side — each a lower bound (a face plane, the capsule around the cylinder) met
// by a point of the shapes. On random pairs until 10,000 of them are on that path (the rest,
// penetrating or rim-against-rim or box-edge-against-rim, run GJK/EPA and are covered by
// DistancePair above): the certificate at 1e-12 m (witnesses on the surfaces, difference =
// distance·normal, gap(normal) = distance, no random direction better); the same as
// signedDistance, and the mirror pair; FCL's distance (GJK at 1e-12) within 1e-6 m and FCL's
// witness pair never closer (+1e-11); FCL's collide says apart; moved to touch, the distance is
// 0 to 1e-12 m (whichever path answers it).
void exactCylinderPairs(ShapeKind ka, ShapeKind kb, int seed, const char* name) {
  ShapeSampler rnd(impnav::testsupport::testSeed() + seed);
  int pairs = 0, tried = 0, apart = 0, compared = 0, touch_exact = 0;
  double worst_cert = 0.0, worst_fcl = 0.0, worst_upper = -1.0, worst_touch = 0.0;
  for (int k = 0; pairs < kPairsPerCase && k < 20 * kPairsPerCase; ++k) {
    const Shape a = rnd.shape(ka);
    const Shape b = rnd.shape(kb);
    ++tried;
    DistanceResult r;
    const bool exact = closedFormDistance(a, b, r);
    const DistanceResult g = signedDistance(a, b);
    apart += g.distance > 0.0;
    if (!exact) continue;
    ++pairs;
    EXPECT_GE(r.distance, 0.0) << name << " only apart #" << k;
    EXPECT_EQ(r.distance, g.distance) << name << " signedDistance takes it #" << k;
    EXPECT_EQ(r.point_a, g.point_a) << name << " #" << k;
    worst_cert = std::max(worst_cert, expectConsistent(a, b, r, 1e-12, name, k));
    for (int q = 0; q < 8; ++q) {
      const double better = gap(a, b, rnd.unit()) - r.distance;
      EXPECT_LE(better, 1e-12) << name << " a direction separates better #" << k;
      worst_cert = std::max(worst_cert, better);
    }
    DistanceResult m;
    EXPECT_TRUE(closedFormDistance(b, a, m)) << name << " mirror #" << k;
    // (cylinder–cylinder swapped tries the lower bounds in another order: rounding may differ)
    EXPECT_NEAR(m.distance, r.distance, 1e-15) << name << " mirror #" << k;
    if (r.distance > 1e-6) {
      ++compared;
      EXPECT_FALSE(testsupport::fclCollide(a, b)) << name << " FCL sign #" << k;
      const testsupport::FclDistance f = testsupport::fclDistance(a, b, false, 1e-12);
      worst_fcl = std::max(worst_fcl, std::abs(f.distance - r.distance));
      EXPECT_NEAR(f.distance, r.distance, 1e-6) << name << " FCL distance #" << k;
      if (std::abs(pointSdf(a, f.point_a)) < 1e-12 && std::abs(pointSdf(b, f.point_b)) < 1e-12) {
        worst_upper = std::max(worst_upper, r.distance - (f.point_b - f.point_a).norm());
        EXPECT_LE(r.distance, (f.point_b - f.point_a).norm() + 1e-11) << name << " FCL pair #" << k;
      }
    }
    // moved to touch: the closed form where it still applies (a gap of +-1e-17 may send the
    // pair to GJK/EPA, whose tolerance at contact is kCurvedTolerance)
    const Shape bt = translated(b, -r.distance * r.normal);
    DistanceResult rt;
    if (closedFormDistance(a, bt, rt)) {
      ++touch_exact;
      worst_touch = std::max(worst_touch, std::abs(rt.distance));
      EXPECT_NEAR(rt.distance, 0.0, 1e-12) << name << " touching #" << k;
    } else {
      EXPECT_NEAR(signedDistance(a, bt).distance, 0.0, kCurvedTolerance) << name << " touching #" << k;
    }
  }
  EXPECT_GT(touch_exact, kPairsPerCase / 4) << name;
  EXPECT_EQ(pairs, kPairsPerCase) << name;
  EXPECT_GT(compared, kPairsPerCase / 2) << name;
  std::printf("[geometry] %s, closed form: %d pairs of %d tried (%d apart: %.0f %% of them exact) "
              "| certificate worst %.1e | |ours-FCL| worst %.1e over %d | ours - FCL pair %.1e | "
              "touch %.1e (%d on the closed form)\n",
              name, pairs, tried, apart, 100.0 * pairs / std::max(apart, 1), worst_cert, worst_fcl,
              compared, worst_upper, worst_touch, touch_exact);
}

TEST(BoxCylinder, ExactWhereAFaceOrTheSideIsInContact) {
  exactCylinderPairs(ShapeKind::box, ShapeKind::cylinder, 5151, "box-cylinder");
}

TEST(CylinderCylinder, ExactWhereACapOrASideIsInContact) {
  exactCylinderPairs(ShapeKind::cylinder, ShapeKind::cylinder, 6161, "cylinder-cylinder");
}

}  // namespace
}  // namespace impnav::geometry
