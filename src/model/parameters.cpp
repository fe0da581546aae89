#include "impnav/model/parameters.hpp"

namespace impnav {

ArmParameters<2> planar2Parameters() {
  ArmParameters<2> p;
  p.kind = ArmKind::planar2;
  p.name = "planar2";
  // Each link a point mass at its distal end, no rotational inertia (spec; thesis A.2.3.1).
  for (auto& link : p.links) {
    link.length = 0.3;
    link.mass = 2.0;
    link.com = 0.3;
    link.inertia = Vec3::Zero();
  }
  p.gravity = Vec3::Zero();  // horizontal plane unless a scenario says otherwise
  p.q_min = Vec<2>::Constant(-kPi);
  p.q_max = Vec<2>::Constant(kPi);
  return p;
}

ArmParameters<3> elbow3Parameters() {
  ArmParameters<3> p;
  p.kind = ArmKind::elbow3;
  p.name = "elbow3";
  p.base_height = 0.19;  // L1
  // link 1: vertical, COM on the z0 axis; only Izz about z0 enters the dynamics
  p.links[0] = LinkParameters{0.0, 2.0, 0.0, Vec3(0.05, 0.05, 0.1)};
  // links 2 and 3: COM at mid-link; 0.001 along, 0.1 across in the arm's plane, 0.1 about the axis
  p.links[1] = LinkParameters{0.3, 2.0, 0.15, Vec3(0.001, 0.1, 0.1)};
  p.links[2] = LinkParameters{0.3, 2.0, 0.15, Vec3(0.001, 0.1, 0.1)};
  p.gravity = Vec3(0.0, 0.0, -9.81);
  p.q_min = Vec<3>(-1.92, -0.47, -2.13);
  p.q_max = Vec<3>(1.92, 1.484, 0.0);
  return p;
}

}  // namespace impnav
