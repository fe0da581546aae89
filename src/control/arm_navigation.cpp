#include "impnav/control/arm_navigation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"

namespace impnav {
namespace {

// The closest link–obstacle contact within range R (self pairs left out), with obstacle `only`
// (−1: any). Returns its index into arm.contacts, or −1.
int closestContact(const ArmRepulsionData& arm, double range, int only) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < arm.contact_count; ++c) {
    const ArmContact& k = arm.contacts[c];
    if (k.self || !(k.distance < range)) continue;
    if (only >= 0 && k.other != only) continue;
    if (k.distance < best_d) {
      best_d = k.distance;
      best = static_cast<int>(c);
    }
  }
  return best;
}

// How far the shape reaches beyond the point p along the unit direction t: max over its points y
// of t · (y − p) [m] (its support function; from the distance to the half-space beyond a far
// plane across t).
}  // namespace

double extentAlong(const geometry::Shape& shape, const Vec3& p, const Vec3& t) {
  constexpr double kFar = 100.0;  // [m], beyond any workspace
  const geometry::HalfSpace beyond{p + kFar * t, -t};  // the solid {y : t · y >= t · p + kFar}
  return kFar - geometry::signedDistance(shape, beyond).distance;
}

namespace {

void endEpisode(ArmNavigationState& s, bool freed) {
  s.last_freed = freed;
  s.nav.mode = ControlMode::impedance;
  s.nav.slow_time = 0.0;
  s.last_obstacle = s.obstacle;
  s.last_axis = s.nav.axis;
  s.kind = ArmTrap::none;
  s.shape = -1;
}

}  // namespace

double extentAlong(std::span<const geometry::Shape> obstacles, std::span<const int> which,
                   const Vec3& p, const Vec3& t) {
  double e = -std::numeric_limits<double>::infinity();
  for (int k : which) e = std::max(e, extentAlong(obstacles[static_cast<std::size_t>(k)], p, t));
  return e;
}

Vec3 episodeAxis(std::span<const geometry::Shape> obstacles, std::span<const int> which,
                 const Vec3& p, const Vec3& outward, const Vec3& to_target) {
  // k = 0: the thesis' tangent (V2's part along the surface; navigationAxis' rule when V2 is
  // straight behind); then every 45° round the normal
  NavigationState<3> first;
  first.axis = navigationAxis<3>(outward, to_target);
  const Vec3 t0 = navigationDirection<3>(outward, first);
  const Vec3 t90 = outward.cross(t0).normalized();
  double best = std::numeric_limits<double>::infinity();
  Vec3 best_t = t0;
  for (int k = 0; k < 8; ++k) {
    const double a = k * (3.14159265358979323846 / 4.0);
    const Vec3 t = std::cos(a) * t0 + std::sin(a) * t90;
    const double e = extentAlong(obstacles, which, p, t);
    if (e < best - 1e-3) {  // shorter by more than a millimetre: ties keep the earlier k
      best = e;
      best_t = t;
    }
  }
  return best_t.cross(outward).normalized();  // N0 with V1 × N0 = t
}

bool bodySweepFree(const Chain& chain, std::span<const geometry::Shape> posed, int body,
                   std::span<const geometry::Shape> obstacles, const Vec3& d) {
  const double len = d.norm();
  for (std::size_t i = 0; i < posed.size() && i < chain.shapes.size(); ++i) {
    const ChainShape& cs = chain.shapes[i];
    if (cs.body != body) continue;
    const double thin = cs.kind == ChainShape::Kind::box ? 0.5 * cs.size.minCoeff() : cs.radius;
    const double step = std::max(1e-3, 0.5 * thin);
    const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 0; k <= n; ++k) {
      const geometry::Shape moved = geometry::translated(posed[i], (static_cast<double>(k) / n) * d);
      for (const geometry::Shape& o : obstacles)
        if (geometry::signedDistance(moved, o).distance <= 0.0) return false;
    }
  }
  return true;
}

const char* toString(ArmTrap kind) {
  switch (kind) {
    case ArmTrap::none: return "none";
    case ArmTrap::tool: return "tool";
    case ArmTrap::link: return "link";
  }
  return "?";
}

