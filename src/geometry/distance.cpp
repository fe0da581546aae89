// Signed distance of two shapes: the closed forms, and the dispatch to GJK/EPA
// (distance_convex.cpp) for the pairs without one.
//
// Closed forms (exact to rounding):
//   point/segment cores against each other (sphere–sphere, sphere–capsule, capsule–capsule);
//   a point core against a box or a cylinder (sphere–box, sphere–cylinder), inside included;
//   any shape against a half-space: its support point along −normal;
//   a capsule against a box when its core segment misses the box (the convex piecewise-quadratic
//   squared distance along the segment, minimized piece by piece);
//   a capsule against a cylinder when its core segment misses the cylinder (the convex signed
//   distance along the segment: side and cap minima in closed form, a rim minimum as the root of
//   its monotone slope, bracketed);
//   box–cylinder and cylinder–cylinder when apart with the contact on a box face, a cap's face or
//   a cylinder's side (a face plane's bound met by the other's support point, or the capsule
//   around a cylinder met on its side).
// Everything else (capsule–box and capsule–cylinder with the segment meeting the shape, box–box,
// box–cylinder and cylinder–cylinder penetrating or in a rim contact) runs GJK/EPA on the cores.
#include "impnav/geometry/distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "distance_convex.hpp"

namespace impnav::geometry {

using detail::Core;

void closestSegmentSegment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1,
                           double& s, double& t) {
  // Ericson, "Real-Time Collision Detection" §5.1.9.
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-300;
  if (a <= kEps && e <= kEps) {
    s = t = 0.0;
    return;
  }
  if (a <= kEps) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (e <= kEps) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2);
  const double den = a * e - b * b;  // >= 0
  s = den > 1e-14 * a * e ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

namespace {

// Any unit vector perpendicular to d (d != 0).
Vec3 perpendicular(const Vec3& d) {
  int m = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(d[i]) < std::abs(d[m])) m = i;
  return d.cross(Vec3::Unit(m)).normalized();
}

// Two closest core points pa, pb at distance |pb − pa|; radii ra, rb; fallback normal when the
// cores meet.
// Written into r in place, as addMargins: a result copied between functions costs more here
// than the arithmetic (its fields are read back wider than they were written).
void inflate(const Vec3& pa, const Vec3& pb, double ra, double rb, const Vec3& fallback,
             DistanceResult& r) {
  const Vec3 d = pb - pa;
  const double dn = d.norm();
  r.normal = dn > 0.0 ? Vec3(d / dn) : fallback;
  r.distance = dn - ra - rb;
  r.point_a = pa + ra * r.normal;
  r.point_b = pb - rb * r.normal;
}

// A core distance result (signed, witnesses on the cores) plus margins, in place.
void addMargins(DistanceResult& r, double ra, double rb) {
  r.distance -= ra + rb;
  r.point_a += ra * r.normal;
  r.point_b -= rb * r.normal;
}

// Point p (as A) against a box (as B).
DistanceResult pointBox(const Vec3& p, const Box& box) {
  const Vec3 h = 0.5 * box.size;
  const Vec3 q = box.rotation.transpose() * (p - box.center);
  const Vec3 clamped = q.cwiseMax(-h).cwiseMin(h);
  DistanceResult r;
  r.point_a = p;
  if (clamped != q) {  // outside
    const Vec3 d = box.rotation * (clamped - q);
    r.distance = d.norm();
    r.normal = d / r.distance;
    r.point_b = box.center + box.rotation * clamped;
    return r;
  }
  int axis = 0;
  double gap = h[0] - std::abs(q[0]);
  for (int i = 1; i < 3; ++i) {
    const double g = h[i] - std::abs(q[i]);
    if (g < gap) {
      gap = g;
      axis = i;
    }
  }
  const double sign = q[axis] >= 0.0 ? 1.0 : -1.0;
  Vec3 face = q;
  face[axis] = sign * h[axis];
  r.point_b = box.center + box.rotation * face;
  r.distance = -gap;
  // B must move toward −(outward face normal) to push the point out through that face.
  r.normal = -sign * box.rotation.col(axis);
  return r;
}

