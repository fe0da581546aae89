// `impnav inspect`: kinematics and dynamics of one state of the plant, as one JSON object
// (docs/scenario-format.md). With --batch, one state per stdin line: q.. qd.. tau.. .
// --robot takes a built-in arm (elbow3, planar2), a bundled arm (panda, ur5e) or a URDF / MJCF
// file; for the last two the object also holds the tool frame's rotation R and its angular
// Jacobian Jr (chain arms, include/impnav/model/chain.hpp).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav::cli {
namespace {

struct InspectOptions {
  std::string robot;
  std::string tool;
  std::string q, qd, tau, gravity;
  double payload = 0.0;
  double viscous = 0.0, coulomb = 0.0;
  bool batch = false;
};

template <int N>
Vec<N> vectorOption(const std::string& text, const char* option) {
  const ParsedList list = parseNumberList(text, ',');
  if (!list.error.empty()) throw Error(fmt::format("--{}: {}", option, list.error));
  if (static_cast<int>(list.values.size()) != N)
    throw Error(fmt::format("--{}: expected {} comma-separated numbers, got {}", option, N,
                            list.values.size()));
  Vec<N> v;
  for (int i = 0; i < N; ++i) v[i] = list.values[i];
  return v;
}

template <int N>
nlohmann::ordered_json toJson(const Vec<N>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < N; ++i) a.push_back(v[i]);
  return a;
}

template <int N>
nlohmann::ordered_json toJson(const Mat<N>& m) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < N; ++i) a.push_back(toJson<N>(Vec<N>(m.row(i).transpose())));
  return a;
}

template <int N>
std::string vectorText(const Vec<N>& v) {
  std::string s;
  for (int i = 0; i < N; ++i) s += fmt::format("{}{:g}", i ? "," : "", v[i]);
  return s;
}

// Finite inputs can still overflow (e.g. |qd| ~ 1e200 squares to inf): that is bad input, not a
// JSON object with nulls (nlohmann writes inf and NaN as null).
template <int N, class Value>
const Value& finiteOrThrow(const Value& value, const char* what, const Vec<N>& q, const Vec<N>& qd,
                           const Vec<N>& tau) {
  if (!value.allFinite())
    throw Error(fmt::format("{} is not finite at q = {}, qd = {}, tau = {} (values too large?)",
                            what, vectorText<N>(q), vectorText<N>(qd), vectorText<N>(tau)));
  return value;
}

template <int N>
nlohmann::ordered_json inspectState(const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                            const Vec<N>& tau) {
  const auto check = [&](const auto& value, const char* what) {
    return toJson<N>(finiteOrThrow<N>(value, what, q, qd, tau));
  };
  nlohmann::ordered_json out;
  out["x"] = check(toolPosition(model, q), "x");
  out["J"] = check(toolJacobian(model, q), "J");
  out["Jdot_qd"] = check(toolJdotQd(model, q, qd), "Jdot_qd");
  out["M"] = check(massMatrix(model, q), "M");
  out["bias"] = check(bias(model, q, qd), "bias");
  out["qdd"] = check(forwardDynamics(model, q, qd, tau), "qdd");
  return out;
}

template <int N>
int runInspect(ArmParameters<N> params, const InspectOptions& o) {
  if (!o.gravity.empty()) {
    const Vec<N> g = vectorOption<N>(o.gravity, "gravity");
    params.gravity = Vec3::Zero();
    params.gravity.template head<N>() = g;
  }
  params.payload = o.payload;
  params.viscous.setConstant(o.viscous);
  params.coulomb.setConstant(o.coulomb);
  const Model<N> model = buildModel(params);

  if (!o.batch) {
    if (o.q.empty()) throw Error("--q is required (or use --batch)");
    const Vec<N> q = vectorOption<N>(o.q, "q");
    const Vec<N> qd = o.qd.empty() ? Vec<N>::Zero() : vectorOption<N>(o.qd, "qd");
    const Vec<N> tau = o.tau.empty() ? Vec<N>::Zero() : vectorOption<N>(o.tau, "tau");
    std::cout << inspectState(model, q, qd, tau).dump() << '\n';
    return kExitOk;
  }
  if (!o.q.empty() || !o.qd.empty() || !o.tau.empty())
    throw Error("--batch reads the states from stdin: do not give --q, --qd or --tau");
  std::string line;
  long line_no = 0;
  while (std::getline(std::cin, line)) {
    ++line_no;
    const ParsedList list = parseNumberList(line, ' ');
    if (list.values.empty() && list.error.empty()) continue;  // blank line
    if (!list.error.empty())
      throw Error(fmt::format("stdin line {}: {}", line_no, list.error));
    if (static_cast<int>(list.values.size()) != 3 * N)
      throw Error(fmt::format("stdin line {}: expected {} numbers (q, qd, tau for {} joints), got {}",
                              line_no, 3 * N, N, list.values.size()));
    Vec<N> q, qd, tau;
    for (int i = 0; i < N; ++i) {
      q[i] = list.values[i];
      qd[i] = list.values[N + i];
      tau[i] = list.values[2 * N + i];
    }
    nlohmann::ordered_json out;
    try {
      out = inspectState(model, q, qd, tau);
    } catch (const Error& e) {
      throw Error(fmt::format("stdin line {}: {}", line_no, e.what()));
    }
    std::cout << out.dump() << '\n';
  }
  return kExitOk;
}


// --- chain arms (bundled or from a file) -------------------------------------------------------

ChainVec chainOption(const std::string& text, const char* option, int n) {
  const ParsedList list = parseNumberList(text, ',');
  if (!list.error.empty()) throw Error(fmt::format("--{}: {}", option, list.error));
  if (static_cast<int>(list.values.size()) != n)
    throw Error(fmt::format("--{}: expected {} comma-separated numbers, got {}", option, n,
                            list.values.size()));
  ChainVec v(n);
  for (int i = 0; i < n; ++i) v[i] = list.values[i];
  return v;
}

