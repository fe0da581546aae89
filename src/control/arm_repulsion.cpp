#include "impnav/control/arm_repulsion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <type_traits>
#include <variant>

#include <Eigen/Eigenvalues>

#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_shapes.hpp"

namespace impnav {

const char* toString(SelfPairExclusion why) {
  switch (why) {
    case SelfPairExclusion::none: return "none";
    case SelfPairExclusion::same_body: return "same body";
    case SelfPairExclusion::adjacent_bodies: return "adjacent bodies";
    case SelfPairExclusion::touching_at_reference: return "touching at a reference posture";
  }
  return "?";
}

namespace {

// The zero posture and the caller's, each of the chain's size.
std::vector<ChainVec> referencePostures(const Chain& chain, std::span<const ChainVec> reference) {
  std::vector<ChainVec> out{ChainVec::Zero(chain.dof)};
  for (const ChainVec& q : reference)
    if (q.size() == chain.dof) out.push_back(q);
  return out;
}

SelfPairExclusion exclusion(const Chain& chain, int a, int b, const std::vector<ChainVec>& postures,
                            double near, ChainData& kin) {
  const int ba = chain.shapes[static_cast<std::size_t>(a)].body;
  const int bb = chain.shapes[static_cast<std::size_t>(b)].body;
  if (ba == bb) return SelfPairExclusion::same_body;
  if (std::abs(ba - bb) == 1) return SelfPairExclusion::adjacent_bodies;
  const geometry::LinkShape la = linkShapeOf(chain.shapes[static_cast<std::size_t>(a)]);
  const geometry::LinkShape lb = linkShapeOf(chain.shapes[static_cast<std::size_t>(b)]);
  for (const ChainVec& q : postures) {
    chainKinematics(chain, kin, q);
    const double r = geometry::signedDistance(geometry::posed(la, bodyPose(kin, ba)),
                                              geometry::posed(lb, bodyPose(kin, bb)))
                         .distance;
    if (r <= near) return SelfPairExclusion::touching_at_reference;
  }
  return SelfPairExclusion::none;
}


// a = gᵀ M⁻¹ g = |L⁻¹ g|² with M = L Lᵀ (the controller's Cholesky factor). L⁻¹ (lower
// triangular) is formed once per step, on the first pair in range, by forward substitution on the
// unit vectors; each pair's L⁻¹ g is then a triangular matrix–vector product whose rows are
// independent (a substitution per pair is a serial chain of n²/2 dependent steps), over the
// joints j <= `last` only (g_j = 0 past the pair's outermost body).
struct LowerInverse {
  std::array<double, kMaxChainJoints * kMaxChainJoints> x{};  // row-major, x[i n + j] = (L⁻¹)_ij
  Eigen::Index n = 0;
  bool valid = false;
};

void lowerInverse(const ChainCholesky& llt, Eigen::Index n, LowerInverse& inv) {
  const ChainMat& L = llt.matrixLLT();  // lower triangle = L
  inv.n = n;
  std::array<double, kMaxChainJoints> d{};
  for (Eigen::Index i = 0; i < n; ++i) d[static_cast<std::size_t>(i)] = 1.0 / L(i, i);
  auto at = [&](Eigen::Index i, Eigen::Index j) -> double& {
    return inv.x[static_cast<std::size_t>(i * n + j)];
  };
  for (Eigen::Index j = 0; j < n; ++j) {
    at(j, j) = d[static_cast<std::size_t>(j)];
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index k = j; k < i; ++k) s -= L(i, k) * at(k, j);
      at(i, j) = s * d[static_cast<std::size_t>(i)];
    }
  }
  inv.valid = true;
}

// Also writes y = L⁻¹ g to y_out (n entries).
double inverseMassQuadratic(const LowerInverse& inv, const ChainVec& g, Eigen::Index last,
                            double* y_out) {
  const Eigen::Index n = inv.n;
  double a = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* row = inv.x.data() + i * n;
    const Eigen::Index m = std::min(i, last);
    double y = 0.0;
    for (Eigen::Index j = 0; j <= m; ++j) y += row[j] * g[j];
    y_out[i] = y;
    a += y * y;
  }
  return a;
}

