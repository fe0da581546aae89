// The 3-D view of a run: the run folder's data, decimated, with the arm's chain points from the
// forward kinematics (the thesis arms here, arms from files in view_chain.cpp), inlined with the
// viewer bundle into view.html.
#include "impnav/report/view.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "impnav/io/summary_reader.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"
#include "view_parts.hpp"

namespace impnav {
namespace {

using namespace view_detail;  // NOLINT: the parts shared with view_data.cpp, view_chain.cpp


// ---------------------------------------------------------------------------------------------
// The arm's chain points from the joint angles.

// Per kept frame: the chain points (base, then each joint frame's origin that does not coincide
// with the previous point by construction, then the tool point), 3-D.
template <int N>
std::vector<Vec3> chainPoints(const Model<N>& model, const Vec<N>& q) {
  const Frames<N> f = forwardKinematics(model, q);
  std::vector<Vec3> pts{Vec3::Zero()};
  for (int i = 0; i < N; ++i)
    if (model.joint_origin[i].squaredNorm() > 0.0) pts.push_back(f.o[i]);
  pts.push_back(f.tool);
  return pts;
}

// The model the run's tool points come from. A scenario may override link lengths (robots.md)
// and summary.json does not record them: when the default arm's forward kinematics miss the
// recorded tool points, the length of every link is fitted to them (the tool point is linear
// in the lengths), and the fit must then reproduce every recorded point.
template <int N>
Model<N> runModel(Model<N> model, const std::vector<Vec<N>>& q, const std::vector<Vec3>& tool,
                  int dim, const fs::path& csv, const std::string& robot) {
  auto worst = [&](const Model<N>& m) {
    double e = 0.0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      Vec3 miss = forwardKinematics(m, q[k]).tool - tool[k];
      if (dim == 2) miss.z() = 0.0;  // a planar arm's points: x, y
      e = std::max(e, miss.norm());
    }
    return e;
  };
  if (worst(model) <= kFkTolerance) return model;

  // Offsets: joint_origin[i] (i < N) and the tool (index N), each scaled by s_j.
  std::vector<int> offsets;
  for (int i = 0; i < N; ++i)
    if (model.joint_origin[i].squaredNorm() > 0.0) offsets.push_back(i);
  offsets.push_back(N);
  auto only = [&](int j) {
    Model<N> m = model;
    for (int i = 0; i < N; ++i)
      if (i != j) m.joint_origin[i].setZero();
    if (j != N) m.tool.setZero();
    return m;
  };
  const auto rows = static_cast<Eigen::Index>(q.size()) * dim;
  Eigen::MatrixXd A(rows, static_cast<Eigen::Index>(offsets.size()));
  Eigen::VectorXd b(rows);
  for (std::size_t j = 0; j < offsets.size(); ++j) {
    const Model<N> m = only(offsets[j]);
    for (std::size_t k = 0; k < q.size(); ++k)
      A.block(static_cast<Eigen::Index>(k) * dim, static_cast<Eigen::Index>(j), dim, 1) =
          forwardKinematics(m, q[k]).tool.head(dim);
  }
  for (std::size_t k = 0; k < q.size(); ++k)
    b.segment(static_cast<Eigen::Index>(k) * dim, dim) = tool[k].head(dim);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  const double miss = worst(model);
  if (qr.rank() == static_cast<Eigen::Index>(offsets.size())) {
    const Eigen::VectorXd s = qr.solve(b);
    Model<N> fitted = model;
    for (std::size_t j = 0; j < offsets.size(); ++j) {
      if (!(s[static_cast<Eigen::Index>(j)] > 0.0)) break;
      if (offsets[j] == N) fitted.tool *= s[static_cast<Eigen::Index>(j)];
      else fitted.joint_origin[offsets[j]] *= s[static_cast<Eigen::Index>(j)];
    }
    if (worst(fitted) <= kFkTolerance) return fitted;
  }
  throw Error(fmt::format("{}: the recorded joint angles do not give the recorded tool points "
                          "on robot '{}' (off by up to {:.3g} m, and no choice of link lengths "
                          "fits them): the file does not belong to that arm",
                          csv.string(), robot, miss));
}

template <int N>
void fillArm(const Csv& csv, const Columns& c, const std::vector<std::size_t>& kept, int dim,
             const std::string& robot, json& out, int& points) {
  Model<N> base;
  if constexpr (N == 2) base = planar2Model();
  else base = elbow3Model();
  std::vector<Vec<N>> q;
  std::vector<Vec3> tool;
  for (std::size_t r : kept) {
    Vec<N> v;
    for (int i = 0; i < N; ++i) v[i] = *csv.number(r, c.q[static_cast<std::size_t>(i)]);
    q.push_back(v);
    Vec3 x = Vec3::Zero();
    for (int i = 0; i < dim; ++i) x[i] = *csv.number(r, c.tool[static_cast<std::size_t>(i)]);
    tool.push_back(x);
  }
  const Model<N> model = runModel(base, q, tool, dim, csv.file, robot);
  json arm = json::array();
  for (const Vec<N>& v : q) {
    const std::vector<Vec3> pts = chainPoints(model, v);
    points = static_cast<int>(pts.size());
    for (const Vec3& p : pts)
      for (int i = 0; i < dim; ++i) arm.push_back(position(p[i]));
  }
  out["points"] = points;
  out["arm"] = std::move(arm);
}

}  // namespace