// A segment p0–p1 (as A) against a box (as B) when they are apart: in the box frame the squared
// distance of the point x(t) = q0 + t d to the box, f(t) = Σ_i max(|x_i(t)| − h_i, 0)², is a
// convex piecewise quadratic in t with its pieces split where some x_i(t) = ±h_i; each piece's
// minimum is closed-form, and the smallest over the pieces is the global one. Returns false if
// the segment meets the box (min f = 0: the caller's GJK/EPA measures the depth).
bool segmentBoxApart(const Vec3& p0, const Vec3& p1, const Box& box, DistanceResult& r) {
  const Vec3 h = 0.5 * box.size;
  const Vec3 q0 = box.rotation.transpose() * (p0 - box.center);
  const Vec3 d = box.rotation.transpose() * (p1 - p0);
  // Slab test first: a segment that meets the box (rounding at the faces included) goes to GJK.
  // The slab ends t = (±h_i − q0_i) / d_i are also the pieces' cuts.
  std::array<double, 8> cuts{};
  int n = 0;
  cuts[n++] = 0.0;
  double lo = 0.0, hi = 1.0;
  bool parallel_outside = false;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) {
      if (std::abs(q0[i]) > h[i]) {
        lo = 2.0;  // parallel to the slab and outside it
        parallel_outside = true;
        break;
      }
      continue;
    }
    const double tm = (-h[i] - q0[i]) / d[i], tp = (h[i] - q0[i]) / d[i];
    if (tm > 0.0 && tm < 1.0) cuts[n++] = tm;
    if (tp > 0.0 && tp < 1.0) cuts[n++] = tp;
    lo = std::max(lo, std::min(tm, tp));
    hi = std::min(hi, std::max(tm, tp));
  }
  if (lo <= hi + 1e-12) return false;
  if (parallel_outside) {  // the break above skipped the cuts of the later axes
    n = 1;
    for (int i = 0; i < 3; ++i) {
      if (d[i] == 0.0) continue;
      for (const double c : {-h[i], h[i]}) {
        const double t = (c - q0[i]) / d[i];
        if (t > 0.0 && t < 1.0) cuts[n++] = t;
      }
    }
  }
  cuts[n++] = 1.0;
  for (int i = 1; i < n; ++i)  // insertion sort of at most 8 values
    for (int j = i; j > 0 && cuts[j - 1] > cuts[j]; --j) std::swap(cuts[j - 1], cuts[j]);
  auto f = [&](double t) {
    const Vec3 x = q0 + t * d;
    return (x.cwiseAbs() - h).cwiseMax(0.0).squaredNorm();
  };
  // f is convex: walking the pieces in order of t, the first piece whose own minimizer lies
  // before its right end holds the global minimum (f does not decrease after it), so the walk
  // stops there; a flat piece (no active coordinate moves) has its minimum at its left end.
  double best_t = 1.0;
  for (int k = 0; k + 1 < n; ++k) {
    const double ta = cuts[k], tb = cuts[k + 1];
    if (!(tb > ta)) continue;
    const Vec3 xm = q0 + 0.5 * (ta + tb) * d;
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(xm[i]) <= h[i]) continue;
      const double c = xm[i] > 0.0 ? h[i] : -h[i];
      num -= d[i] * (q0[i] - c);
      den += d[i] * d[i];
    }
    const double t = den > 0.0 ? std::clamp(num / den, ta, tb) : ta;
    if (t < tb) {
      best_t = t;
      break;
    }
  }
  const double best = f(best_t);
  if (!(best > 0.0)) return false;
  const Vec3 x = q0 + best_t * d;
  const Vec3 clamped = x.cwiseMax(-h).cwiseMin(h);
  r.point_a = p0 + best_t * (p1 - p0);
  r.point_b = box.center + box.rotation * clamped;
  const Vec3 gap = r.point_b - r.point_a;
  r.distance = gap.norm();
  if (!(r.distance > 0.0)) return false;
  r.normal = gap / r.distance;
  return true;
}