// g += Jp(point)ᵀ v for a point fixed to `body` (Jp its position Jacobian, 3 x n): column i is
// s_i × (point − p_i) for a revolute joint, s_i for a prismatic one, 0 past the body. The
// Jacobian itself is not formed (one dot product per joint).
void addPointJacobianTransposed(const Chain& chain, const ChainData& kin, int body,
                                const Vec3& point, const Vec3& v, ChainVec& g) {
  for (int i = 0; i <= body && i < chain.dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vec3& s = kin.axis[k];
    g[i] += chain.joints[k].type == ChainJointType::prismatic ? s.dot(v)
                                                              : s.cross(point - kin.p[k]).dot(v);
  }
}

double fieldForce(const RepulsionParams& p, double r, double rdot) {
  const double gap = std::max(r, 0.0) - p.range;
  return p.gain * gap * gap + p.damping * std::max(0.0, -rdot);
}

// The pair mass of ArmRepulsionParams (faded or damped) for a = gᵀ M⁻¹ g [1/kg].
double pairMass(const ArmRepulsionParams& p, double a) {
  return p.fade_singular ? fadedDirectionMass(a, p.singular_threshold)
                         : dampedDirectionMass(a, p.singular_threshold, p.max_damping2);
}

using StackMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStackedPairs,
                               kMaxStackedPairs>;
using StackVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStackedPairs, 1>;

// PairCoupling::stacked (arm_repulsion.hpp): d.tau again from the contacts, the deepest
// kMaxStackedPairs of them as one task, τ = G m(A_s) f, the rest summed (g m f each).
void stackedTorque(const ArmRepulsionParams& p, ArmRepulsionData& d) {
  const int count = static_cast<int>(d.contact_count);
  // the pair's depth in its range, s = (R − max(r, 0)) / R in [0, 1]
  auto depth = [&](int c) {
    const ArmContact& ct = d.contacts[static_cast<std::size_t>(c)];
    const double range = ct.self ? p.self.range : p.obstacles.range;
    return std::clamp((range - std::max(ct.distance, 0.0)) / range, 0.0, 1.0);
  };
  int* order = d.stack_order.data();
  for (int c = 0; c < count; ++c) order[c] = c;
  const int k = std::min(count, kMaxStackedPairs);
  if (count > k)
    std::partial_sort(order, order + k, order + count, [&](int x, int y) {
      const double sx = depth(x), sy = depth(y);
      return sx > sy || (sx == sy && x < y);
    });
  StackMat A(k, k);
  StackVec s(k), f(k);
  for (int i = 0; i < k; ++i) {
    s[i] = depth(order[i]);
    f[i] = d.contacts[static_cast<std::size_t>(order[i])].force;
  }
  for (int i = 0; i < k; ++i)
    for (int j = 0; j <= i; ++j) {
      const double aij = d.Y.col(order[i]).dot(d.Y.col(order[j]));
      A(i, j) = A(j, i) = i == j ? aij : std::min(s[i], s[j]) * aij;
    }
  const Eigen::SelfAdjointEigenSolver<StackMat> eig(A);
  StackVec w = eig.eigenvectors().transpose() * f;
  for (int i = 0; i < k; ++i) w[i] *= pairMass(p, eig.eigenvalues()[i]);
  const StackVec mf = eig.eigenvectors() * w;  // Λ f [kg m/s^2]
  d.tau.setZero();
  for (int i = 0; i < k; ++i) d.tau.noalias() += mf[i] * d.G.col(order[i]);
  for (int i = k; i < count; ++i) {
    const ArmContact& ct = d.contacts[static_cast<std::size_t>(order[i])];
    d.tau.noalias() += (ct.mass * ct.force) * d.G.col(order[i]);
  }
}

}  // namespace