SurfacePoint surfacePoint(const geometry::Shape& obstacle, const Vec3& x) {
  const geometry::DistanceResult r = geometry::signedDistance(geometry::Sphere{x, 0.0}, obstacle);
  // normal: from x toward the obstacle, so the outward direction is its opposite
  return {r.distance, r.point_b, -r.normal};
}

bool segmentBlocked(const geometry::Shape& obstacle, const Vec3& a, const Vec3& b) {
  return geometry::signedDistance(geometry::Capsule{a, b, 0.0}, obstacle).distance <= 0.0;
}

int blockingObstacle(std::span<const geometry::Shape> obstacles, const Vec3& a, const Vec3& b) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    if (!segmentBlocked(obstacles[k], a, b)) continue;
    const double d = surfacePoint(obstacles[k], a).distance;
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

ArmNavigationState makeArmNavigationState(const Chain& chain, std::size_t max_obstacles) {
  ArmNavigationState s;
  s.cluster.assign(std::max<std::size_t>(max_obstacles, 1), -1);
  const int n = chain.dof;
  s.tau = ChainVec::Zero(n);
  s.g = ChainVec::Zero(n);
  s.Minv_g = ChainVec::Zero(n);
  s.J = ChainJacobian::Zero(3, n);
  s.body_distance.assign(static_cast<std::size_t>(n), 0.0);
  s.body_point.assign(static_cast<std::size_t>(n), Vec3::Zero());
  s.body_normal.assign(static_cast<std::size_t>(n), Vec3::UnitX());
  return s;
}

