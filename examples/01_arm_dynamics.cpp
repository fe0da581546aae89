// 01: build the elbow arm, look at its kinematics and dynamics at one state.
#include <iostream>

#include <impnav/model/dynamics.hpp>
#include <impnav/model/inverse_kinematics.hpp>
#include <impnav/model/kinematics.hpp>

int main() {
  const impnav::Model<3> arm = impnav::elbow3Model();
  const impnav::Vec<3> q(0.3, -0.7, 1.1), qd(0.5, -1.2, 2.0), tau(1.0, -2.0, 0.5);
  std::cout << "tool point [m]:   " << impnav::toolPosition(arm, q).transpose() << "\n";
  std::cout << "Jacobian [m/rad]:\n" << impnav::toolJacobian(arm, q) << "\n";
  std::cout << "M(q) [kg m^2]:\n" << impnav::massMatrix(arm, q) << "\n";
  std::cout << "C qd + G [N m]:   " << impnav::bias(arm, q, qd).transpose() << "\n";
  std::cout << "qdd [rad/s^2]:    " << impnav::forwardDynamics(arm, q, qd, tau).transpose() << "\n";
  const impnav::Vec<3> back = impnav::inverseKinematics(arm, impnav::Vec<3>(0.45, 0.1, 0.3));
  std::cout << "IK of (0.45, 0.1, 0.3): " << back.transpose() << "\n";
}