SelfPairExclusion selfPairExclusion(const Chain& chain, int a, int b,
                                    std::span<const ChainVec> reference, double near) {
  ChainData kin = makeChainData(chain);
  return exclusion(chain, a, b, referencePostures(chain, reference), near, kin);
}

ArmRepulsionModel makeArmRepulsionModel(const Chain& chain, std::size_t max_obstacles,
                                        std::span<const ChainVec> reference, double near) {
  ArmRepulsionModel m;
  m.max_obstacles = max_obstacles;
  for (const ChainShape& s : chain.shapes) {
    m.shapes.push_back(linkShapeOf(s));
    m.body.push_back(s.body);
    m.bounds.push_back(geometry::boundOf(m.shapes.back()));
  }
  const std::vector<ChainVec> postures = referencePostures(chain, reference);
  ChainData kin = makeChainData(chain);
  const int n = static_cast<int>(chain.shapes.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (exclusion(chain, a, b, postures, near, kin) == SelfPairExclusion::none)
        m.self_pairs.push_back({a, b});
  return m;
}

ArmRepulsionData makeArmRepulsionData(const Chain& chain, const ArmRepulsionModel& model) {
  ArmRepulsionData d;
  const std::size_t ns = model.shapes.size(), no = model.max_obstacles;
  d.posed.assign(ns, geometry::Shape{});
  d.link_bounds.assign(ns, geometry::Bound{});
  d.obstacles.assign(no, geometry::Shape{});
  d.obstacle_bounds.assign(no, geometry::Bound{});
  d.candidates.assign(std::max<std::size_t>(ns * no, 1), geometry::CandidatePair{});
  d.contacts.assign(std::max<std::size_t>(ns * no + model.self_pairs.size(), 1), ArmContact{});
  const int n = chain.dof;
  d.Ja = ChainJacobian::Zero(3, n);
  d.Jb = ChainJacobian::Zero(3, n);
  d.g = ChainVec::Zero(n);
  d.tau = ChainVec::Zero(n);
  d.G = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(d.contacts.size()));
  d.Y = d.G;
  d.stack_order.assign(d.contacts.size(), 0);
  return d;
}

void poseArm(const Chain& chain, const ArmRepulsionModel& model, ArmRepulsionData& d,
             const ChainData& kin) {
  ++d.pose_stamp;
  poseChainShapes(chain, kin, model.shapes, d.posed);
  for (std::size_t i = 0; i < model.shapes.size(); ++i)
    d.link_bounds[i] = geometry::moved(model.bounds[i], bodyPose(kin, model.body[i]));
}

