// Obstacles other than spheres in the path pictures (arms from files: boxes, capsules, cylinders,
// planes; any of them moving): their outlines as polylines, in the 3-D view and the projections,
// at the run's start and (moving ones) at its end (plot_parts.hpp).
#include <numeric>

#include "plot_parts.hpp"

namespace impnav::plot {

namespace {

constexpr int kRingPoints = 48;

using Poly = std::vector<Vec3>;

// Two unit vectors perpendicular to the unit vector a and to each other.
void perpendiculars(const Vec3& a, Vec3& u, Vec3& v) {
  int least = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(a[i]) < std::abs(a[least])) least = i;
  u = a.cross(Vec3::Unit(least)).normalized();
  v = a.cross(u);
}

// The circle of radius r about c in the plane of the unit vectors u, v (closed).
Poly ring(const Vec3& c, const Vec3& u, const Vec3& v, double r) {
  Poly p;
  for (int k = 0; k <= kRingPoints; ++k) {
    const double a = 2.0 * kPi * k / kRingPoints;
    p.push_back(c + r * (std::cos(a) * u + std::sin(a) * v));
  }
  return p;
}

// Half a circle about c from +u over +w to −u (a capsule's cap).
Poly arc(const Vec3& c, const Vec3& u, const Vec3& w, double r) {
  Poly p;
  for (int k = 0; k <= kRingPoints / 2; ++k) {
    const double a = kPi * k / (kRingPoints / 2);
    p.push_back(c + r * (std::cos(a) * u + std::sin(a) * w));
  }
  return p;
}

std::array<Vec3, 8> boxCorners(const geometry::Box& b) {
  std::array<Vec3, 8> c;
  for (int k = 0; k < 8; ++k) {
    const Vec3 s((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 0.5 : -0.5);
    c[static_cast<std::size_t>(k)] = b.center + b.rotation * s.cwiseProduct(b.size);
  }
  return c;
}

// The 12 edges of a box with these corners (corner k's bits: +x, +y, +z).
std::vector<Poly> boxEdges(const std::array<Vec3, 8>& c) {
  std::vector<Poly> edges;
  for (int k = 0; k < 8; ++k)
    for (int bit : {1, 2, 4})
      if (!(k & bit)) edges.push_back({c[static_cast<std::size_t>(k)], c[static_cast<std::size_t>(k | bit)]});
  return edges;
}

// The plane n·(x − p) = 0 within the box `lo`..`hi`: a convex polygon (closed), or empty.
Poly planeInBox(const geometry::HalfSpace& h, const Vec3& lo, const Vec3& hi) {
  geometry::Box box;
  box.center = 0.5 * (lo + hi);
  box.size = hi - lo;
  const std::array<Vec3, 8> c = boxCorners(box);
  Poly pts;
  for (const Poly& e : boxEdges(c)) {
    const double d0 = h.normal.dot(e[0] - h.point), d1 = h.normal.dot(e[1] - h.point);
    if ((d0 < 0.0) == (d1 < 0.0) && d0 != 0.0 && d1 != 0.0) continue;
    const double s = d0 == d1 ? 0.0 : d0 / (d0 - d1);
    pts.push_back(e[0] + s * (e[1] - e[0]));
  }
  if (pts.size() < 3) return {};
  Vec3 u, v;
  perpendiculars(h.normal, u, v);
  const Vec3 mid = std::accumulate(pts.begin(), pts.end(), Vec3(Vec3::Zero())) / static_cast<double>(pts.size());
  std::sort(pts.begin(), pts.end(), [&](const Vec3& a, const Vec3& b) {
    return std::atan2((a - mid).dot(v), (a - mid).dot(u)) < std::atan2((b - mid).dot(v), (b - mid).dot(u));
  });
  pts.push_back(pts.front());
  return pts;
}

// The convex hull (closed) of points in the coordinates (a, b); the other coordinate is dropped.
Poly hull(Poly pts, int a, int b) {
  std::sort(pts.begin(), pts.end(), [&](const Vec3& p, const Vec3& q) {
    return p[a] < q[a] || (p[a] == q[a] && p[b] < q[b]);
  });
  auto cross = [&](const Vec3& o, const Vec3& p, const Vec3& q) {
    return (p[a] - o[a]) * (q[b] - o[b]) - (p[b] - o[b]) * (q[a] - o[a]);
  };
  Poly h(2 * pts.size() + 1);
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  h.resize(k);  // the last point is the first again: closed
  return h;
}

// The projected rim points of a disc (centre c, unit normal a, radius r).
void rimPoints(const Vec3& c, const Vec3& a, double r, Poly& out) {
  Vec3 u, v;
  perpendiculars(a, u, v);
  const Poly p = ring(c, u, v, r);
  out.insert(out.end(), p.begin(), p.end());
}

}  // namespace

std::vector<Poly> solidLines(const geometry::Shape& shape, const std::vector<int>& dims,
                             const Vec3& lo, const Vec3& hi) {
  const bool view = dims.size() == 3;
  const int a = dims[0], b = dims[1];
  const Vec3 ea = Vec3::Unit(a), eb = Vec3::Unit(b);
  std::vector<Poly> lines;
  if (const auto* s = std::get_if<geometry::Sphere>(&shape)) {
    if (view) {
      for (int k = 0; k < 3; ++k)
        lines.push_back(ring(s->center, Vec3::Unit(k), Vec3::Unit((k + 1) % 3), s->radius));
    } else {
      lines.push_back(ring(s->center, ea, eb, s->radius));
    }
  } else if (const auto* x = std::get_if<geometry::Box>(&shape)) {
    lines = boxEdges(boxCorners(*x));  // in a projection: the projected edges
  } else if (const auto* c = std::get_if<geometry::Capsule>(&shape)) {
    const Vec3 axis = (c->b - c->a).normalized();
    Vec3 u, v;
    perpendiculars(axis, u, v);
    if (view) {
      lines.push_back(ring(c->a, u, v, c->radius));
      lines.push_back(ring(c->b, u, v, c->radius));
      for (const Vec3& side : {u, v, Vec3(-u), Vec3(-v)})
        lines.push_back({c->a + c->radius * side, c->b + c->radius * side});
      for (const Vec3& w : {u, v}) {
        lines.push_back(arc(c->b, w, axis, c->radius));
        lines.push_back(arc(c->a, w, -axis, c->radius));
      }
    } else {  // the outline: the hull of the two end spheres' circles
      Poly pts = ring(c->a, ea, eb, c->radius);
      const Poly other = ring(c->b, ea, eb, c->radius);
      pts.insert(pts.end(), other.begin(), other.end());
      lines.push_back(hull(std::move(pts), a, b));
    }
  } else if (const auto* y = std::get_if<geometry::Cylinder>(&shape)) {
    const Vec3 top = y->center + 0.5 * y->height * y->axis;
    const Vec3 bottom = y->center - 0.5 * y->height * y->axis;
    if (view) {
      Vec3 u, v;
      perpendiculars(y->axis, u, v);
      lines.push_back(ring(top, u, v, y->radius));
      lines.push_back(ring(bottom, u, v, y->radius));
      for (const Vec3& side : {u, v, Vec3(-u), Vec3(-v)})
        lines.push_back({bottom + y->radius * side, top + y->radius * side});
    } else {  // the outline: the hull of the two end discs
      Poly pts;
      rimPoints(top, y->axis, y->radius, pts);
      rimPoints(bottom, y->axis, y->radius, pts);
      lines.push_back(hull(std::move(pts), a, b));
    }
  } else if (const auto* h = std::get_if<geometry::HalfSpace>(&shape)) {
    Poly p = planeInBox(*h, lo, hi);  // its trace within the picture's box
    if (!p.empty()) lines.push_back(view ? p : hull(std::move(p), a, b));
  }
  return lines;
}

void solidsBlock(Script& s, const std::string& name, const std::vector<SolidObstacle>& solids,
                 const std::vector<int>& dims, bool end, double t_end, const Vec3& lo,
                 const Vec3& hi) {
  s("${} << EOD", name);
  bool any = false;
  for (const SolidObstacle& o : solids) {
    if (end && !o.moving()) continue;      // the end: moving ones only
    if (!end && o.start_drawn) continue;     // a sphere at its start is drawn as the others
    const geometry::Shape shape = end ? geometry::shapeAt(o.shape, t_end) : o.shape.shape;
    for (const Poly& p : solidLines(shape, dims, lo, hi)) {
      for (const Vec3& x : p) s("{},{},{}", num(x[0]), num(x[1]), num(x[2]));
      s("");
      any = true;
    }
  }
  if (!any) s("NaN,NaN,NaN");  // nothing to draw (a plane outside the picture)
  s("EOD");
}

void addSolidRanges(const std::vector<SolidObstacle>& solids, double t_end, Range* ranges,
                    const int* dims, int count) {
  const Vec3 huge = Vec3::Constant(1e300);
  for (const SolidObstacle& o : solids) {
    if (std::holds_alternative<geometry::HalfSpace>(o.shape.shape)) continue;  // below
    for (double t : {0.0, o.moving() ? t_end : 0.0})
      for (const Poly& p : solidLines(geometry::shapeAt(o.shape, t), {0, 1, 2}, -huge, huge))
        for (const Vec3& x : p)
          for (int k = 0; k < count; ++k) ranges[k].add(x[dims[k]]);
  }
  // A plane is unbounded: the picture reaches its point nearest the middle of the rest (a floor
  // below the path is in the picture), at the start and at the end.
  if (count != 3) return;
  Vec3 mid;
  for (int k = 0; k < 3; ++k)
    mid[dims[k]] = ranges[k].empty() ? 0.0 : 0.5 * (ranges[k].lo + ranges[k].hi);
  for (const SolidObstacle& o : solids)
    for (double t : {0.0, o.moving() ? t_end : 0.0})
      if (const auto* h = std::get_if<geometry::HalfSpace>(&o.shape.shape)) {
        const Vec3 point = h->point + t * o.shape.velocity;
        const Vec3 foot = mid - h->normal.dot(mid - point) * h->normal;
        for (int k = 0; k < 3; ++k) ranges[k].add(foot[dims[k]]);
      }
}

}  // namespace impnav::plot
