// GJK (distance of separated cores) and EPA (penetration of overlapping cores) on the Minkowski
// difference A − B, with fixed-capacity arrays: nothing is allocated.
//
// GJK: Gilbert, Johnson, Keerthi 1988, with the closest-point-on-simplex routines of Ericson,
// "Real-Time Collision Detection" (2005) §5.1 (Voronoi-region tests; a degenerate tetrahedron
// falls back to its faces). It stops when the upper bound |v| and the lower bound v·w/|v| on the
// distance agree to kGapAbs + kGapRel·|v|, when the new support point is already in the simplex or
// when |v| stops decreasing. EPA: van den Bergen 2001, growing a polytope inside A − B from the
// GJK simplex until the support point along the nearest face's normal lies on that face.
#include "distance_convex.hpp"

#include <algorithm>
#include <cmath>

namespace impnav::geometry::detail {

Core coreOf(const Shape& s) {
  Core k;
  switch (kindOf(s)) {
    case ShapeKind::sphere: {
      const auto& v = std::get<Sphere>(s);
      k.kind = Core::Kind::point;
      k.c = v.center;
      k.margin = v.radius;
      break;
    }
    case ShapeKind::capsule: {
      const auto& v = std::get<Capsule>(s);
      k.kind = Core::Kind::segment;
      k.c = v.a;
      k.d = v.b;
      k.margin = v.radius;
      break;
    }
    case ShapeKind::box: {
      const auto& v = std::get<Box>(s);
      k.kind = Core::Kind::box;
      k.c = v.center;
      k.rot = v.rotation;
      k.half = 0.5 * v.size;
      break;
    }
    case ShapeKind::cylinder: {
      const auto& v = std::get<Cylinder>(s);
      k.kind = Core::Kind::cylinder;
      k.c = v.center;
      k.d = v.axis;
      k.half = Vec3(v.radius, 0.5 * v.height, 0.0);
      break;
    }
    case ShapeKind::halfspace: break;  // never called with one (distance.cpp handles them)
  }
  return k;
}

Vec3 support(const Core& k, const Vec3& dir) {
  switch (k.kind) {
    case Core::Kind::point: return k.c;
    case Core::Kind::segment: return dir.dot(k.d - k.c) > 0.0 ? k.d : k.c;
    case Core::Kind::box: {
      const Vec3 local = k.rot.transpose() * dir;
      Vec3 corner;
      for (int i = 0; i < 3; ++i) corner[i] = local[i] >= 0.0 ? k.half[i] : -k.half[i];
      return k.c + k.rot * corner;
    }
    case Core::Kind::cylinder: {
      const double axial = dir.dot(k.d);
      Vec3 p = k.c + (axial >= 0.0 ? k.half[1] : -k.half[1]) * k.d;
      // The part of dir across the axis, projected twice: when dir is nearly along the axis
      // one projection leaves a rounding residue along it that would tip p off the cap.
      Vec3 perp = dir - axial * k.d;
      perp -= perp.dot(k.d) * k.d;
      const double pn = perp.norm();
      if (pn > 1e-12 * dir.norm()) p += (k.half[0] / pn) * perp;  // else the cap's centre
      return p;
    }
  }
  return k.c;
}

Vec3 centerOf(const Core& k) {
  return k.kind == Core::Kind::segment ? Vec3(0.5 * (k.c + k.d)) : k.c;
}

namespace {

constexpr int kMaxGjkIterations = 128;
constexpr double kGapAbs = 1e-14;   // [m]
constexpr double kGapRel = 1e-13;   // [-]
constexpr double kTouch = 1e-14;    // |v| below this: the cores touch or overlap [m]

struct Vertex {
  Vec3 w = Vec3::Zero();  // a − b
  Vec3 a = Vec3::Zero();  // support point of A
  Vec3 b = Vec3::Zero();  // support point of B
};

Vertex supportVertex(const Core& A, const Core& B, const Vec3& dir) {
  Vertex v;
  v.a = support(A, dir);
  v.b = support(B, -dir);
  v.w = v.a - v.b;
  return v;
}

struct Simplex {
  Vertex v[4];
  double lam[4] = {0, 0, 0, 0};
  int n = 0;
};

// Keeps the listed vertices of s (in order) with the given weights.
void keep(Simplex& s, std::initializer_list<int> idx, std::initializer_list<double> lam) {
  Vertex tmp[4];
  double l[4];
  int m = 0;
  auto li = lam.begin();
  for (int i : idx) {
    tmp[m] = s.v[i];
    l[m] = *li++;
    ++m;
  }
  for (int i = 0; i < m; ++i) {
    s.v[i] = tmp[i];
    s.lam[i] = l[i];
  }
  s.n = m;
}

Vec3 combination(const Simplex& s) {
  Vec3 v = Vec3::Zero();
  for (int i = 0; i < s.n; ++i) v += s.lam[i] * s.v[i].w;
  return v;
}

void solveSegment(Simplex& s) {
  const Vec3& A = s.v[0].w;
  const Vec3 ab = s.v[1].w - A;
  const double den = ab.squaredNorm();
  const double t = den > 0.0 ? -A.dot(ab) / den : 0.0;
  if (t <= 0.0) keep(s, {0}, {1.0});
  else if (t >= 1.0) keep(s, {1}, {1.0});
  else keep(s, {0, 1}, {1.0 - t, t});
}

// Closest point of triangle (v[i], v[j], v[k]) to the origin: the interior projection if its
// barycentric weights are all >= 0, else the best of the three edges. Comparing candidates by
// their norm (rather than trusting one Voronoi-region test) keeps thin triangles — rim points of
// a cylinder's cap — from returning a point that is not the closest.
void solveTriangle(Simplex& s, int i, int j, int k) {
  const Vec3& A = s.v[i].w;
  const Vec3 ab = s.v[j].w - A, ac = s.v[k].w - A;
  const double d00 = ab.dot(ab), d01 = ab.dot(ac), d11 = ac.dot(ac);
  const double d20 = -A.dot(ab), d21 = -A.dot(ac);
  const double den = d00 * d11 - d01 * d01;
  if (den > 1e-20 * d00 * d11) {
    const double v = (d11 * d20 - d01 * d21) / den;
    const double w = (d00 * d21 - d01 * d20) / den;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) return keep(s, {i, j, k}, {1.0 - v - w, v, w});
  }
  Simplex best;
  double best_d = std::numeric_limits<double>::infinity();
  const int e[3][2] = {{i, j}, {i, k}, {j, k}};
  for (const auto& ed : e) {
    Simplex t;
    t.v[0] = s.v[ed[0]];
    t.v[1] = s.v[ed[1]];
    t.n = 2;
    solveSegment(t);
    const double d = combination(t).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = t;
    }
  }
  s = best;
}