template <class M>
nlohmann::ordered_json rowsJson(const M& m) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    a.push_back(row);
  }
  return a;
}

template <class V>
nlohmann::ordered_json listJson(const V& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

std::string chainText(const ChainVec& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += fmt::format("{}{:g}", i ? "," : "", v[i]);
  return s;
}

nlohmann::ordered_json inspectChainState(const Chain& chain, ChainData& d, const ChainVec& q,
                                         const ChainVec& qd, const ChainVec& tau) {
  chainForwardDynamics(chain, d, q, qd, tau);
  chainJacobians(chain, d);
  chainJdotQd(chain, d, qd);
  const bool finite = d.tool_p.allFinite() && d.tool_R.allFinite() && d.J.allFinite() &&
                      d.Jr.allFinite() && d.Jdot_qd.allFinite() && d.M.allFinite() &&
                      d.bias.allFinite() && d.qdd.allFinite();
  if (!finite)
    throw Error(fmt::format("the result is not finite at q = {}, qd = {}, tau = {} (values too "
                            "large?)", chainText(q), chainText(qd), chainText(tau)));
  nlohmann::ordered_json out;
  out["x"] = listJson(d.tool_p);
  out["J"] = rowsJson(d.J);
  out["Jdot_qd"] = listJson(d.Jdot_qd);
  out["M"] = rowsJson(d.M);
  out["bias"] = listJson(d.bias);
  out["qdd"] = listJson(d.qdd);
  out["R"] = rowsJson(d.tool_R);
  out["Jr"] = rowsJson(d.Jr);
  return out;
}

int runInspectChain(const InspectOptions& o) {
  ChainOptions options;
  options.tool = o.tool;
  if (!o.gravity.empty()) {
    const ChainVec g = chainOption(o.gravity, "gravity", 3);
    options.gravity = Vec3(g[0], g[1], g[2]);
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
  const int n = chain.dof;
  ChainData d = makeChainData(chain);
  if (!o.batch) {
    if (o.q.empty()) throw Error("--q is required (or use --batch)");
    const ChainVec q = chainOption(o.q, "q", n);
    const ChainVec qd = o.qd.empty() ? ChainVec(ChainVec::Zero(n)) : chainOption(o.qd, "qd", n);
    const ChainVec tau = o.tau.empty() ? ChainVec(ChainVec::Zero(n)) : chainOption(o.tau, "tau", n);
    std::cout << inspectChainState(chain, d, q, qd, tau).dump() << '\n';
    return kExitOk;
  }
  if (!o.q.empty() || !o.qd.empty() || !o.tau.empty())
    throw Error("--batch reads the states from stdin: do not give --q, --qd or --tau");
  std::string line;
  long line_no = 0;
  while (std::getline(std::cin, line)) {
    ++line_no;
    const ParsedList list = parseNumberList(line, ' ');
    if (list.values.empty() && list.error.empty()) continue;  // blank line
    if (!list.error.empty()) throw Error(fmt::format("stdin line {}: {}", line_no, list.error));
    if (static_cast<int>(list.values.size()) != 3 * n)
      throw Error(fmt::format("stdin line {}: expected {} numbers (q, qd, tau for {} joints), got {}",
                              line_no, 3 * n, n, list.values.size()));
    ChainVec q(n), qd(n), tau(n);
    for (int i = 0; i < n; ++i) {
      q[i] = list.values[i];
      qd[i] = list.values[n + i];
      tau[i] = list.values[2 * n + i];
    }
    nlohmann::ordered_json out;
    try {
      out = inspectChainState(chain, d, q, qd, tau);
    } catch (const Error& e) {
      throw Error(fmt::format("stdin line {}: {}", line_no, e.what()));
    }
    std::cout << out.dump() << '\n';
  }
  return kExitOk;
}

}  // namespace

void addInspectCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "Kinematics and dynamics of one state, as JSON");
  cmd->add_option("--robot", opts->robot, "elbow3 | planar2 | panda | ur5e | a URDF or MJCF file")
      ->required();
  cmd->add_option("--tool", opts->tool,
                  "arms from files: the tool link (default: the tree's one end link)");
  cmd->add_option("--q", opts->q, "joint angles [rad], comma-separated");
  cmd->add_option("--qd", opts->qd, "joint rates [rad/s] (default 0)");
  cmd->add_option("--tau", opts->tau, "joint torques [N m] (default 0)");
  cmd->add_option("--gravity", opts->gravity,
                  "gravity [m/s^2]: 3-vector for elbow3 and arms from files (default 0,0,-9.81), "
                  "2-vector in the plane for planar2");
  cmd->add_option("--payload", opts->payload, "point mass at the tool point [kg] (default 0)");
  cmd->add_option("--viscous", opts->viscous, "viscous friction of every joint [N m s/rad]");
  cmd->add_option("--coulomb", opts->coulomb, "Coulomb friction of every joint [N m]");
  cmd->add_flag("--batch", opts->batch, "read 'q.. qd.. tau..' lines from stdin, one JSON per line");
  cmd->callback([opts, &status]() {
    if (!opts->tool.empty() && (opts->robot == "elbow3" || opts->robot == "planar2"))
      throw Error(fmt::format("--tool: {} has a fixed tool point; --tool is for arms from files",
                              opts->robot));
    if (opts->robot == "elbow3") {
      status = runInspect<3>(elbow3Parameters(), *opts);
    } else if (opts->robot == "planar2") {
      status = runInspect<2>(planar2Parameters(), *opts);
    } else {
      status = runInspectChain(*opts);
    }
  });
}

}  // namespace impnav::cli