// Point p (as A) against a cylinder (as B).
DistanceResult pointCylinder(const Vec3& p, const Cylinder& cyl) {
  const Vec3 rel = p - cyl.center;
  const double z = rel.dot(cyl.axis);
  const Vec3 rho = rel - z * cyl.axis;
  const double rn = rho.norm();
  const double hh = 0.5 * cyl.height;
  const Vec3 radial = rn > 0.0 ? Vec3(rho / rn) : perpendicular(cyl.axis);
  const double sz = z >= 0.0 ? 1.0 : -1.0;
  DistanceResult r;
  r.point_a = p;
  if (std::abs(z) <= hh && rn <= cyl.radius) {  // inside (or on the surface)
    const double side = cyl.radius - rn, cap = hh - std::abs(z);
    if (side < cap) {
      r.point_b = cyl.center + z * cyl.axis + cyl.radius * radial;
      r.distance = -side;
      r.normal = -radial;
    } else {
      r.point_b = p + cap * sz * cyl.axis;
      r.distance = -cap;
      r.normal = -sz * cyl.axis;
    }
    return r;
  }
  const double zc = std::clamp(z, -hh, hh);
  const double rc = std::min(rn, cyl.radius);
  r.point_b = cyl.center + zc * cyl.axis + rc * radial;
  const Vec3 d = r.point_b - p;
  r.distance = d.norm();
  r.normal = d / r.distance;
  return r;
}

// A segment p0–p1 (as A) against a cylinder (as B) when the segment misses the solid cylinder:
// fills r (segment point, cylinder point, gap > 0, normal) and returns true; false when the
// segment touches or enters it (then GJK/EPA answers). Exact to rounding.
//
// f(t) = sdf(p0 + t (p1 − p0)) is convex (the signed distance of a convex set is), and C¹ where
// positive, with f'(t) = −normal · (p1 − p0) (pointCylinder's normal points from the point toward
// the cylinder). Outside the cylinder f ≥ ρ − r (ρ: distance to the axis line; the infinite
// cylinder contains the finite one) and f ≥ |z| − h/2 (the slab between the caps does). So:
//   1. the minimizer t_s of ρ(t) over [0, 1] (segment against the axis line, a quadratic): if the
//      cylinder's closest point to p(t_s) is on the side, f(t_s) = ρ(t_s) − r = min ρ − r <= f:
//      the global minimum;
//   2. the minimizer t_c of |z(t)| (linear): if the closest point to p(t_c) is on a cap's face,
//      f(t_c) = |z(t_c)| − h/2 = min |z| − h/2 <= f: the global minimum;
//   3. else the minimum is on a rim (or the segment enters the cylinder): the root of the
//      monotone f' on [0, 1], bracketed (f'(lo) < 0 < f'(hi)) and found by regula falsi with the
//      Illinois modification, falling back to bisection when a step does not shrink the
//      bracket by half, to a bracket of 1e-15 (at most 200 steps: f' is continuous and
//      monotone, so the bracket always holds the root).
bool segmentCylinderApart(const Vec3& p0, const Vec3& p1, const Cylinder& cyl, DistanceResult& r) {
  const Vec3 u = p1 - p0;
  const Vec3 w0 = p0 - cyl.center;
  const double hh = 0.5 * cyl.height;
  auto at = [&](double t) { return pointCylinder(p0 + t * u, cyl); };
  auto accept = [&](double t, const DistanceResult& d) {
    if (!(d.distance > 0.0)) return false;
    r = d;
    r.point_a = p0 + t * u;
    return true;
  };
  // 1. the side: ρ(t)² = |w + t v|², w, v the parts of w0, u across the axis
  const Vec3 w = w0 - w0.dot(cyl.axis) * cyl.axis, v = u - u.dot(cyl.axis) * cyl.axis;
  const double vv = v.squaredNorm();
  const double zu = u.dot(cyl.axis), z0 = w0.dot(cyl.axis);
  {
    const double t = vv > 0.0 ? std::clamp(-w.dot(v) / vv, 0.0, 1.0)
                              : (zu != 0.0 ? std::clamp(-z0 / zu, 0.0, 1.0) : 0.0);
    const Vec3 x = w0 + t * u;
    const double z = x.dot(cyl.axis);
    if (std::abs(z) <= hh && (x - z * cyl.axis).norm() > cyl.radius) return accept(t, at(t));
  }
  // 2. the caps: z(t) = z0 + t zu
  {
    const double t = zu != 0.0 ? std::clamp(-z0 / zu, 0.0, 1.0) : 0.0;
    const Vec3 x = w0 + t * u;
    const double z = x.dot(cyl.axis);
    if (std::abs(z) > hh && (x - z * cyl.axis).norm() <= cyl.radius) return accept(t, at(t));
  }
  // 3. a rim: the root of f' (f' >= 0 at 0 or <= 0 at 1: an end point)
  auto slope = [&](const DistanceResult& d) { return -d.normal.dot(u); };
  const double ulen = u.norm();
  DistanceResult dl = at(0.0), dh = at(1.0);
  if (!(dl.distance > 0.0) || !(dh.distance > 0.0)) return false;
  double lo = 0.0, hi = 1.0, sl = slope(dl), sh = slope(dh);
  if (sl >= 0.0) return accept(0.0, dl);
  if (sh <= 0.0) return accept(1.0, dh);
  int side = 0;  // which end was kept last (Illinois)
  for (int k = 0; k < 200 && hi - lo > 1e-15; ++k) {
    double t = lo - sl * (hi - lo) / (sh - sl);
    const double width = hi - lo;
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    const DistanceResult d = at(t);
    if (!(d.distance > 0.0)) return false;  // the segment enters the cylinder
    const double st = slope(d);
    if (std::abs(st) <= 1e-13 * ulen) return accept(t, d);  // f(t) − min f <= 1e-13 m · |u|/m
    if (st < 0.0) {
      lo = t;
      sl = st;
      if (side == -1) sh *= 0.5;
      side = -1;
    } else {
      hi = t;
      sh = st;
      if (side == 1) sl *= 0.5;
      side = 1;
    }
    if (hi - lo > 0.5 * width) {  // slow: bisect once
      const double m = 0.5 * (lo + hi);
      const DistanceResult dm = at(m);
      if (!(dm.distance > 0.0)) return false;
      const double sm = slope(dm);
      if (sm == 0.0) return accept(m, dm);
      if (sm < 0.0) {
        lo = m;
        sl = sm;
      } else {
        hi = m;
        sh = sm;
      }
      side = 0;
    }
  }
  const double t = 0.5 * (lo + hi);
  return accept(t, at(t));
}

