// `impnav inspect`: kinematics and dynamics of one state of the plant, as one JSON object
// (shared/spec/scenario.md). With --batch, one state per stdin line: q.. qd.. tau.. .
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav::cli {
namespace {

struct InspectOptions {
  std::string robot;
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

}  // namespace

void addInspectCommand(CLI::App& app, int& status) {
  auto opts = std::make_shared<InspectOptions>();
  CLI::App* cmd = app.add_subcommand("inspect", "Kinematics and dynamics of one state, as JSON");
  cmd->add_option("--robot", opts->robot, "elbow3 | planar2")->required();
  cmd->add_option("--q", opts->q, "joint angles [rad], comma-separated");
  cmd->add_option("--qd", opts->qd, "joint rates [rad/s] (default 0)");
  cmd->add_option("--tau", opts->tau, "joint torques [N m] (default 0)");
  cmd->add_option("--gravity", opts->gravity,
                  "gravity [m/s^2]: 3-vector for elbow3, 2-vector in the plane for planar2");
  cmd->add_option("--payload", opts->payload, "point mass at the tool point [kg] (default 0)");
  cmd->add_option("--viscous", opts->viscous, "viscous friction of every joint [N m s/rad]");
  cmd->add_option("--coulomb", opts->coulomb, "Coulomb friction of every joint [N m]");
  cmd->add_flag("--batch", opts->batch, "read 'q.. qd.. tau..' lines from stdin, one JSON per line");
  cmd->callback([opts, &status]() {
    if (opts->robot == "elbow3") {
      status = runInspect<3>(elbow3Parameters(), *opts);
    } else if (opts->robot == "planar2") {
      status = runInspect<2>(planar2Parameters(), *opts);
    } else {
      throw Error(fmt::format("--robot: unknown robot '{}' (expected elbow3 or planar2)", opts->robot));
    }
  });
}

}  // namespace impnav::cli