// Returns true if the origin is strictly inside the tetrahedron; else reduces s to the closest
// point of its boundary (the best of its four faces).
bool solveTetrahedron(Simplex& s) {
  static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
  bool inside = true;
  for (const auto& f : kFaces) {
    const Vec3& A = s.v[f[0]].w;
    const Vec3 n = (s.v[f[1]].w - A).cross(s.v[f[2]].w - A);
    const double so = -n.dot(A);
    const double sd = n.dot(s.v[f[3]].w - A);
    inside = inside && so * sd > 0.0;
  }
  if (inside) return true;
  Simplex best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const auto& f : kFaces) {
    Simplex t;
    t.v[0] = s.v[f[0]];
    t.v[1] = s.v[f[1]];
    t.v[2] = s.v[f[2]];
    t.n = 3;
    solveTriangle(t, 0, 1, 2);
    const double d = combination(t).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = t;
    }
  }
  s = best;
  return false;
}

// Closest point of the simplex to the origin; reduces s to its support. true: origin enclosed.
bool solve(Simplex& s, Vec3& v) {
  switch (s.n) {
    case 1: s.lam[0] = 1.0; break;
    case 2: solveSegment(s); break;
    case 3: solveTriangle(s, 0, 1, 2); break;
    case 4:
      if (solveTetrahedron(s)) return true;
      break;
    default: break;
  }
  v = combination(s);
  return false;
}

DistanceResult fromSimplex(const Simplex& s) {
  DistanceResult r;
  r.point_a = Vec3::Zero();
  r.point_b = Vec3::Zero();
  for (int i = 0; i < s.n; ++i) {
    r.point_a += s.lam[i] * s.v[i].a;
    r.point_b += s.lam[i] * s.v[i].b;
  }
  return r;
}

// ---- EPA ----------------------------------------------------------------------------------

