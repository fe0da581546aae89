#include "impnav/model/inverse_kinematics.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "impnav/core/error.hpp"

namespace impnav {
namespace {

template <int N>
std::string pointText(const Vec<N>& x) {
  std::string s = "(";
  for (int i = 0; i < N; ++i) s += fmt::format("{}{:g}", i ? ", " : "", x[i]);
  return s + ")";
}

// Two-link planar solution for the point (r, h) relative to the first joint, with the elbow
// angle's sign chosen by `elbow_sign` (+1: atan2(C, D), -1: atan2(-C, D)). False if out of reach.
bool twoLink(double r, double h, double l1, double l2, double elbow_sign, double& qa, double& qb) {
  const double D = r * r + h * h - l1 * l1 - l2 * l2;
  const double CC = 4.0 * l1 * l1 * l2 * l2 - D * D;
  // Points a rounding error outside the boundary circle are on it.
  const double slack = 1e-12 * 4.0 * l1 * l1 * l2 * l2;
  if (!(CC >= -slack)) return false;
  const double C = std::sqrt(std::max(CC, 0.0));
  qb = std::atan2(elbow_sign * C, D);
  qa = std::atan2(h, r) - std::atan2(l2 * std::sin(qb), l1 + l2 * std::cos(qb));
  // keep qa in (-pi, pi]
  if (qa > kPi) qa -= 2.0 * kPi;
  if (qa <= -kPi) qa += 2.0 * kPi;
  return true;
}

}  // namespace

template <int N>
bool inverseKinematicsUnchecked(const Model<N>& model, const Vec<N>& x, Vec<N>& q) {
  if (!x.allFinite()) return false;
  const auto& p = model.params;
  // The closed form of the arm the model is (its kind); `if constexpr` only keeps each from
  // being compiled for the other's number of joints.
  switch (p.kind) {
    case ArmKind::elbow3:
      if constexpr (N == 3) {
        const double r = std::hypot(x[0], x[1]);
        q[0] = r > 0.0 ? std::atan2(x[1], x[0]) : 0.0;
        return twoLink(r, x[2] - p.base_height, p.links[1].length, p.links[2].length, -1.0, q[1],
                       q[2]);
      }
      break;
    case ArmKind::planar2:
      if constexpr (N == 2)
        return twoLink(x[0], x[1], p.links[0].length, p.links[1].length, +1.0, q[0], q[1]);
      break;
  }
  return false;
}

template <int N>
bool withinJointLimits(const Model<N>& model, const Vec<N>& q, double tol) {
  for (int i = 0; i < N; ++i)
    if (!(q[i] >= model.params.q_min[i] - tol && q[i] <= model.params.q_max[i] + tol)) return false;
  return true;
}

template <int N>
Vec<N> inverseKinematics(const Model<N>& model, const Vec<N>& x) {
  Vec<N> q;
  if (!inverseKinematicsUnchecked(model, x, q))
    throw Error(fmt::format("point {} m is out of reach of {}", pointText<N>(x), model.params.name));
  if (!withinJointLimits(model, q, 1e-9)) {
    std::string detail;
    for (int i = 0; i < N; ++i)
      if (q[i] < model.params.q_min[i] - 1e-9 || q[i] > model.params.q_max[i] + 1e-9)
        detail += fmt::format("{}q{} = {:.4f} outside [{:g}, {:g}]", detail.empty() ? "" : ", ",
                              i + 1, q[i], model.params.q_min[i], model.params.q_max[i]);
    throw Error(fmt::format("point {} m is outside the work volume of {}: its joints would be {}",
                            pointText<N>(x), model.params.name, detail));
  }
  return q;
}

template Vec<2> inverseKinematics(const Model<2>&, const Vec<2>&);
template Vec<3> inverseKinematics(const Model<3>&, const Vec<3>&);
template bool inverseKinematicsUnchecked(const Model<2>&, const Vec<2>&, Vec<2>&);
template bool inverseKinematicsUnchecked(const Model<3>&, const Vec<3>&, Vec<3>&);
template bool withinJointLimits(const Model<2>&, const Vec<2>&, double);
template bool withinJointLimits(const Model<3>&, const Vec<3>&, double);

}  // namespace impnav
