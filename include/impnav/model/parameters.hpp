// The physical description of an arm, before it is turned into a kinematic chain.
//
// These are the numbers of docs/arms.md (and what a scenario may override). A Model
// (model.hpp) is built from them once; the algorithms only ever see the Model.
#pragma once

#include <array>
#include <limits>
#include <string>

#include "impnav/core/types.hpp"

namespace impnav {

enum class ArmKind { planar2, elbow3 };

// One rigid link: mass, centre of mass and rotational inertia about the COM, both expressed in
// the link's own (joint) frame: x along the link, z the joint axis.
struct LinkParameters {
  double length = 0.0;           // distance to the next joint (or the tool point) [m]
  double mass = 0.0;             // [kg]
  double com = 0.0;              // COM position along the link's x axis [m]
  Vec3 inertia = Vec3::Zero();   // principal inertia about the COM along (x, y, z) of the link
                                 // frame [kg m^2]; x along the link, z the joint axis
};

template <int N>
struct ArmParameters {
  ArmKind kind{};
  std::string name;                  // "planar2" | "elbow3"
  double base_height = 0.0;          // elbow3: L1, shoulder height above the base [m]
  std::array<LinkParameters, N> links{};  // elbow3: links[0] is the vertical base link (its
                                          // length unused, inertia about z0 in inertia.z())
  Vec3 gravity = Vec3::Zero();       // gravitational acceleration in the base frame [m/s^2]
  double payload = 0.0;              // point mass at the tool point, w [kg]
  Vec<N> q_min = Vec<N>::Zero();     // joint limits [rad]
  Vec<N> q_max = Vec<N>::Zero();
  Vec<N> tau_max = Vec<N>::Constant(std::numeric_limits<double>::infinity());  // actuator
                                     // torque limits, |tau_i| <= tau_max_i [N m]; inf = none
  Vec<N> viscous = Vec<N>::Zero();   // viscous friction v, tau_f = v qd [N m s/rad]
  Vec<N> coulomb = Vec<N>::Zero();   // Coulomb friction c, tau_f = c sign(qd) [N m]
};

// The arms of docs/arms.md with their default parameters.
ArmParameters<2> planar2Parameters();
ArmParameters<3> elbow3Parameters();

}  // namespace impnav