namespace {

// The same numbers, bit for bit (the same kind and the same bits in every field; +0 and −0
// differ, so the bound made from either is the one of the other).
template <typename A>
bool sameBits(const Eigen::MatrixBase<A>& x, const Eigen::MatrixBase<A>& y) {
  return std::memcmp(x.derived().data(), y.derived().data(),
                     sizeof(double) * static_cast<std::size_t>(x.size())) == 0;
}
bool sameBits(double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; }
bool sameBits(const geometry::Shape& a, const geometry::Shape& b) {
  if (a.index() != b.index()) return false;
  return std::visit(
      [&b](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        const T& y = std::get<T>(b);
        if constexpr (std::is_same_v<T, geometry::Sphere>)
          return sameBits(x.center, y.center) && sameBits(x.radius, y.radius);
        else if constexpr (std::is_same_v<T, geometry::Box>)
          return sameBits(x.center, y.center) && sameBits(x.size, y.size) &&
                 sameBits(x.rotation, y.rotation);
        else if constexpr (std::is_same_v<T, geometry::Capsule>)
          return sameBits(x.a, y.a) && sameBits(x.b, y.b) && sameBits(x.radius, y.radius);
        else if constexpr (std::is_same_v<T, geometry::Cylinder>)
          return sameBits(x.center, y.center) && sameBits(x.axis, y.axis) &&
                 sameBits(x.height, y.height) && sameBits(x.radius, y.radius);
        else
          return sameBits(x.point, y.point) && sameBits(x.normal, y.normal);
      },
      a);
}

void poseObstacles(const ArmRepulsionModel& model, ArmRepulsionData& d,
                   std::span<const geometry::MovingShape> obstacles, double t) {
  if (obstacles.size() > model.max_obstacles)
    throw Error("arm repulsion: more obstacles than the workspace was sized for");
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    // A static obstacle is where it was given (shapeAt would add 0 · t). d.obstacle_bounds[k] is
    // always boundOf(d.obstacles[k]) (both start as a default sphere and its bound, and only this
    // function writes them), so a static obstacle still there from the last step, bit for bit,
    // keeps its bound: the bounds of static obstacles are computed once, not at every step.
    if (obstacles[k].velocity.isZero()) {
      if (sameBits(d.obstacles[k], obstacles[k].shape)) continue;
      d.obstacles[k] = obstacles[k].shape;
    } else {
      d.obstacles[k] = geometry::shapeAt(obstacles[k], t);
    }
    d.obstacle_bounds[k] = geometry::boundOf(d.obstacles[k]);
  }
}

}  // namespace

