#include "impnav/model/arm_terms.hpp"

#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {

template <int N>
void computeArmTermsGeneric(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                            ArmTerms<N>& out) {
  out.x = toolPosition(model, q);
  out.J = toolJacobian(model, q);
  out.Jdot_qd = toolJdotQd(model, q, qd);
  out.M = massMatrix(model, q);
  out.gravity = gravityTorque(model, q);
  out.coriolis = bias(model, q, qd) - out.gravity;
}

template <int N>
void computeArmTerms(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, ArmTerms<N>& out) {
  computeArmTermsGeneric(model, q, qd, out);
}

template void computeArmTerms(const Model<2>&, const Vec<2>&, const Vec<2>&, ArmTerms<2>&);
template void computeArmTerms(const Model<3>&, const Vec<3>&, const Vec<3>&, ArmTerms<3>&);
template void computeArmTermsGeneric(const Model<2>&, const Vec<2>&, const Vec<2>&, ArmTerms<2>&);
template void computeArmTermsGeneric(const Model<3>&, const Vec<3>&, const Vec<3>&, ArmTerms<3>&);

}  // namespace impnav