// The contact across a face plane of A with outward normal n: B's support point s at `gap`
// beyond it, A's point the foot of s on the plane.
void faceContact(const Vec3& s, double gap, const Vec3& n, DistanceResult& r) {
  r.distance = gap;
  r.point_b = s;
  r.point_a = s - gap * n;
  r.normal = n;
}

// A cylinder's cap planes (as A) against a convex core B: the cylinder lies in the slab
// {|axis · (x − c)| <= h/2}, so its distance to B is at least σ axis · (s − c) − h/2 for s = B's
// support point along −σ axis (σ = ±1), and equal to it when s projects onto the cap's disk (the
// cap's point below s is then a point of the cylinder at that distance). Fills r and returns
// true in that case only (B apart from the cap plane, s over the disk).
bool capFaceApart(const Cylinder& cyl, const Core& other, DistanceResult& r) {
  const double hh = 0.5 * cyl.height;
  for (const double sigma : {1.0, -1.0}) {
    const Vec3 n = sigma * cyl.axis;
    const Vec3 s = detail::support(other, -n) - other.margin * n;
    const Vec3 rel = s - cyl.center;
    const double z = rel.dot(n);
    const double gap = z - hh;
    if (!(gap > 0.0)) continue;
    if ((rel - z * n).squaredNorm() > cyl.radius * cyl.radius) return false;
    faceContact(s, gap, n, r);
    return true;
  }
  return false;
}

// A box's face planes (as A) against a convex core B, as capFaceApart for the box's six faces:
// the distance is at least the gap of B's support point beyond any face plane, and equal to it
// when that point projects onto the face (within the other two half sizes).
bool boxFaceApart(const Box& box, const Core& other, DistanceResult& r) {
  const Vec3 h = 0.5 * box.size;
  for (int i = 0; i < 3; ++i)
    for (const double sigma : {1.0, -1.0}) {
      const Vec3 n = sigma * box.rotation.col(i);
      const Vec3 s = detail::support(other, -n) - other.margin * n;
      const Vec3 q = box.rotation.transpose() * (s - box.center);
      const double gap = sigma * q[i] - h[i];
      if (!(gap > 0.0)) continue;
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      if (std::abs(q[j]) > h[j] || std::abs(q[k]) > h[k]) continue;
      faceContact(s, gap, n, r);
      return true;
    }
  return false;
}

