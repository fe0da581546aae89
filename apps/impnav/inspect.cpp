// `impnav inspect`: kinematics and dynamics of one state of the plant, as one JSON object
// (docs/scenario-format.md). With --batch, one state per stdin line: q.. qd.. tau.. .
// --robot takes a built-in arm (elbow3, planar2), a bundled arm (panda, ur5e) or a URDF / MJCF
// file; for the last two the object also holds the tool frame's rotation R and its angular
// Jacobian Jr (chain arms, include/impnav/model/chain.hpp). The computing is the library's
// (io/inspect.hpp, also behind the Python module's impnav.inspect); this file reads the options
// and writes the JSON.
#include <iostream>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/inspect.hpp"
#include "impnav/io/parse.hpp"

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

// The numbers of a comma-separated option (their count is checked by the library).
std::vector<double> listOption(const std::string& text, const char* option) {
  const ParsedList list = parseNumberList(text, ',');
  if (!list.error.empty()) throw Error(fmt::format("--{}: {}", option, list.error));
  return list.values;
}

template <class V>
nlohmann::ordered_json listJson(const V& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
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

nlohmann::ordered_json toJson(const InspectResult& r) {
  nlohmann::ordered_json out;
  out["x"] = listJson(r.x);
  out["J"] = rowsJson(r.J);
  out["Jdot_qd"] = listJson(r.Jdot_qd);
  out["M"] = rowsJson(r.M);
  out["bias"] = listJson(r.bias);
  out["qdd"] = listJson(r.qdd);
  if (r.has_frame) {
    out["R"] = rowsJson(r.R);
    out["Jr"] = rowsJson(r.Jr);
  }
  return out;
}

int runInspect(const InspectOptions& o) {
  InspectArmOptions arm_options;
  arm_options.robot = o.robot;
  arm_options.tool = o.tool;
  if (!o.gravity.empty()) arm_options.gravity = listOption(o.gravity, "gravity");
  arm_options.payload = o.payload;
  arm_options.viscous = o.viscous;
  arm_options.coulomb = o.coulomb;
  const InspectArm arm = InspectArm::load(arm_options);
  const int n = arm.dof();

  if (!o.batch) {
    if (o.q.empty()) throw Error("--q is required (or use --batch)");
    const std::vector<double> q = listOption(o.q, "q");
    arm.checkCount(q.size(), "q");
    const std::vector<double> qd = o.qd.empty() ? std::vector<double>(n, 0.0) : listOption(o.qd, "qd");
    arm.checkCount(qd.size(), "qd");
    const std::vector<double> tau =
        o.tau.empty() ? std::vector<double>(n, 0.0) : listOption(o.tau, "tau");
    std::cout << toJson(arm.inspect(q, qd, tau)).dump() << '\n';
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
    const std::span<const double> all(list.values);
    nlohmann::ordered_json out;
    try {
      out = toJson(arm.inspect(all.subspan(0, n), all.subspan(n, n), all.subspan(2 * n, n)));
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
  cmd->callback([opts, &status]() { status = runInspect(*opts); });
}

}  // namespace impnav::cli