constexpr int kMaxVerts = 128;
constexpr int kMaxFaces = 1024;
constexpr int kMaxHorizon = 128;
constexpr double kEpaAbs = 1e-13;  // [m]
constexpr double kEpaRel = 1e-10;  // [-]

// A triangle of the polytope; edge e runs from v[e] to v[(e + 1) % 3], and adj[e] is the face
// across it, in which that edge is number adj_edge[e].
struct Face {
  int v[3];
  int adj[3];
  int adj_edge[3];
  Vec3 n;       // unit outward normal
  double dist;  // n · w of its vertices: distance of the face's plane from the origin
  bool alive;
};

struct Polytope {
  Vertex v[kMaxVerts];
  Face f[kMaxFaces];
  int nv = 0, nf = 0;

  int addFace(int i, int j, int k) {
    Face& g = f[nf];
    g.v[0] = i;
    g.v[1] = j;
    g.v[2] = k;
    g.adj[0] = g.adj[1] = g.adj[2] = -1;
    g.adj_edge[0] = g.adj_edge[1] = g.adj_edge[2] = -1;
    g.alive = true;
    const Vec3 n = (v[j].w - v[i].w).cross(v[k].w - v[i].w);
    const double nn = n.norm();
    if (nn > 0.0) {
      g.n = n / nn;
      g.dist = g.n.dot(v[i].w);
    } else {  // a sliver: never the nearest (its neighbours cover it)
      g.n = Vec3::Zero();
      g.dist = std::numeric_limits<double>::infinity();
    }
    return nf++;
  }
};

void link(Polytope& p, int f, int e, int g, int eg) {
  p.f[f].adj[e] = g;
  p.f[f].adj_edge[e] = eg;
  p.f[g].adj[eg] = f;
  p.f[g].adj_edge[eg] = e;
}

// Barycentric weights of p's projection in triangle (a, b, c).
void barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, double& u, double& v,
                 double& w) {
  const Vec3 v0 = b - a, v1 = c - a, v2 = p - a;
  const double d00 = v0.dot(v0), d01 = v0.dot(v1), d11 = v1.dot(v1);
  const double d20 = v2.dot(v0), d21 = v2.dot(v1);
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0.0)) {
    u = 1.0;
    v = w = 0.0;
    return;
  }
  v = (d11 * d20 - d01 * d21) / den;
  w = (d00 * d21 - d01 * d20) / den;
  u = 1.0 - v - w;
}

// The farthest support point from the affine hull of the first s.n vertices, over a few
// directions; false if none is farther than tol (the Minkowski difference is flat there).
bool grow(const Core& A, const Core& B, Simplex& s, double tol) {
  Vec3 dirs[6];
  int nd = 0;
  if (s.n == 1) {
    for (int i = 0; i < 3; ++i) {
      dirs[nd++] = Vec3::Unit(i);
      dirs[nd++] = -Vec3::Unit(i);
    }
  } else if (s.n == 2) {
    const Vec3 d = s.v[1].w - s.v[0].w;
    int m = 0;  // least aligned axis
    for (int i = 1; i < 3; ++i)
      if (std::abs(d[i]) < std::abs(d[m])) m = i;
    const Vec3 e1 = d.cross(Vec3::Unit(m)).normalized();
    const Vec3 e2 = d.cross(e1).normalized();
    dirs[nd++] = e1;
    dirs[nd++] = -e1;
    dirs[nd++] = e2;
    dirs[nd++] = -e2;
  } else {
    const Vec3 n = (s.v[1].w - s.v[0].w).cross(s.v[2].w - s.v[0].w).normalized();
    dirs[nd++] = n;
    dirs[nd++] = -n;
  }
  double best = -1.0;
  Vertex bv;
  for (int q = 0; q < nd; ++q) {
    const Vertex w = supportVertex(A, B, dirs[q]);
    double dist;
    if (s.n == 1) {
      dist = (w.w - s.v[0].w).norm();
    } else if (s.n == 2) {
      const Vec3 d = (s.v[1].w - s.v[0].w).normalized();
      const Vec3 r = w.w - s.v[0].w;
      dist = (r - r.dot(d) * d).norm();
    } else {
      dist = std::abs(dirs[0].dot(w.w - s.v[0].w));
    }
    if (dist > best) {
      best = dist;
      bv = w;
    }
  }
  if (!(best > tol)) return false;
  s.v[s.n++] = bv;
  return true;
}