std::vector<std::size_t> decimateRows(const std::vector<double>& t, double interval,
                                      std::size_t max_frames) {
  std::vector<std::size_t> kept;
  if (t.empty()) return kept;
  max_frames = std::max<std::size_t>(max_frames, 2);
  const double span = t.back() - t.front();
  const double step = std::max(interval, span / static_cast<double>(max_frames - 1));
  kept.push_back(0);
  // 1e-9 s of slack: times are sums of dt and land a rounding error short of the grid.
  for (std::size_t r = 1; r + 1 < t.size(); ++r)
    if (t[r] - t[kept.back()] >= step - 1e-9 && t.back() - t[r] >= step * 0.5) kept.push_back(r);
  if (t.size() > 1) kept.push_back(t.size() - 1);
  return kept;
}

ViewData loadViewData(const fs::path& run_dir, const ViewOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw Error(fmt::format("{}: no such run folder", run_dir.string()));
  const fs::path csv_file = run_dir / "trajectory.csv";
  if (!fs::is_regular_file(csv_file, ec))
    throw Error(fmt::format("{}: missing (a run folder has trajectory.csv and summary.json)",
                            csv_file.string()));
  const Csv csv = readCsv(csv_file);

  // summary.json (optional).
  const fs::path summary_file = run_dir / "summary.json";
  const in_json summary = readSummary(run_dir).value_or(in_json::object());

  Columns c;
  c.t = csv.require("t");
  const int dim = csv.column("z") >= 0 ? 3 : 2;
  const char* axes[] = {"x", "y", "z"};
  for (int i = 0; i < dim; ++i) {
    c.tool.push_back(csv.require(axes[i]));
    c.target.push_back(csv.require(std::string("target_") + axes[i]));
    const int s = csv.column(std::string("sensed_") + axes[i]);
    if (s >= 0) c.sensed.push_back(s);
  }
  if (c.sensed.size() != static_cast<std::size_t>(dim)) c.sensed.clear();
  for (int i = 1; csv.column(fmt::format("q{}", i)) >= 0; ++i)
    c.q.push_back(csv.column(fmt::format("q{}", i)));
  c.clearance = csv.column("clearance");
  c.mode = csv.column("mode");

  std::string robot;
  if (const in_json* r = field(summary, "robot")) {
    if (!r->is_string()) badField(summary_file, "robot", "a string", *r);
    robot = r->get<std::string>();
  } else {
    robot = c.q.size() == 2 && dim == 2 ? "planar2" : c.q.size() == 3 && dim == 3 ? "elbow3" : "";
  }
  const bool known = (robot == "planar2" && c.q.size() == 2 && dim == 2) ||
                     (robot == "elbow3" && c.q.size() == 3 && dim == 3);
  // An arm from a file (robot: {model: panda} or {file: ...}): its chain is read again from the
  // file summary.json names (view_chain.cpp).
  const bool chain = !known && dim == 3 && isChainRun(summary);
  if (!known && !chain)
    throw Error(fmt::format("{}: no arm model for robot '{}' with {} joint columns and {}-D "
                            "tool points (the view draws planar2, elbow3 and arms from files "
                            "whose summary.json names their robot_file)",
                            csv_file.string(), robot, c.q.size(), dim));

  std::vector<double> t;
  t.reserve(csv.rows.size());
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    t.push_back(*csv.number(r, c.t));
    if (r > 0 && t[r] < t[r - 1])
      throw Error(fmt::format("{}:{}: t goes back in time ({} after {})", csv_file.string(),
                              csv.rows[r].line, t[r], t[r - 1]));
  }
  const std::vector<std::size_t> kept =
      decimateRows(t, options.frame_interval, options.max_frames);

  double range = -1.0;  // the repulsion range R [m]; < 0: no field
  if (const in_json* ctl = field(summary, "controller"))
    if (ctl->is_object())
      if (const in_json* rep = field(*ctl, "repulsion"))
        if (rep->is_object())
          if (const in_json* rr = field(*rep, "range"))
            range = finiteNumber(summary_file, "controller.repulsion.range", *rr);

  ViewData out;
  json& j = out.json;
  j["format"] = 1;
  const in_json* name = field(summary, "scenario");
  j["name"] = name && name->is_string() ? name->get<std::string>()
                                        : run_dir.filename().string();
  const in_json* description = field(summary, "description");
  j["description"] = description && description->is_string() ? description->get<std::string>()
                                                              : std::string();
  j["robot"] = robot;
  j["dim"] = dim;
  j["frames"] = kept.size();
  j["rows"] = csv.rows.size();
  for (const char* key : {"status", "reached", "time_to_reach", "final_error", "min_clearance"}) {
    const in_json* v = field(summary, key);
    j[key] = !v                        ? json()
             : v->is_boolean()         ? json(v->get<bool>())
             : v->is_number_integer()  ? json(v->get<long long>())
             : v->is_number()          ? json(v->get<double>())
                                       : json();
  }
  j["error"] = nullptr;
  if (const in_json* e = field(summary, "error"); e && e->is_object())
    j["error"] = {{"time", e->value("time", 0.0)}, {"reason", e->value("reason", std::string())}};
  j["range"] = range >= 0.0 ? json(range) : json();

  json obstacles = json::array();
  if (const in_json* obs = field(summary, "obstacles")) {
    if (!obs->is_array()) badField(summary_file, "obstacles", "an array", *obs);
    for (std::size_t i = 0; i < obs->size(); ++i)
      obstacles.push_back(shapeOf(summary_file, i, (*obs)[i], dim));
  }

  json times = json::array();
  for (std::size_t r : kept) times.push_back(roundTo(t[r], 1e6));
  j["t"] = std::move(times);
  json target = json::array(), clearance = json::array(), mode = json::array(),
       pairs = json::array(), modes = json::array();
  if (chain)
    out.links = fillChainArm({csv, c, kept, t, summary, summary_file, obstacles, range}, j, pairs,
                             out.points);
  else if (dim == 2)
    fillArm<2>(csv, c, kept, dim, robot, j, out.points);
  else
    fillArm<3>(csv, c, kept, dim, robot, j, out.points);

  std::vector<std::string> mode_names;
  // Arms from files with obstacles: the link of the closest link–obstacle pair, per frame
  // (an index into closest_links; -1 when the field is empty).
  const int closest_col = csv.column("closest_link");
  std::vector<std::string> link_names;
  json closest = json::array();
  for (std::size_t r : kept) {
    for (int i = 0; i < dim; ++i) target.push_back(position(*csv.number(r, c.target[i])));
    const std::optional<double> cl =
        c.clearance >= 0 ? csv.number(r, c.clearance, true) : std::nullopt;
    clearance.push_back(cl ? json(roundTo(*cl, 1e6)) : json());
    std::string m = c.mode >= 0 ? csv.unquoted(r, c.mode) : std::string();
    auto it = std::find(mode_names.begin(), mode_names.end(), m);
    if (it == mode_names.end()) it = mode_names.insert(mode_names.end(), m);
    mode.push_back(it - mode_names.begin());
    if (closest_col >= 0) {
      const std::string link = csv.unquoted(r, closest_col);
      auto at = std::find(link_names.begin(), link_names.end(), link);
      if (!link.empty() && at == link_names.end()) at = link_names.insert(link_names.end(), link);
      closest.push_back(link.empty() ? -1 : at - link_names.begin());
    }
    // The closest-point pair while the field acts: the tool point and the sensed surface point
    // within the repulsion range of it.
    if (chain) continue;  // the chain's pairs: every link shape's (fillChainArm)
    json pair = json::array();
    if (!c.sensed.empty() && range >= 0.0) {
      Vec3 a = Vec3::Zero(), s = Vec3::Zero();
      bool have = true;
      for (int i = 0; i < dim && have; ++i) {
        const std::optional<double> v = csv.number(r, c.sensed[i], true);
        have = v.has_value();
        if (have) s[i] = *v;
        a[i] = *csv.number(r, c.tool[i]);
      }
      if (have && (s - a).norm() <= range) {
        for (int i = 0; i < dim; ++i) pair.push_back(position(a[i]));
        for (int i = 0; i < dim; ++i) pair.push_back(position(s[i]));
      }
    }
    pairs.push_back(std::move(pair));
  }
  for (const std::string& m : mode_names) modes.push_back(m);
  // Poses: the tool's and the target's orientation [w, x, y, z] when the file has them.
  for (const auto& [prefix, key] : {std::pair{"quat_", "tool_quat"},
                                    std::pair{"target_quat_", "target_quat"}}) {
    std::vector<int> qc;
    for (const char* part : {"w", "x", "y", "z"})
      if (const int col = csv.column(std::string(prefix) + part); col >= 0) qc.push_back(col);
    if (qc.size() != 4) continue;
    json quat = json::array();
    for (std::size_t r : kept)
      for (int col : qc) quat.push_back(roundTo(*csv.number(r, col), 1e6));
    j[key] = std::move(quat);
  }
  j["target"] = std::move(target);
  j["clearance"] = std::move(clearance);
  j["modes"] = std::move(modes);
  j["mode"] = std::move(mode);
  if (closest_col >= 0) {
    j["closest_links"] = link_names;
    j["closest_link"] = std::move(closest);
  }
  j["pairs"] = std::move(pairs);

  // The start: summary "start", else the first row's tool point.
  std::vector<double> start;
  if (const in_json* s = field(summary, "start"))
    start = vector(summary_file, "start", *s, static_cast<std::size_t>(dim),
                   static_cast<std::size_t>(dim));
  else
    for (int i = 0; i < dim; ++i) start.push_back(*csv.number(0, c.tool[i]));
  j["start"] = rounded(start);

  j["obstacles"] = std::move(obstacles);

  out.rows = csv.rows.size();
  out.frames = kept.size();
  return out;
}