void armRepulsionTorque(const Chain& chain, const ArmRepulsionModel& model,
                        const ArmRepulsionParams& p, ArmRepulsionData& d, const ChainData& kin,
                        const ChainVec& qd, std::span<const geometry::MovingShape> obstacles,
                        double t, const JointLock* lock) {
  poseArm(chain, model, d, kin);
  poseObstacles(model, d, obstacles, t);
  d.tau.setZero();
  d.contact_count = 0;
  d.clearance = std::numeric_limits<double>::infinity();
  d.closest_shape = d.closest_obstacle = -1;
  d.clearance_exact = false;
  d.self_clearance = std::numeric_limits<double>::infinity();
  d.closest_self_pair = {};
  d.self_clearance_exact = false;

  LowerInverse linv;  // formed on the first pair in range
  // The torque of one pair with gradient d.g, distance r, distance rate rdot.
  auto apply = [&](const RepulsionParams& law, double r, double rdot, int last_body) {
    if (anyLocked(lock)) removeLocked(*lock, d.g);  // the arm with its stopped joints held
    if (!linv.valid) lowerInverse(lockedFactor(kin, lock), chain.dof, linv);
    const auto c = static_cast<Eigen::Index>(d.contact_count);
    d.G.col(c) = d.g;
    const double a =
        inverseMassQuadratic(linv, d.g, std::min(last_body, chain.dof - 1), d.Y.col(c).data());
    const double mass = pairMass(p, a);
    const double f = fieldForce(law, r, rdot);
    d.tau.noalias() += (mass * f) * d.g;
    return std::pair<double, double>{f, mass};
  };

  // Link–obstacle pairs: the broad phase, then the exact distance of every candidate.
  const std::size_t no = obstacles.size();
  if (no > 0 && p.obstacles.enabled) {
    const double range = p.obstacles.range;
    const std::size_t count = geometry::candidatePairs(
        d.link_bounds, std::span<const geometry::Bound>(d.obstacle_bounds.data(), no), range,
        d.candidates);
    const std::size_t nc = std::min(count, d.candidates.size());
    for (std::size_t c = 0; c < nc; ++c) {
      const int i = d.candidates[c].link, k = d.candidates[c].obstacle;
      const auto res = geometry::signedDistance(d.posed[static_cast<std::size_t>(i)],
                                                d.obstacles[static_cast<std::size_t>(k)]);
      if (res.distance < d.clearance) {
        d.clearance = res.distance;
        d.closest_shape = i;
        d.closest_obstacle = k;
      }
      const int body = model.body[static_cast<std::size_t>(i)];
      if (!(res.distance < range) || body < 0) continue;
      d.g.setZero();
      addPointJacobianTransposed(chain, kin, body, res.point_a, -res.normal, d.g);
      const double rdot =
          d.g.dot(qd) + res.normal.dot(obstacles[static_cast<std::size_t>(k)].velocity);
      const auto [f, mass] = apply(p.obstacles, res.distance, rdot, body);
      d.contacts[d.contact_count++] = {i, k, false, res.distance, f, mass, res.point_a, res.normal};
    }
    // Every skipped pair is farther than R: a candidate's distance <= R is the true minimum;
    // otherwise R is a lower bound.
    d.clearance_exact = d.clearance <= range;
    if (!d.clearance_exact) {
      d.clearance = range;
      d.closest_shape = d.closest_obstacle = -1;
    }
  }

  // Self pairs: the same, over the precomputed list.
  if (p.self.enabled && !model.self_pairs.empty()) {
    const double range = p.self.range;
    for (const ShapePair& sp : model.self_pairs) {
      const auto ia = static_cast<std::size_t>(sp.a), ib = static_cast<std::size_t>(sp.b);
      const bool capsules = std::holds_alternative<geometry::Capsule>(d.posed[ia]) &&
                            std::holds_alternative<geometry::Capsule>(d.posed[ib]);
      // two capsules: the bounding spheres alone (their capsule stage would be the exact distance)
      if (capsules ? !geometry::spheresMayBeWithin(d.link_bounds[ia], d.link_bounds[ib], range)
                   : !geometry::mayBeWithin(d.link_bounds[ia], d.link_bounds[ib], range))
        continue;
      const auto res = geometry::signedDistance(d.posed[ia], d.posed[ib]);
      if (res.distance < d.self_clearance) {
        d.self_clearance = res.distance;
        d.closest_self_pair = sp;
      }
      if (!(res.distance < range)) continue;
      d.g.setZero();
      addPointJacobianTransposed(chain, kin, model.body[ib], res.point_b, res.normal, d.g);
      addPointJacobianTransposed(chain, kin, model.body[ia], res.point_a, -res.normal, d.g);
      const auto [f, mass] = apply(p.self, res.distance, d.g.dot(qd),
                                     std::max(model.body[ia], model.body[ib]));
      d.contacts[d.contact_count++] = {sp.a, sp.b, true, res.distance, f, mass, res.point_a,
                                       res.normal};
    }
    d.self_clearance_exact = d.self_clearance <= range;
    if (!d.self_clearance_exact) {
      d.self_clearance = range;
      d.closest_self_pair = {};
    }
  }
  if (p.coupling == PairCoupling::stacked && d.contact_count > 1) stackedTorque(p, d);
  d.exact_stamp = d.pose_stamp;
  d.exact_t = t;
  d.exact_obstacles = no;
}

namespace {

void clearObstacles(const ArmRepulsionModel& model, ArmRepulsionData& d,
                    std::span<const geometry::MovingShape> obstacles, double t, std::size_t ns,
                    std::size_t no) {
  poseObstacles(model, d, obstacles, t);
  d.clearance = std::numeric_limits<double>::infinity();
  d.closest_shape = d.closest_obstacle = -1;
  auto tryPair = [&](std::size_t i, std::size_t k) {
    const double r = geometry::signedDistance(d.posed[i], d.obstacles[k]).distance;
    if (r < d.clearance) {
      d.clearance = r;
      d.closest_shape = static_cast<int>(i);
      d.closest_obstacle = static_cast<int>(k);
    }
  };
  double least = std::numeric_limits<double>::infinity();
  std::size_t li = 0, lk = 0;
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t k = 0; k < no; ++k) {
      const double lb = geometry::boundDistance(d.link_bounds[i], d.obstacle_bounds[k]);
      if (lb < least) {
        least = lb;
        li = i;
        lk = k;
      }
    }
  if (ns > 0 && no > 0) tryPair(li, lk);
  for (std::size_t i = 0; i < ns; ++i)
    for (std::size_t k = 0; k < no; ++k)
      if ((i != li || k != lk) &&
          geometry::boundDistance(d.link_bounds[i], d.obstacle_bounds[k]) < d.clearance &&
          geometry::capsuleBoundDistance(d.link_bounds[i], d.obstacle_bounds[k]) <
              d.clearance + geometry::kBoundSlack)
        tryPair(i, k);
  d.clearance_exact = true;
}

