// What each part of a step's command does to each whole-arm repulsion pair's distance, for the
// trace tools (tests/tools/whole_arm_trace.cpp, trap_escape_trace.cpp): the separating
// acceleration g_iᵀ M⁻¹ τ_part of the pair's own repulsion (a_i m_i f_i, summed law), of the other
// pairs' repulsion (the rest of g_iᵀ M⁻¹ τ_rep), of the impedance (task, null space, joint
// limits) and of the navigation's link force; the plant's g_iᵀ q̈ (after the clip); the pair's
// measured r̈ (second difference of its distance over the last three steps, kept by PairHistory);
// and the largest coupling cos_ij = gᵢᵀ M⁻¹ gⱼ / √(aᵢ aⱼ) with another pair in range
// (ArmRepulsionData::Y). docs/whole-arm.md ("What fails, and why") reads the failures with it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "impnav/control/arm_repulsion.hpp"
#include "impnav/model/chain.hpp"

namespace impnav::testsupport {

// Each pair's distance at the last two steps it was in range, by (shape, other, self).
class PairHistory {
 public:
  // r̈ [m/s^2] of the pair from its distance at steps k−2, k−1, k (0 until it has three).
  double measured(const ArmContact& c, long k, double dt) {
    auto& h = last_[{c.shape, c.other, c.self}];
    const bool have = std::get<0>(h) == k - 1 && std::get<3>(h);
    const double rdd = have ? (c.distance - 2 * std::get<1>(h) + std::get<2>(h)) / (dt * dt) : 0.0;
    const bool two = std::get<0>(h) == k - 1;
    h = {k, c.distance, two ? std::get<1>(h) : c.distance, two};
    return rdd;
  }

 private:
  std::map<std::tuple<int, int, bool>, std::tuple<long, double, double, bool>> last_;
};

// One line per pair in range. minv_rep, minv_imp, minv_nav: M⁻¹ τ of the repulsion, the
// impedance (task + null + limits) and the link force (n each); qdd the plant's q̈.
inline void printPairAccelerations(const Chain& arm, const ArmRepulsionData& a,
                                   const ChainVec& minv_rep, const ChainVec& minv_imp,
                                   const ChainVec& minv_nav, const ChainVec& qdd,
                                   PairHistory& history, long k, double dt, bool print) {
  for (std::size_t c = 0; c < a.contact_count; ++c) {
    const ArmContact& ct = a.contacts[c];
    const double measured = history.measured(ct, k, dt);
    if (!print) continue;
    const auto ci = static_cast<Eigen::Index>(c);
    const double ai = a.Y.col(ci).squaredNorm();
    double worst = 0.0;
    for (std::size_t j = 0; j < a.contact_count; ++j) {
      if (j == c) continue;
      const auto cj = static_cast<Eigen::Index>(j);
      const double den = std::sqrt(ai * a.Y.col(cj).squaredNorm());
      const double cij = den > 0.0 ? a.Y.col(ci).dot(a.Y.col(cj)) / den : 0.0;
      if (std::abs(cij) > std::abs(worst)) worst = cij;
    }
    const auto g = a.G.col(ci).head(arm.dof);
    const double own = ai * ct.mass * ct.force;
    const double rep = g.dot(minv_rep);
    std::printf("    %s%s-%s r %.4f f %.2f m %.2f: rep own %.2f others %.2f (total %.2f) imp %.2f "
                "nav %.2f | plant g.qdd %.2f measured rdd %.2f | max cos %.2f\n",
                ct.self ? "self " : "", arm.shapes[static_cast<std::size_t>(ct.shape)].link.c_str(),
                ct.self ? arm.shapes[static_cast<std::size_t>(ct.other)].link.c_str() : "obstacle",
                ct.distance, ct.force, ct.mass, own, rep - own, rep, g.dot(minv_imp),
                g.dot(minv_nav), g.dot(qdd), measured, worst);
  }
}

}  // namespace impnav::testsupport
