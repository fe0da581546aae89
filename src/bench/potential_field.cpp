#include "impnav/bench/potential_field.hpp"

#include "impnav/geometry/distance.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_rnea.hpp"

namespace impnav::bench {
namespace {

double pairForce(const RepulsionParams& law, double r, double rdot) {
  if (!(r < law.range)) return 0.0;
  const double gap = std::max(r, 0.0) - law.range;
  return law.gain * gap * gap + law.damping * std::max(0.0, -rdot);
}

}  // namespace

PotentialFieldData makePotentialFieldData(const Chain& chain, const ArmRepulsionModel& model) {
  PotentialFieldData d;
  d.kin = makeChainData(chain);
  d.zero = ChainVec::Zero(chain.dof);
  d.pairs = makeArmRepulsionData(chain, model);
  d.tau = ChainVec::Zero(chain.dof);
  return d;
}

void potentialFieldTorque(const Chain& chain, const ArmRepulsionModel& model,
                          const PotentialFieldGains& k, PotentialFieldData& d, const ChainVec& q,
                          const ChainVec& qd, const Vec3& target,
                          std::span<const geometry::Shape> obstacles) {
  chainKinematics(chain, d.kin, q);
  chainJacobians(chain, d.kin);
  chainBias(chain, d.kin, d.zero);  // G(q)
  const Vec3 xdot = d.kin.J * qd;
  const Vec3 F = k.kp * (target - d.kin.tool_p) - k.kd * xdot;
  d.tau.noalias() = d.kin.J.transpose() * F;
  d.tau += d.kin.bias - k.joint_damping * qd;

  ArmRepulsionData& p = d.pairs;
  poseArm(chain, model, p, d.kin);
  if (k.obstacles.enabled)
    for (std::size_t i = 0; i < p.posed.size(); ++i) {
      const int body = model.body[i];
      if (body < 0) continue;
      for (const geometry::Shape& o : obstacles) {
        const geometry::Bound ob = geometry::boundOf(o);
        if (!geometry::mayBeWithin(p.link_bounds[i], ob, k.obstacles.range)) continue;
        const auto res = geometry::signedDistance(p.posed[i], o);
        if (!(res.distance < k.obstacles.range)) continue;
        chainPointJacobian(chain, d.kin, body, res.point_a, p.Ja);
        const Vec3 Fp = -res.normal;  // pushes the link away
        const double rdot = -(res.normal.dot(p.Ja * qd));
        d.tau.noalias() += pairForce(k.obstacles, res.distance, rdot) * (p.Ja.transpose() * Fp);
      }
    }
  if (k.self.enabled)
    for (const ShapePair& sp : model.self_pairs) {
      const auto a = static_cast<std::size_t>(sp.a), b = static_cast<std::size_t>(sp.b);
      if (!geometry::mayBeWithin(p.link_bounds[a], p.link_bounds[b], k.self.range)) continue;
      const auto res = geometry::signedDistance(p.posed[a], p.posed[b]);
      if (!(res.distance < k.self.range)) continue;
      chainPointJacobian(chain, d.kin, model.body[a], res.point_a, p.Ja);
      chainPointJacobian(chain, d.kin, model.body[b], res.point_b, p.Jb);
      // g = ∂r/∂q = −Jaᵀ n + Jbᵀ n; the force pushes r up: τ = g F
      p.g.noalias() = p.Jb.transpose() * res.normal - p.Ja.transpose() * res.normal;
      d.tau.noalias() += pairForce(k.self, res.distance, p.g.dot(qd)) * p.g;
    }
}

}  // namespace impnav::bench