// The penetration answer of a face: the origin's projection on it, its weights on the vertices'
// support points.
DistanceResult faceResult(const Polytope& p, const Face& face) {
  double u, v, wgt;
  barycentric(face.n * face.dist, p.v[face.v[0]].w, p.v[face.v[1]].w, p.v[face.v[2]].w, u, v, wgt);
  DistanceResult r;
  r.point_a = u * p.v[face.v[0]].a + v * p.v[face.v[1]].a + wgt * p.v[face.v[2]].a;
  r.point_b = u * p.v[face.v[0]].b + v * p.v[face.v[1]].b + wgt * p.v[face.v[2]].b;
  r.distance = -std::max(0.0, face.dist);
  r.normal = face.n;
  return r;
}

DistanceResult epa(const Core& A, const Core& B, Simplex s) {
  // Size of the problem, for the flatness tolerances.
  const double scale =
      std::max({1e-3, (support(A, Vec3::UnitX()) - support(A, -Vec3::UnitX())).norm(),
                (support(B, Vec3::UnitX()) - support(B, -Vec3::UnitX())).norm()});
  const double flat = 1e-12 * scale;
  while (s.n < 4) {
    if (!grow(A, B, s, flat)) {
      // The Minkowski difference has no volume around the origin: touching, depth 0.
      DistanceResult r = fromSimplex(s);
      r.point_b = r.point_a;
      r.distance = 0.0;
      const Vec3 d = centerOf(B) - centerOf(A);
      r.normal = d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3(Vec3::UnitX());
      return r;
    }
  }
  Polytope p;
  for (int i = 0; i < 4; ++i) p.v[i] = s.v[i];
  p.nv = 4;
  // Orient the tetrahedron so that (0, 1, 2) faces away from vertex 3.
  if ((p.v[1].w - p.v[0].w).cross(p.v[2].w - p.v[0].w).dot(p.v[3].w - p.v[0].w) > 0.0)
    std::swap(p.v[1], p.v[2]);
  p.addFace(0, 1, 2);  // f0
  p.addFace(0, 3, 1);  // f1
  p.addFace(1, 3, 2);  // f2
  p.addFace(2, 3, 0);  // f3
  link(p, 0, 0, 1, 2);  // 0-1
  link(p, 0, 1, 2, 2);  // 1-2
  link(p, 0, 2, 3, 2);  // 2-0
  link(p, 1, 0, 3, 1);  // 0-3
  link(p, 1, 1, 2, 0);  // 3-1
  link(p, 2, 1, 3, 0);  // 3-2
  int best = 0;
  int stack_f[kMaxFaces], stack_e[kMaxFaces];
  int horizon_f[kMaxHorizon], horizon_e[kMaxHorizon];
  // The nearest face with the smallest gap between its plane and the support point along its
  // normal (the depth lies between the two): the answer if the loop has to stop early.
  DistanceResult certified;
  double certified_gap = std::numeric_limits<double>::infinity();
  bool early = false;
  for (;;) {
    best = -1;
    for (int q = 0; q < p.nf; ++q)
      if (p.f[q].alive && (best < 0 || p.f[q].dist < p.f[best].dist)) best = q;
    const Face& face = p.f[best];
    const Vertex w = supportVertex(A, B, face.n);
    const double dw = face.n.dot(w.w);
    if (dw - face.dist <= kEpaAbs + kEpaRel * std::abs(face.dist)) break;
    if (face.dist >= 0.0 && dw - face.dist < certified_gap) {
      certified_gap = dw - face.dist;
      certified = faceResult(p, face);
    }
    bool duplicate = p.nv == kMaxVerts;
    for (int q = 0; q < p.nv && !duplicate; ++q)
      duplicate = (p.v[q].w - w.w).squaredNorm() <= flat * flat;
    if (duplicate) {  // converged as far as rounding allows, or out of room
      early = true;
      break;
    }
    // The faces visible from w, by a depth-first walk from the nearest face; the faces where the
    // walk stops are the horizon, in order around it.
    const double visible_tol = 1e-14 * scale;
    auto visible = [&](int q) {
      return p.f[q].n.dot(w.w - p.v[p.f[q].v[0]].w) > visible_tol;
    };
    int top = 0, nh = 0;
    bool broken = false;
    p.f[best].alive = false;
    for (int e = 2; e >= 0; --e) {
      stack_f[top] = p.f[best].adj[e];
      stack_e[top++] = p.f[best].adj_edge[e];
    }
    while (top > 0 && !broken) {
      const int g = stack_f[--top], eg = stack_e[top];
      if (!p.f[g].alive) continue;
      if (!visible(g)) {
        if (nh == kMaxHorizon) {
          broken = true;
          break;
        }
        horizon_f[nh] = g;
        horizon_e[nh++] = eg;
        continue;
      }
      p.f[g].alive = false;
      if (top + 2 > kMaxFaces) {
        broken = true;
        break;
      }
      for (int k = 2; k >= 1; --k) {
        const int e = (eg + k) % 3;
        stack_f[top] = p.f[g].adj[e];
        stack_e[top++] = p.f[g].adj_edge[e];
      }
    }
    // The horizon must be one closed loop: edge h ends where edge h + 1 starts.
    for (int h = 0; h < nh && !broken; ++h) {
      const Face& g = p.f[horizon_f[h]];
      const Face& n2 = p.f[horizon_f[(h + 1) % nh]];
      const int end = g.v[horizon_e[h]];                       // new face's edge a -> b, b = this
      const int start = n2.v[(horizon_e[(h + 1) % nh] + 1) % 3];  // next new face's a
      broken = end != start;
    }
    if (broken || nh < 3 || p.nf + nh > kMaxFaces) {
      // The polytope went numerically inconsistent or full.
      p.f[best].alive = true;
      early = true;
      break;
    }
    const int m = p.nv++;
    p.v[m] = w;
    const int first = p.nf;
    for (int h = 0; h < nh; ++h) {
      const Face& g = p.f[horizon_f[h]];
      const int eg = horizon_e[h];
      const int a = g.v[(eg + 1) % 3], b = g.v[eg];
      const int nfi = p.addFace(a, b, m);
      link(p, nfi, 0, horizon_f[h], eg);
      if (h > 0) link(p, nfi, 2, nfi - 1, 1);
    }
    link(p, first, 2, p.nf - 1, 1);
  }
  if (early && std::isfinite(certified_gap)) return certified;
  return faceResult(p, p.f[best]);
}

}  // namespace