void armNavigationStep(const Chain& chain, const ArmNavigationParams& p, ArmNavigationState& s,
                       const ChainData& kin, const ArmRepulsionData& arm,
                       std::size_t obstacle_count, const ChainVec& qd, const Vec3& x,
                       const Vec3& xdot, const Vec3& xd, bool arm_limited, double dt,
                       const JointLock* lock) {
  NavigationState<3>& nav = s.nav;
  s.trap_now = false;
  s.tool_force.setZero();
  s.tool_target = false;
  s.tau.setZero();
  s.held_bodies = 0;
  const std::span<const geometry::Shape> obstacles(arm.obstacles.data(),
                                                   std::min(obstacle_count, arm.obstacles.size()));
  const double slow2 = p.law.trap_speed * p.law.trap_speed;
  const bool away = (xd - x).squaredNorm() > p.tolerance * p.tolerance;

  if (nav.mode != ControlMode::navigation) {
    const int near = closestContact(arm, p.range, -1);
    const bool candidate = near >= 0 && away && xdot.squaredNorm() < slow2;
    nav.slow_time = candidate ? nav.slow_time + dt : 0.0;
    if (nav.slow_time < p.law.trap_time) return;
    // A trap: of the tool when its line of sight is blocked, else of a link.
    nav.trap_detected = true;
    s.trap_now = true;
    const int blocker = blockingObstacle(obstacles, x, xd);
    s.last_trap = blocker >= 0 ? ArmTrap::tool : ArmTrap::link;
    // the same place as the last trap, whose episode was ended by a free way: that test was fooled
    const bool recurs = s.has_trap_x && s.last_freed && (x - s.trap_x).squaredNorm() < p.range * p.range;
    s.trap_x = x;
    s.has_trap_x = true;
    if (!p.law.enabled || nav.episodes >= p.max_episodes) {
      nav.slow_time = -1e300;  // report each trap once while it lasts
      return;
    }
    s.kind = s.last_trap;
    s.obstacle = blocker >= 0 ? blocker : arm.contacts[static_cast<std::size_t>(near)].other;
    const geometry::Shape& ob = obstacles[static_cast<std::size_t>(s.obstacle)];
    Vec3 v1, p0;
    if (s.kind == ArmTrap::tool) {
      const SurfacePoint sp = surfacePoint(ob, x);
      v1 = sp.outward;
      p0 = sp.point;
    } else {
      const ArmContact& c = arm.contacts[static_cast<std::size_t>(near)];
      v1 = -c.normal;
      p0 = c.point + c.distance * c.normal;  // the holder's point
    }
    // the obstacles that hold the arm (a link within R) and the blocker: the way round them
    std::size_t m = 0;
    s.cluster[m++] = s.obstacle;
    for (std::size_t c = 0; c < arm.contact_count && m < s.cluster.size(); ++c) {
      const ArmContact& k = arm.contacts[c];
      if (k.self || !(k.distance < p.range)) continue;
      if (std::find(s.cluster.begin(), s.cluster.begin() + static_cast<std::ptrdiff_t>(m), k.other) ==
          s.cluster.begin() + static_cast<std::ptrdiff_t>(m))
        s.cluster[m++] = k.other;
    }
    nav.axis = s.obstacle == s.last_obstacle
                   ? s.last_axis
                   : episodeAxis(obstacles, std::span<const int>(s.cluster.data(), m), p0, v1, xd - x);
    nav.mode = ControlMode::navigation;
    nav.slow_time = 0.0;
    s.strict = recurs;
    s.recurrences += recurs;
    s.reversals = 0;
    s.was_limited = arm_limited;
    s.window_body = -1;
    ++nav.episodes;
  }

  // Navigating: the episode's point and its outward normal, the end test, the stall test.
  Vec3 v1;
  double gap = 0.0;  // tool episodes: the tool's distance to the obstacle it follows [m] (0 while
                     // a link is within R of it)
  double speed2 = 0.0;
  int held = -1;
  const std::span<const geometry::Shape> posed(arm.posed.data(), arm.posed.size());
  const int tool_body = chain.dof - 1;
  // The tool's way to the target is free: its line of sight, and for a recurring trap (strict)
  // also the tool body's shapes carried along it.
  auto toolWayFree = [&] {
    return blockingObstacle(obstacles, x, xd) < 0 &&
           (!s.strict || bodySweepFree(chain, posed, tool_body, obstacles, xd - x));
  };
  if (s.kind == ArmTrap::tool) {
    if (!away) return endEpisode(s, true);
    if (toolWayFree()) return endEpisode(s, true);
    // the closest obstacle to the tool, as the thesis' SNS (with several, the fixed axis makes
    // their tangents alternate along the seams)
    SurfacePoint sp;
    sp.distance = std::numeric_limits<double>::infinity();
    int closest = -1;
    for (std::size_t k = 0; k < obstacles.size(); ++k) {
      const SurfacePoint q = surfacePoint(obstacles[k], x);
      if (q.distance < sp.distance) {
        sp = q;
        closest = static_cast<int>(k);
      }
    }
    v1 = sp.outward;
    // the pull back toward the range acts only while no link is within it (a hand wider than the
    // tool point is nearer the shape than the point: the arm's clearance is what must stay >= R)
    gap = closestContact(arm, p.range, closest) >= 0 ? 0.0 : sp.distance;
    speed2 = xdot.squaredNorm();
  } else {
    // the link shape closest to the holder (every shape: it may have left the range), and each
    // body's closest shape
    const geometry::Shape& holder = obstacles[static_cast<std::size_t>(s.obstacle)];
    geometry::DistanceResult c;
    std::fill(s.body_distance.begin(), s.body_distance.end(),
              std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < arm.posed.size(); ++i) {
      const int b = chain.shapes[i].body;
      if (b < 0) continue;
      const geometry::DistanceResult r = geometry::signedDistance(arm.posed[i], holder);
      const auto bi = static_cast<std::size_t>(b);
      if (r.distance < s.body_distance[bi]) {
        s.body_distance[bi] = r.distance;
        s.body_point[bi] = r.point_a;
        s.body_normal[bi] = r.normal;
      }
      if (r.distance < c.distance) {
        c = r;
        held = static_cast<int>(i);
      }
    }
    // Its way is free when no link is within R of the holder any more, the held point carried
    // along the tool's remaining way x_d − x passes the holder (the link's line of sight), and the
    // tool's own line of sight is free.
    if (!away || held < 0 ||
        (!(c.distance < p.range) && !segmentBlocked(holder, c.point_a, c.point_a + (xd - x)) &&
         toolWayFree()))
      return endEpisode(s, true);
    s.shape = held;
    s.held_point = c.point_a;
    v1 = -c.normal;
    chainPointJacobian(chain, kin, chain.shapes[static_cast<std::size_t>(held)].body, c.point_a,
                       s.J);
    speed2 = (s.J * qd).squaredNorm();
  }
  nav.slow_time = speed2 < slow2 ? nav.slow_time + dt : 0.0;
  // The arm reaching a singularity or a joint limit on this tangent is a stall too (the way is
  // not feasible for it), at once: on the step it gets there.
  const bool limited_now = arm_limited && !s.was_limited;
  s.was_limited = arm_limited;
  // No progress is a stall too: the episode's point (the tool point, or the held point as a point
  // of its body) moved less than trap_speed × trap_time net over a window of trap_time — a point
  // that vibrates round where it is resets the speed test at every peak, not this one.
  bool no_progress = false;
  if (p.stall_by_progress) {
    const int body = s.kind == ArmTrap::tool ? -2 : chain.shapes[static_cast<std::size_t>(held)].body;
    auto pointOf = [&](int b, const Vec3& local) -> Vec3 {
      if (b == -2) return x;
      const auto bi = static_cast<std::size_t>(b);
      return kin.p[bi] + kin.R[bi] * local;
    };
    if (s.window_body != -1) {
      s.window_time += dt;
      if (s.window_time >= p.law.trap_time) {
        no_progress = (pointOf(s.window_body, s.window_local) - s.window_start).squaredNorm() <
                      std::pow(p.law.trap_speed * p.law.trap_time, 2);
        s.window_body = -1;  // a new window from here
      }
    }
    if (s.window_body == -1) {
      s.window_body = body;
      s.window_time = 0.0;
      if (body == -2) {
        s.window_start = x;
      } else {
        const auto bi = static_cast<std::size_t>(body);
        s.window_start = s.held_point;
        s.window_local = kin.R[bi].transpose() * (s.held_point - kin.p[bi]);
      }
    }
  }
  if (nav.slow_time >= p.law.trap_time || limited_now || no_progress) {
    // Stalled: the other sense; then the tangent across (the axis turned a right angle about
    // V1: over instead of round); then its other sense; then the episode ends.
    if (s.reversals >= 3) return endEpisode(s, false);
    if (s.reversals == 1) {
      const Vec3 across = v1.cross(nav.axis);
      if (across.norm() < 1e-9) return endEpisode(s, false);
      nav.axis = across.normalized();
    } else {
      nav.axis = -nav.axis;
    }
    nav.slow_time = 0.0;
    s.window_body = -1;
    ++s.reversals;
  }

  const Vec3 dir = navigationDirection<3>(v1, nav);
  if (s.kind == ArmTrap::tool) {
    // the tangent, and beyond the range R the impedance's stiffness back toward the distance R
    // (a wall follower at the edge of the repulsion: the tool neither drifts off nor digs in)
    s.tool_force = p.law.gain * dir - p.stiffness * std::max(0.0, gap - p.range) * v1;
    s.tool_target = true;
    return;
  }
  s.tool_target = !p.link_attraction;  // the tool at rest where it is: only its damping
  // g = Jᵀ t at the held point whose Jacobian is s.J, and the decoupled mass along t: m g alone
  // accelerates that point along t at 1 m/s².
  auto directionMass = [&](const Vec3& t) {
    s.g.noalias() = s.J.transpose() * t;
    if (anyLocked(lock)) removeLocked(*lock, s.g);  // the arm with its stopped joints held
    s.Minv_g = s.g;
    lockedFactor(kin, lock).solveInPlace(s.Minv_g);
    return dampedDirectionMass(s.g.dot(s.Minv_g), p.singular_threshold, p.max_damping2);
  };
  const double mass = directionMass(dir);
  s.held_bodies = 1;
  if (!p.every_held_link) {
    // The closest link's tangential force at its closest point, decoupled along its direction.
    s.tau = (mass * p.law.gain) * s.g;
    return;
  }
  // Every held body's tangential force at its closest point, each decoupled along its own
  // tangent V1_b × N0 (the held body's is `dir`), each at the full gain.
  s.tau = mass * s.g;
  const int held_body = chain.shapes[static_cast<std::size_t>(held)].body;
  for (int b = 0; b < chain.dof; ++b) {
    const auto bi = static_cast<std::size_t>(b);
    if (b == held_body || !(s.body_distance[bi] < p.range)) continue;
    chainPointJacobian(chain, kin, b, s.body_point[bi], s.J);
    s.tau += directionMass(navigationDirection<3>(Vec3(-s.body_normal[bi]), nav)) * s.g;
    ++s.held_bodies;
  }
  s.tau *= p.law.gain;
}

}  // namespace impnav