// A cylinder's side (as A): the cylinder lies in the capsule of its axis segment and radius, so
// its distance to B is at least the capsule's, `core` (the axis segment (as A) against B, apart);
// when the capsule's closest point is on the side (core.normal across the axis) it is a point
// of the cylinder and the two are equal. Fills r (A = the cylinder) and returns true then.
bool sideApart(const Cylinder& cyl, const DistanceResult& core, DistanceResult& r) {
  if (!(core.distance > cyl.radius) || std::abs(core.normal.dot(cyl.axis)) > 1e-12) return false;
  r = core;
  addMargins(r, cyl.radius, 0.0);
  return true;
}

// Box (as A) against a cylinder (as B), apart, where the contact involves a box face, the
// cylinder's cap or its side (not a box edge or vertex against the rim): false otherwise.
bool boxCylinderApart(const Box& box, const Cylinder& cyl, DistanceResult& r) {
  DistanceResult t;
  if (capFaceApart(cyl, detail::coreOf(box), t)) {
    r = swapped(t);
    return true;
  }
  if (boxFaceApart(box, detail::coreOf(cyl), r)) return true;
  const Vec3 e = 0.5 * cyl.height * cyl.axis;
  DistanceResult core;
  if (segmentBoxApart(cyl.center - e, cyl.center + e, box, core) && sideApart(cyl, core, t)) {
    r = swapped(t);
    return true;
  }
  return false;
}

// Cylinder (as A) against a cylinder (as B), apart, where the contact involves a cap's face or a
// side (not rim against rim): false otherwise.
bool cylinderCylinderApart(const Cylinder& a, const Cylinder& b, DistanceResult& r) {
  DistanceResult t;
  if (capFaceApart(a, detail::coreOf(b), r)) return true;
  if (capFaceApart(b, detail::coreOf(a), t)) {
    r = swapped(t);
    return true;
  }
  const Vec3 ea = 0.5 * a.height * a.axis, eb = 0.5 * b.height * b.axis;
  DistanceResult core;
  if (segmentCylinderApart(a.center - ea, a.center + ea, b, core) && sideApart(a, core, r))
    return true;
  if (segmentCylinderApart(b.center - eb, b.center + eb, a, core) && sideApart(b, core, t)) {
    r = swapped(t);
    return true;
  }
  return false;
}

// Any non-half-space shape (as A) against a half-space (as B).
DistanceResult againstHalfSpace(const Core& k, const HalfSpace& h) {
  const Vec3 s = detail::support(k, -h.normal) - k.margin * h.normal;
  DistanceResult r;
  r.distance = h.normal.dot(s - h.point);
  r.point_a = s;
  r.point_b = s - r.distance * h.normal;
  r.normal = -h.normal;
  return r;
}

DistanceResult halfSpaces(const HalfSpace& a, const HalfSpace& b) {
  DistanceResult r;
  if (a.normal.dot(b.normal) > -1.0 + 1e-12) {
    r.distance = -std::numeric_limits<double>::infinity();
    r.normal = a.normal;
    r.point_a = a.point;
    r.point_b = b.point;
    return r;
  }
  // Opposite normals: A = {n·(x − pa) <= 0}, B = {n·(x − pb) >= 0} with n = a.normal.
  r.distance = a.normal.dot(b.point - a.point);
  r.normal = a.normal;
  r.point_a = a.point;
  r.point_b = a.point + r.distance * a.normal;
  return r;
}