DistanceResult coreDistance(const Core& A, const Core& B) {
  Simplex s;
  Vec3 dir = centerOf(A) - centerOf(B);  // a point of A − B
  if (!(dir.squaredNorm() > 0.0)) dir = Vec3::UnitX();
  s.v[0] = supportVertex(A, B, -dir);
  s.lam[0] = 1.0;
  s.n = 1;
  Vec3 v = s.v[0].w;
  bool intersect = false;
  // The best lower bound on the distance so far: v·w / |v| (a separating plane at that distance).
  double lower = -std::numeric_limits<double>::infinity();
  Vec3 lower_normal = Vec3::UnitX();  // the direction of that plane, A toward B
  for (int iter = 0; iter < kMaxGjkIterations; ++iter) {
    const double vv = v.squaredNorm();
    if (vv <= kTouch * kTouch) {
      intersect = true;
      break;
    }
    const Vertex w = supportVertex(A, B, -v);
    const double vn = std::sqrt(vv);
    if (v.dot(w.w) / vn > lower) {
      lower = v.dot(w.w) / vn;
      lower_normal = -v / vn;
    }
    if (vn - lower <= kGapAbs + kGapRel * vn) break;
    bool duplicate = false;
    for (int i = 0; i < s.n; ++i) duplicate = duplicate || (w.w - s.v[i].w).squaredNorm() <= 1e-30;
    if (duplicate) break;
    Simplex next = s;
    next.v[next.n++] = w;
    Vec3 nv;
    if (solve(next, nv)) {
      // A flat tetrahedron (two caps face to face) can look as if it held the origin; it cannot
      // if a separating plane is known.
      if (lower > kTouch) break;
      s = next;
      intersect = true;
      break;
    }
    if (!(nv.squaredNorm() < vv)) break;  // no progress: numerically converged
    s = next;
    v = nv;
  }
  if (intersect) return epa(A, B, s);
  DistanceResult r = fromSimplex(s);
  const Vec3 d = r.point_b - r.point_a;
  r.distance = d.norm();
  // Nearly touching, the witnesses' difference is rounding noise: the normal is then the
  // direction of the best separating plane.
  r.normal = r.distance > 1e-9 ? Vec3(d / r.distance) : lower_normal;
  return r;
}

}  // namespace impnav::geometry::detail
