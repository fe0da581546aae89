#include "impnav/model/dynamics.hpp"

#include <Eigen/Cholesky>
#include <cmath>

#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

Mat3 rotZ(double q) {
  const double c = std::cos(q), s = std::sin(q);
  Mat3 R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

// Recursive Newton–Euler in link frames (Craig, ch. 6; thesis A.1.3.1–9 with the base
// accelerating at -g, which is how gravity enters).
template <int N>
Vec<N> rnea(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, const Vec<N>& qdd,
            const Vec3& gravity) {
  const Vec3 ez = Vec3::UnitZ();
  std::array<Mat3, N> R;  // (i-1)_R_i
  std::array<Vec3, N> F, Nt;
  Vec3 w = Vec3::Zero(), wd = Vec3::Zero(), a = -gravity;
  for (int i = 0; i < N; ++i) {
    R[i] = model.joint_rotation[i] * rotZ(q[i]);
    const Mat3 Rt = R[i].transpose();
    const Vec3& p = model.joint_origin[i];
    const Vec3 a_i = Rt * (wd.cross(p) + w.cross(w.cross(p)) + a);
    const Vec3 w_prev = Rt * w;
    const Vec3 w_i = w_prev + qd[i] * ez;
    const Vec3 wd_i = Rt * wd + w_prev.cross(qd[i] * ez) + qdd[i] * ez;
    const Vec3& c = model.body_com[i];
    const Mat3& I = model.body_inertia[i];
    F[i] = model.body_mass[i] * (wd_i.cross(c) + w_i.cross(w_i.cross(c)) + a_i);
    Nt[i] = I * wd_i + w_i.cross(I * w_i);
    w = w_i;
    wd = wd_i;
    a = a_i;
  }
  Vec<N> tau;
  Vec3 f = Vec3::Zero(), n = Vec3::Zero();  // force/moment of body i+1 on body i, frame i+1
  for (int i = N - 1; i >= 0; --i) {
    Vec3 f_next = Vec3::Zero(), n_next = Vec3::Zero(), p_next = Vec3::Zero();
    if (i + 1 < N) {
      f_next = R[i + 1] * f;
      n_next = R[i + 1] * n;
      p_next = model.joint_origin[i + 1];
    }
    const Vec3 f_i = f_next + F[i];
    const Vec3 n_i = Nt[i] + n_next + model.body_com[i].cross(F[i]) + p_next.cross(f_next);
    tau[i] = n_i.z();
    f = f_i;
    n = n_i;
  }
  return tau;
}

}  // namespace

template <int N>
Vec<N> inverseDynamics(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, const Vec<N>& qdd) {
  return rnea<N>(model, q, qd, qdd, model.gravity);
}

template <int N>
Vec<N> inverseDynamicsNoGravity(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                                const Vec<N>& qdd) {
  return rnea<N>(model, q, qd, qdd, Vec3::Zero());
}

template <int N>
Vec<N> bias(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd) {
  return rnea<N>(model, q, qd, Vec<N>::Zero(), model.gravity);
}

template <int N>
Vec<N> gravityTorque(const Model<N>& model, const Vec<N>& q) {
  return rnea<N>(model, q, Vec<N>::Zero(), Vec<N>::Zero(), model.gravity);
}

template <int N>
Mat<N> massMatrix(const Model<N>& model, const Vec<N>& q) {
  // Composite-rigid-body algorithm in the base frame: column j is the joint torque needed to give
  // the composite of bodies j..N-1 a unit acceleration about axis j.
  const Frames<N> fr = forwardKinematics(model, q);
  Mat<N> M;
  double mc = 0.0;
  Vec3 first = Vec3::Zero();    // sum m_k c_k
  Mat3 J0 = Mat3::Zero();       // inertia of the composite about the base origin
  for (int j = N - 1; j >= 0; --j) {
    const double m = model.body_mass[j];
    const Vec3 c = fr.o[j] + fr.R[j] * model.body_com[j];
    const Mat3 Ic = fr.R[j] * model.body_inertia[j] * fr.R[j].transpose();
    mc += m;
    first += m * c;
    J0 += Ic + m * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    const Vec3 cc = mc > 0.0 ? Vec3(first / mc) : fr.o[j];
    const Mat3 Icc = J0 - mc * (cc.squaredNorm() * Mat3::Identity() - cc * cc.transpose());
    const Vec3 zj = fr.R[j].col(2);
    const Vec3 force = mc * zj.cross(cc - fr.o[j]);
    const Vec3 moment_cc = Icc * zj;
    for (int i = 0; i <= j; ++i) {
      const Vec3 zi = fr.R[i].col(2);
      M(i, j) = zi.dot(moment_cc + (cc - fr.o[i]).cross(force));
      M(j, i) = M(i, j);
    }
  }
  return M;
}

template <int N>
Vec<N> forwardDynamics(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd, const Vec<N>& tau) {
  const Mat<N> M = massMatrix(model, q);
  const Vec<N> rhs = tau - bias(model, q, qd) - frictionTorque(model.params, qd);
  return M.llt().solve(rhs);
}

template <int N>
double totalEnergy(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd) {
  const Frames<N> fr = forwardKinematics(model, q);
  double potential = 0.0;
  for (int k = 0; k < N; ++k) {
    const Vec3 c = fr.o[k] + fr.R[k] * model.body_com[k];
    potential -= model.body_mass[k] * model.gravity.dot(c);
  }
  return 0.5 * qd.dot(massMatrix(model, q) * qd) + potential;
}

#define IMPNAV_INSTANTIATE(N)                                                                   \
  template Vec<N> inverseDynamics(const Model<N>&, const Vec<N>&, const Vec<N>&, const Vec<N>&); \
  template Vec<N> inverseDynamicsNoGravity(const Model<N>&, const Vec<N>&, const Vec<N>&,       \
                                           const Vec<N>&);                                     \
  template Vec<N> bias(const Model<N>&, const Vec<N>&, const Vec<N>&);                          \
  template Vec<N> gravityTorque(const Model<N>&, const Vec<N>&);                                \
  template Mat<N> massMatrix(const Model<N>&, const Vec<N>&);                                   \
  template Vec<N> forwardDynamics(const Model<N>&, const Vec<N>&, const Vec<N>&, const Vec<N>&); \
  template double totalEnergy(const Model<N>&, const Vec<N>&, const Vec<N>&);
IMPNAV_INSTANTIATE(2)
IMPNAV_INSTANTIATE(3)
#undef IMPNAV_INSTANTIATE

}  // namespace impnav