// Pairs with A's kind <= B's kind (ShapeKind order), B not a half-space: the closed forms; false
// (r unspecified) where the pair needs GJK/EPA.
bool orderedClosedForm(const Shape& a, const Shape& b, DistanceResult& r) {
  const ShapeKind ka = kindOf(a), kb = kindOf(b);
  if (ka == ShapeKind::sphere) {
    const Sphere& s = std::get<Sphere>(a);
    switch (kb) {
      case ShapeKind::sphere: {
        const Sphere& t = std::get<Sphere>(b);
        inflate(s.center, t.center, s.radius, t.radius, Vec3::UnitX(), r);
        return true;
      }
      case ShapeKind::capsule: {
        const Capsule& c = std::get<Capsule>(b);
        const Vec3 ab = c.b - c.a;
        const double den = ab.squaredNorm();
        const double t = den > 0.0 ? std::clamp((s.center - c.a).dot(ab) / den, 0.0, 1.0) : 0.0;
        inflate(s.center, c.a + t * ab, s.radius, c.radius,
                den > 0.0 ? perpendicular(ab) : Vec3(Vec3::UnitX()), r);
        return true;
      }
      case ShapeKind::box:
        r = pointBox(s.center, std::get<Box>(b));
        addMargins(r, s.radius, 0.0);
        return true;
      case ShapeKind::cylinder:
        r = pointCylinder(s.center, std::get<Cylinder>(b));
        addMargins(r, s.radius, 0.0);
        return true;
      default: break;
    }
  }
  if (ka == ShapeKind::capsule && kb == ShapeKind::capsule) {
    const Capsule& c = std::get<Capsule>(a);
    const Capsule& e = std::get<Capsule>(b);
    double s, t;
    closestSegmentSegment(c.a, c.b, e.a, e.b, s, t);
    const Vec3 u = c.b - c.a, w = e.b - e.a;
    const Vec3 x = u.cross(w);
    const Vec3 fallback = x.norm() > 1e-12 * u.norm() * w.norm() ? Vec3(x.normalized())
                                                                 : perpendicular(u);
    inflate(c.a + s * u, e.a + t * w, c.radius, e.radius, fallback, r);
    return true;
  }
  if (ka == ShapeKind::capsule && kb == ShapeKind::box) {
    const Capsule& c = std::get<Capsule>(a);
    if (!segmentBoxApart(c.a, c.b, std::get<Box>(b), r)) return false;
    addMargins(r, c.radius, 0.0);
    return true;
  }
  if (ka == ShapeKind::capsule && kb == ShapeKind::cylinder) {
    const Capsule& c = std::get<Capsule>(a);
    if (!segmentCylinderApart(c.a, c.b, std::get<Cylinder>(b), r)) return false;
    addMargins(r, c.radius, 0.0);
    return true;
  }
  if (ka == ShapeKind::box && kb == ShapeKind::cylinder)
    return boxCylinderApart(std::get<Box>(a), std::get<Cylinder>(b), r);
  if (ka == ShapeKind::cylinder && kb == ShapeKind::cylinder)
    return cylinderCylinderApart(std::get<Cylinder>(a), std::get<Cylinder>(b), r);
  return false;  // box–box
}

DistanceResult ordered(const Shape& a, const Shape& b) {
  DistanceResult r;
  if (!orderedClosedForm(a, b, r)) {
    const Core ca = detail::coreOf(a), cb = detail::coreOf(b);
    r = detail::coreDistance(ca, cb);
    addMargins(r, ca.margin, cb.margin);
  }
  return r;
}

// The sort order for dispatch: sphere, capsule, box, cylinder (closed forms first).
int rank(ShapeKind k) {
  switch (k) {
    case ShapeKind::sphere: return 0;
    case ShapeKind::capsule: return 1;
    case ShapeKind::box: return 2;
    case ShapeKind::cylinder: return 3;
    case ShapeKind::halfspace: return 4;
  }
  return 5;
}

}  // namespace

DistanceResult signedDistance(const Shape& a, const Shape& b) {
  const ShapeKind ka = kindOf(a), kb = kindOf(b);
  if (ka == ShapeKind::halfspace && kb == ShapeKind::halfspace)
    return halfSpaces(std::get<HalfSpace>(a), std::get<HalfSpace>(b));
  if (kb == ShapeKind::halfspace) return againstHalfSpace(detail::coreOf(a), std::get<HalfSpace>(b));
  if (ka == ShapeKind::halfspace)
    return swapped(againstHalfSpace(detail::coreOf(b), std::get<HalfSpace>(a)));
  if (rank(ka) <= rank(kb)) return ordered(a, b);
  return swapped(ordered(b, a));
}

bool closedFormDistance(const Shape& a, const Shape& b, DistanceResult& r) {
  const ShapeKind ka = kindOf(a), kb = kindOf(b);
  if (ka == ShapeKind::halfspace || kb == ShapeKind::halfspace) {
    r = signedDistance(a, b);
    return true;
  }
  if (rank(ka) <= rank(kb)) return orderedClosedForm(a, b, r);
  if (!orderedClosedForm(b, a, r)) return false;
  r = swapped(r);
  return true;
}

}  // namespace impnav::geometry
