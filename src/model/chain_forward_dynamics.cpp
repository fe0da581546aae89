#include "impnav/model/chain_forward_dynamics.hpp"

#include <limits>

#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_rnea.hpp"

namespace impnav {

void chainFriction(const Chain& chain, const ChainVec& qd, ChainVec& tau_f) {
  for (int i = 0; i < chain.dof; ++i) {
    const double s = qd[i] > 0.0 ? 1.0 : (qd[i] < 0.0 ? -1.0 : 0.0);
    tau_f[i] = chain.joints[i].viscous * qd[i] + chain.joints[i].coulomb * s;
  }
}

void chainForwardDynamics(const Chain& chain, ChainData& d, const ChainVec& q, const ChainVec& qd,
                          const ChainVec& tau) {
  chainKinematics(chain, d, q);
  chainMassMatrix(chain, d);
  chainBias(chain, d, qd);
  chainFriction(chain, qd, d.qdd);  // d.qdd holds the friction torque for a moment
  d.qdd = tau - d.bias - d.qdd;
  d.llt.compute(d.M);
  if (d.llt.info() != Eigen::Success) {
    d.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());  // singular M: the run stops
    return;
  }
  d.llt.solveInPlace(d.qdd);
}

void chainAccelerationFromTerms(const Chain& chain, ChainData& d, const ChainVec& qd,
                                const ChainVec& tau) {
  chainFriction(chain, qd, d.qdd);
  d.qdd = tau - d.bias - d.qdd;
  if (d.llt.info() != Eigen::Success) {
    d.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  d.llt.solveInPlace(d.qdd);
}

double chainEnergy(const Chain& chain, ChainData& d, const ChainVec& q, const ChainVec& qd) {
  chainKinematics(chain, d, q);
  chainMassMatrix(chain, d);
  double potential = 0.0;
  for (int i = 0; i < chain.dof; ++i)
    potential -= chain.bodies[i].mass * chain.gravity.dot(d.com[i]);
  return 0.5 * qd.dot(d.M * qd) + potential;
}

}  // namespace impnav
