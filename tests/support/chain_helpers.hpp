// Small helpers of the chain tests: conversions, a MuJoCo model of an MJCF string with the
// quantities the comparisons need, and a chain evaluated at one state. Free of GoogleTest.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include <Eigen/Dense>

#include "impnav/model/chain.hpp"
#include "impnav/model/chain_crba.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_rnea.hpp"
#include "support/mujoco_arm.hpp"

namespace impnav::testsupport {

inline ChainVec chainVec(const Eigen::VectorXd& v) { return ChainVec(v); }

// MuJoCo on an MJCF string: M, bias, q̈ and a site's position at one state.
class MujocoChain {
 public:
  explicit MujocoChain(const std::string& xml)
      : m_(testsupport::loadMjcfString(xml)), d_(mj_makeData(m_)) {}
  ~MujocoChain() {
    mj_deleteData(d_);
    mj_deleteModel(m_);
  }
  MujocoChain(const MujocoChain&) = delete;
  MujocoChain& operator=(const MujocoChain&) = delete;

  int nv() const { return m_->nv; }
  void forward(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& tau) {
    for (int i = 0; i < m_->nv; ++i) {
      d_->qpos[i] = q[i];
      d_->qvel[i] = qd[i];
      d_->qfrc_applied[i] = tau[i];
    }
    mj_forward(m_, d_);
  }
  Eigen::MatrixXd M() const {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> dense(m_->nv, m_->nv);
    mj_fullM(m_, dense.data(), d_->qM);
    return dense;
  }
  Eigen::VectorXd bias() const { return Eigen::Map<const Eigen::VectorXd>(d_->qfrc_bias, m_->nv); }
  Eigen::VectorXd qdd() const { return Eigen::Map<const Eigen::VectorXd>(d_->qacc, m_->nv); }
  Vec3 site(const char* name) const {
    const int id = mj_name2id(m_, mjOBJ_SITE, name);
    if (id < 0) return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
    return Eigen::Map<const Vec3>(d_->site_xpos + 3 * id);
  }
  Mat3 siteRotation(const char* name) const {
    const int id = mj_name2id(m_, mjOBJ_SITE, name);
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R =
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d_->site_xmat + 9 * id);
    return R;
  }
  mjModel* model() { return m_; }
  mjData* data() { return d_; }

 private:
  mjModel* m_;
  mjData* d_;
};

// Everything of a chain at (q, q̇, τ).
struct ChainState {
  ChainData d;
  explicit ChainState(const Chain& c, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& tau)
      : d(makeChainData(c)) {
    chainForwardDynamics(c, d, chainVec(q), chainVec(qd), chainVec(tau));
    chainJacobians(c, d);
    chainJdotQd(c, d, chainVec(qd));
  }
};

inline double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace impnav::testsupport
