#include "impnav/model/kinematics.hpp"

#include <cmath>

namespace impnav {
namespace {

Mat3 rotZ(double q) {
  const double c = std::cos(q), s = std::sin(q);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

}  // namespace

template <int N>
Frames<N> forwardKinematics(const Model<N>& model, const Vec<N>& q) {
  Frames<N> f;
  Mat3 R = Mat3::Identity();
  Vec3 o = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    o = o + R * model.joint_origin[i];
    R = R * model.joint_rotation[i] * rotZ(q[i]);
    f.R[i] = R;
    f.o[i] = o;
  }
  f.tool = o + R * model.tool;
  return f;
}

template <int N>
Vec<N> toolPosition(const Model<N>& model, const Vec<N>& q) {
  return forwardKinematics(model, q).tool.template head<N>();
}

template <int N>
Mat<N> toolJacobian(const Model<N>& model, const Vec<N>& q) {
  const Frames<N> f = forwardKinematics(model, q);
  Mat<N> J;
  for (int i = 0; i < N; ++i) {
    const Vec3 z = f.R[i].col(2);
    J.col(i) = z.cross(f.tool - f.o[i]).template head<N>();
  }
  return J;
}

template <int N>
Vec<N> toolJdotQd(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd) {
  // d/dt [z_i x (p - o_i)] = (w_{i-1} x z_i) x (p - o_i) + z_i x (pdot - odot_i), where w_{i-1}
  // is the angular velocity of the body that carries joint i's axis.
  const Frames<N> f = forwardKinematics(model, q);
  std::array<Vec3, N> z;
  for (int i = 0; i < N; ++i) z[i] = f.R[i].col(2);
  Vec3 pdot = Vec3::Zero();
  for (int i = 0; i < N; ++i) pdot += qd[i] * z[i].cross(f.tool - f.o[i]);
  Vec3 acc = Vec3::Zero();
  Vec3 w = Vec3::Zero();
  for (int i = 0; i < N; ++i) {
    Vec3 odot = Vec3::Zero();
    for (int k = 0; k < i; ++k) odot += qd[k] * z[k].cross(f.o[i] - f.o[k]);
    const Vec3 zdot = w.cross(z[i]);
    acc += qd[i] * (zdot.cross(f.tool - f.o[i]) + z[i].cross(pdot - odot));
    w += qd[i] * z[i];
  }
  return acc.template head<N>();
}

template Frames<2> forwardKinematics(const Model<2>&, const Vec<2>&);
template Frames<3> forwardKinematics(const Model<3>&, const Vec<3>&);
template Vec<2> toolPosition(const Model<2>&, const Vec<2>&);
template Vec<3> toolPosition(const Model<3>&, const Vec<3>&);
template Mat<2> toolJacobian(const Model<2>&, const Vec<2>&);
template Mat<3> toolJacobian(const Model<3>&, const Vec<3>&);
template Vec<2> toolJdotQd(const Model<2>&, const Vec<2>&, const Vec<2>&);
template Vec<3> toolJdotQd(const Model<3>&, const Vec<3>&, const Vec<3>&);

}  // namespace impnav