void clearSelf(const ArmRepulsionModel& model, ArmRepulsionData& d) {
  double least = std::numeric_limits<double>::infinity();
  d.self_clearance = std::numeric_limits<double>::infinity();
  d.closest_self_pair = {};
  auto trySelf = [&](const ShapePair& sp) {
    const double r = geometry::signedDistance(d.posed[static_cast<std::size_t>(sp.a)],
                                              d.posed[static_cast<std::size_t>(sp.b)])
                         .distance;
    if (r < d.self_clearance) {
      d.self_clearance = r;
      d.closest_self_pair = sp;
    }
  };
  auto selfBound = [&](const ShapePair& sp) {
    return geometry::boundDistance(d.link_bounds[static_cast<std::size_t>(sp.a)],
                                   d.link_bounds[static_cast<std::size_t>(sp.b)]);
  };
  std::size_t first = 0;
  for (std::size_t p = 0; p < model.self_pairs.size(); ++p)
    if (const double lb = selfBound(model.self_pairs[p]); lb < least) {
      least = lb;
      first = p;
    }
  if (!model.self_pairs.empty()) trySelf(model.self_pairs[first]);
  for (std::size_t p = 0; p < model.self_pairs.size(); ++p)
    if (p != first && selfBound(model.self_pairs[p]) < d.self_clearance)
      trySelf(model.self_pairs[p]);
  d.self_clearance_exact = true;
}

}  // namespace

void armClearance(const ArmRepulsionModel& model, ArmRepulsionData& d,
                  std::span<const geometry::MovingShape> obstacles, double t) {
  // What armRepulsionTorque found exactly at this posture and time is the minimum already (every
  // pair it skipped is farther than R, and the minimum it found is within R).
  const bool same_step = d.exact_stamp == d.pose_stamp && d.exact_t == t &&
                         d.exact_obstacles == obstacles.size();
  const bool keep_obstacles = same_step && d.clearance_exact;
  const bool keep_self = same_step && d.self_clearance_exact;
  // Branch and bound on the bounding spheres: a pair whose bound distance (a lower bound of its
  // distance) is not below the best exact distance so far cannot be the closest. The pair with
  // the smallest bound distance is computed first, so that most pairs are skipped; the bounding
  // capsules' distance is asked before an exact one.
  const std::size_t ns = d.posed.size(), no = obstacles.size();
  if (!keep_obstacles) clearObstacles(model, d, obstacles, t, ns, no);
  if (!keep_self) clearSelf(model, d);
}

const std::string& closestLink(const Chain& chain, const ArmRepulsionData& d) {
  static const std::string none;
  if (d.closest_shape < 0 || static_cast<std::size_t>(d.closest_shape) >= chain.shapes.size())
    return none;
  return chain.shapes[static_cast<std::size_t>(d.closest_shape)].link;
}

double fadedDirectionMass(double a, double singular_threshold) {
  a = std::max(a, 0.0);
  if (a >= singular_threshold) return 1.0 / a;
  return a / (singular_threshold * singular_threshold);
}

double dampedDirectionMass(double a, double singular_threshold, double max_damping2) {
  a = std::max(a, 0.0);
  double lambda2 = 0.0;
  if (a < singular_threshold) {
    const double s = a / singular_threshold;
    lambda2 = max_damping2 * (1.0 - s * s);
  }
  const double den = a + lambda2;
  return den > 0.0 ? 1.0 / den : 0.0;
}

}  // namespace impnav
