#include "impnav/io/inspect.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

void checkSize(std::size_t count, int n, const char* option) {
  if (static_cast<int>(count) != n)
    throw Error(fmt::format("--{}: expected {} comma-separated numbers, got {}", option, n, count));
}

template <class V>
std::string valuesText(const V& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:g}", i ? "," : "", v[i]);
  return s;
}

// Finite inputs can still overflow (e.g. |qd| ~ 1e200 squares to inf): that is bad input, not a
// result with infinities.
template <int N, class Value>
const Value& finiteOrThrow(const Value& value, const char* what, const Vec<N>& q, const Vec<N>& qd,
                           const Vec<N>& tau) {
  if (!value.allFinite())
    throw Error(fmt::format("{} is not finite at q = {}, qd = {}, tau = {} (values too large?)",
                            what, valuesText(q), valuesText(qd), valuesText(tau)));
  return value;
}

template <int N>
Vec<N> fixedVector(std::span<const double> v) {
  Vec<N> out;
  for (int i = 0; i < N; ++i) out[i] = v[i];
  return out;
}

template <int N>
InspectResult inspectFixed(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                           const Vec<N>& tau) {
  const auto check = [&](const auto& value, const char* what) {
    return finiteOrThrow<N>(value, what, q, qd, tau);
  };
  InspectResult r;
  r.x = check(toolPosition(model, q), "x");
  r.J = check(toolJacobian(model, q), "J");
  r.Jdot_qd = check(toolJdotQd(model, q, qd), "Jdot_qd");
  r.M = check(massMatrix(model, q), "M");
  r.bias = check(bias(model, q, qd), "bias");
  r.qdd = check(forwardDynamics(model, q, qd, tau), "qdd");
  return r;
}

template <int N>
Model<N> fixedModel(ArmParameters<N> params, const InspectArmOptions& o) {
  if (o.gravity) {
    checkSize(o.gravity->size(), N, "gravity");
    params.gravity = Vec3::Zero();
    for (int i = 0; i < N; ++i) params.gravity[i] = (*o.gravity)[i];
  }
  params.payload = o.payload;
  params.viscous.setConstant(o.viscous);
  params.coulomb.setConstant(o.coulomb);
  return buildModel(params);
}

}  // namespace

InspectArm InspectArm::load(const InspectArmOptions& o) {
  if (!o.tool.empty() && (o.robot == "elbow3" || o.robot == "planar2"))
    throw Error(fmt::format("--tool: {} has a fixed tool point; --tool is for arms from files",
                            o.robot));
  if (o.robot == "elbow3") return InspectArm(o.robot, fixedModel<3>(elbow3Parameters(), o));
  if (o.robot == "planar2") return InspectArm(o.robot, fixedModel<2>(planar2Parameters(), o));

  ChainOptions options;
  options.tool = o.tool;
  if (o.gravity) {
    checkSize(o.gravity->size(), 3, "gravity");
    options.gravity = Vec3((*o.gravity)[0], (*o.gravity)[1], (*o.gravity)[2]);
  }
  Chain chain;
  if (isBundledArm(o.robot)) {
    chain = loadBundledArm(o.robot, options);
  } else {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(o.robot, ec))
      throw Error(fmt::format("--robot: unknown robot '{}' (expected elbow3, planar2, panda, ur5e or "
                              "a URDF / MJCF file)", o.robot));
    chain = loadChainFile(o.robot, options);
  }
  if (!std::isfinite(o.payload) || o.payload < 0.0)
    throw Error(fmt::format("--payload: must be a finite number >= 0 kg, got {}", o.payload));
  for (double f : {o.viscous, o.coulomb})
    if (!std::isfinite(f) || f < 0.0)
      throw Error(fmt::format("--viscous / --coulomb: must be finite and >= 0, got {}", f));
  addPointMassToLastBody(chain, o.payload, chain.tool_origin);
  for (int i = 0; i < chain.dof; ++i) {
    if (o.viscous > 0.0) chain.joints[i].viscous = o.viscous;
    if (o.coulomb > 0.0) chain.joints[i].coulomb = o.coulomb;
  }
  ChainData data = makeChainData(chain);
  return InspectArm(o.robot, ChainArm{std::move(chain), std::move(data)});
}

int InspectArm::dof() const {
  if (const auto* c = std::get_if<ChainArm>(&arm_)) return c->chain.dof;
  return std::holds_alternative<Model<2>>(arm_) ? 2 : 3;
}

int InspectArm::dim() const { return std::holds_alternative<Model<2>>(arm_) ? 2 : 3; }

bool InspectArm::isChain() const { return std::holds_alternative<ChainArm>(arm_); }

void InspectArm::checkCount(std::size_t count, const char* option) const {
  checkSize(count, dof(), option);
}

InspectResult InspectArm::inspect(std::span<const double> q, std::span<const double> qd,
                                  std::span<const double> tau) const {
  checkCount(q.size(), "q");
  checkCount(qd.size(), "qd");
  checkCount(tau.size(), "tau");
  if (const auto* m = std::get_if<Model<2>>(&arm_))
    return inspectFixed<2>(*m, fixedVector<2>(q), fixedVector<2>(qd), fixedVector<2>(tau));
  if (const auto* m = std::get_if<Model<3>>(&arm_))
    return inspectFixed<3>(*m, fixedVector<3>(q), fixedVector<3>(qd), fixedVector<3>(tau));

  const ChainArm& arm = std::get<ChainArm>(arm_);
  const int n = arm.chain.dof;
  ChainVec cq(n), cqd(n), ctau(n);
  for (int i = 0; i < n; ++i) {
    cq[i] = q[i];
    cqd[i] = qd[i];
    ctau[i] = tau[i];
  }
  ChainData& d = arm.data;
  chainForwardDynamics(arm.chain, d, cq, cqd, ctau);
  chainJacobians(arm.chain, d);
  chainJdotQd(arm.chain, d, cqd);
  const bool finite = d.tool_p.allFinite() && d.tool_R.allFinite() && d.J.allFinite() &&
                      d.Jr.allFinite() && d.Jdot_qd.allFinite() && d.M.allFinite() &&
                      d.bias.allFinite() && d.qdd.allFinite();
  if (!finite)
    throw Error(fmt::format("the result is not finite at q = {}, qd = {}, tau = {} (values too "
                            "large?)", valuesText(cq), valuesText(cqd), valuesText(ctau)));
  InspectResult r;
  r.x = d.tool_p;
  r.J = d.J;
  r.Jdot_qd = d.Jdot_qd;
  r.M = d.M;
  r.bias = d.bias;
  r.qdd = d.qdd;
  r.has_frame = true;
  r.R = d.tool_R;
  r.Jr = d.Jr;
  return r;
}

}  // namespace impnav