std::string viewHtml(const ViewData& data, const std::string& script) {
  if (script.find("</script") != std::string::npos || script.find("</SCRIPT") != std::string::npos)
    throw Error("the viewer script contains '</script' and cannot be inlined into the page");
  // Text from the files (a mode, a folder name) that is not UTF-8 is shown as U+FFFD.
  std::string payload = data.json.dump(-1, ' ', false, json::error_handler_t::replace);
  std::string escaped;
  escaped.reserve(payload.size());
  for (char ch : payload) {
    if (ch == '<') escaped += "\\u003c";
    else escaped += ch;
  }
  std::string title;
  for (char ch : data.json.value("name", std::string("run"))) {
    switch (ch) {
      case '<': title += "&lt;"; break;
      case '>': title += "&gt;"; break;
      case '&': title += "&amp;"; break;
      case '"': title += "&quot;"; break;
      default: title += ch;
    }
  }
  std::string html;
  html.reserve(escaped.size() + script.size() + 1024);
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  // Nothing may be fetched: the page is whole as it is (the run's data and the viewer inline).
  html += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
          "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:\">\n";
  html += "<title>" + title + " — impnav 3-D view</title>\n</head>\n<body>\n";
  html += "<noscript>This page draws the run with JavaScript and WebGL.</noscript>\n";
  html += "<script type=\"application/json\" id=\"impnav-run\">";
  html += escaped;
  html += "</script>\n<script>\n";
  html += script;
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

ViewResult writeView(const fs::path& run_dir, const ViewOptions& options) {
  const ViewData data = loadViewData(run_dir, options);
  std::error_code ec;
  if (options.viewer_script.empty() || !fs::is_regular_file(options.viewer_script, ec))
    throw Error(fmt::format("{}: the viewer script is missing (scripts/setup.sh builds it: "
                            "npm ci && npm run build in view/)",
                            options.viewer_script.empty() ? std::string("viewer.js")
                                                          : options.viewer_script.string()));
  const std::string html = viewHtml(data, readFile(options.viewer_script));
  ViewResult r;
  r.file = run_dir / "view.html";
  writeFileAtomically(r.file, html);
  r.rows = data.rows;
  r.frames = data.frames;
  r.bytes = html.size();
  return r;
}

}  // namespace impnav
