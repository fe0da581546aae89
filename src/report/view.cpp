// The 3-D view of a run: the run folder's data, decimated, with the arm's chain points from the
// forward kinematics, inlined with the viewer bundle into view.html.
#include "impnav/report/view.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "impnav/io/summary_reader.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // what the page gets, in this order
using in_json = nlohmann::json;       // summary.json as read (io/summary_reader.hpp)

constexpr double kFkTolerance = 1e-6;  // [m] recorded tool point vs. forward kinematics

// Rounded for the page: 10 µm is far below a pixel, and short numbers keep the file small.
// round(x * 10^d) / 10^d is the double nearest to the d-decimal number (an exact power of ten
// and one correctly rounded division), so that it prints as those digits.
double roundTo(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }
double position(double x) { return roundTo(x, 1e5); }

std::string readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open it", file.string()));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Error(fmt::format("{}: cannot read it", file.string()));
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// trajectory.csv: every row split; numbers parsed on demand (only the kept rows are read whole).

struct Csv {
  fs::path file;
  std::vector<std::string> columns;
  std::string text;
  struct Row {
    std::size_t line;       // 1-based line number in the file
    std::string_view text;  // the row, fields split on demand (a long run has many rows)
  };
  std::vector<Row> rows;

  int column(std::string_view name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return static_cast<int>(i);
    return -1;
  }
  int require(std::string_view name) const {
    const int c = column(name);
    if (c < 0)
      throw Error(fmt::format("{}:1: the header has no column '{}'", file.string(), name));
    return c;
  }
  // The text of row r, column c (the row has the header's number of fields).
  std::string_view field(std::size_t r, int c) const {
    std::string_view t = rows[r].text;
    for (int k = 0; k < c; ++k) t.remove_prefix(t.find(',') + 1);
    return t.substr(0, t.find(','));
  }
  // The number in row r, column c; nullopt for an empty field when `optional`.
  std::optional<double> number(std::size_t r, int c, bool optional = false) const {
    const Row& row = rows[r];
    const std::string_view f = field(r, c);
    if (f.empty() && optional) return std::nullopt;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v))
      throw Error(fmt::format("{}:{}: column '{}': expected a finite number, got '{}'",
                              file.string(), row.line, columns[static_cast<std::size_t>(c)],
                              std::string(f.substr(0, 40))));
    return v;
  }
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(line.substr(start));
      return out;
    }
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

Csv readCsv(const fs::path& file) {
  Csv csv;
  csv.file = file;
  csv.text = readFile(file);
  std::string_view all = csv.text;
  std::size_t line_no = 0;
  bool header = true;
  while (!all.empty()) {
    const std::size_t nl = all.find('\n');
    std::string_view line = all.substr(0, nl);
    all = nl == std::string_view::npos ? std::string_view() : all.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) {
      if (all.empty()) break;
      throw Error(fmt::format("{}:{}: empty line", file.string(), line_no));
    }
    if (header) {
      for (std::string_view f : split(line)) csv.columns.emplace_back(f);
      header = false;
      continue;
    }
    const auto fields = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')) + 1;
    if (fields != csv.columns.size())
      throw Error(fmt::format("{}:{}: expected {} fields as in the header, got {}", file.string(),
                              line_no, csv.columns.size(), fields));
    csv.rows.push_back({line_no, line});
  }
  if (header) throw Error(fmt::format("{}: empty file (no header)", file.string()));
  if (csv.rows.empty()) throw Error(fmt::format("{}: no data rows", file.string()));
  return csv;
}

// ---------------------------------------------------------------------------------------------
// summary.json: what the view shows of it. Every field is optional; a field of the wrong type
// is an error naming it.

const in_json* field(const in_json& s, const char* name) {
  const auto it = s.find(name);
  return it == s.end() || it->is_null() ? nullptr : &*it;
}

[[noreturn]] void badField(const fs::path& file, const std::string& name, const std::string& want,
                           const in_json& got) {
  throw Error(fmt::format("{}: field '{}': expected {}, got {}", file.string(), name, want,
                          got.dump().substr(0, 60)));
}

double finiteNumber(const fs::path& file, const std::string& name, const in_json& v) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) badField(file, name, "a number", v);
  return v.get<double>();
}

std::vector<double> vector(const fs::path& file, const std::string& name, const in_json& v,
                           std::size_t min_size, std::size_t max_size) {
  if (!v.is_array() || v.size() < min_size || v.size() > max_size)
    badField(file, name, fmt::format("an array of {}–{} numbers", min_size, max_size), v);
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out.push_back(finiteNumber(file, fmt::format("{}[{}]", name, i), v[i]));
  return out;
}

json rounded(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(position(x));
  return a;
}

// [w, x, y, z] of a rotation given as {"quaternion": [w, x, y, z]}, {"rpy": [r, p, y]} (fixed
// axes x-y-z) or a 3x3 "rotation" (rows).
std::optional<std::vector<double>> orientationOf(const fs::path& file, const std::string& where,
                                                 const in_json& o) {
  const in_json* q = field(o, "quaternion");
  const in_json* rpy = field(o, "rpy");
  const in_json* rot = field(o, "rotation");
  if (const in_json* orient = field(o, "orientation")) {
    if (!orient->is_object()) badField(file, where + ".orientation", "an object", *orient);
    q = field(*orient, "quaternion");
    rpy = field(*orient, "rpy");
  }
  Eigen::Quaterniond quat;
  if (q) {
    const std::vector<double> v = vector(file, where + ".quaternion", *q, 4, 4);
    quat = Eigen::Quaterniond(v[0], v[1], v[2], v[3]);
  } else if (rpy) {
    const std::vector<double> v = vector(file, where + ".rpy", *rpy, 3, 3);
    quat = Eigen::AngleAxisd(v[2], Vec3::UnitZ()) * Eigen::AngleAxisd(v[1], Vec3::UnitY()) *
           Eigen::AngleAxisd(v[0], Vec3::UnitX());
  } else if (rot) {
    if (!rot->is_array() || rot->size() != 3) badField(file, where + ".rotation", "3 rows", *rot);
    Mat3 R;
    for (int i = 0; i < 3; ++i) {
      const std::vector<double> row =
          vector(file, fmt::format("{}.rotation[{}]", where, i), (*rot)[i], 3, 3);
      for (int j = 0; j < 3; ++j) R(i, j) = row[j];
    }
    quat = Eigen::Quaterniond(R);
  } else {
    return std::nullopt;
  }
  if (!(quat.norm() > 0.0)) badField(file, where + ".quaternion", "a non-zero quaternion", o);
  quat.normalize();
  return std::vector<double>{quat.w(), quat.x(), quat.y(), quat.z()};
}

// One obstacle of summary.json as a shape of the page: {type, parameters..., velocity?}.
// Today's summaries have spheres ({center, radius}); the other shapes of the scenario format
// (box, capsule, cylinder, plane) are taken with the scenario's keys.
json shapeOf(const fs::path& file, std::size_t index, const in_json& o, int dim) {
  const std::string where = fmt::format("obstacles[{}]", index);
  if (!o.is_object()) badField(file, where, "an object", o);
  std::string type = "sphere";
  if (const in_json* s = field(o, "shape")) {
    if (!s->is_string()) badField(file, where + ".shape", "a string", *s);
    type = s->get<std::string>();
  } else if (const in_json* s2 = field(o, "type")) {
    if (!s2->is_string()) badField(file, where + ".type", "a string", *s2);
    type = s2->get<std::string>();
  }
  if (type == "halfspace") type = "plane";
  const auto dims = static_cast<std::size_t>(dim);
  auto point = [&](const char* key, const char* alt = nullptr) {
    const in_json* v = field(o, key);
    if (!v && alt) v = field(o, alt);
    if (!v) throw Error(fmt::format("{}: {}: a {} needs '{}'", file.string(), where, type, key));
    return rounded(vector(file, where + "." + key, *v, std::min<std::size_t>(dims, 3), 3));
  };
  auto length = [&](const char* key) {
    const in_json* v = field(o, key);
    if (!v) throw Error(fmt::format("{}: {}: a {} needs '{}'", file.string(), where, type, key));
    const double x = finiteNumber(file, where + "." + key, *v);
    if (x < 0.0) badField(file, where + "." + key, "a length >= 0", *v);
    return position(x);
  };
  json s;
  s["type"] = type;
  if (type == "sphere") {
    s["center"] = point("center");
    s["radius"] = length("radius");
  } else if (type == "box") {
    s["center"] = point("center");
    s["size"] = rounded(vector(file, where + ".size", o.value("size", in_json()), 3, 3));
    if (auto q = orientationOf(file, where, o)) s["quaternion"] = *q;
  } else if (type == "capsule") {
    s["from"] = point("from", "a");
    s["to"] = point("to", "b");
    s["radius"] = length("radius");
  } else if (type == "cylinder") {
    s["center"] = point("center");
    s["axis"] = point("axis");
    s["height"] = length("height");
    s["radius"] = length("radius");
  } else if (type == "plane") {
    s["point"] = point("point");
    s["normal"] = point("normal");
  } else {
    // Shown by name as "not drawn" on the page rather than dropped silently.
    return s;
  }
  if (const in_json* v = field(o, "velocity")) {
    const std::vector<double> vel = vector(file, where + ".velocity", *v, dims, 3);
    if (std::any_of(vel.begin(), vel.end(), [](double x) { return x != 0.0; }))
      s["velocity"] = vel;
  }
  return s;
}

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
    for (std::size_t k = 0; k < q.size(); ++k)
      e = std::max(e, (forwardKinematics(m, q[k]).tool - tool[k]).head(dim).norm());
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

struct Columns {
  int t = -1, clearance = -1, mode = -1;
  std::vector<int> tool, target, sensed, q;
};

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
  if (!known)
    throw Error(fmt::format("{}: no arm model for robot '{}' with {} joint columns and {}-D "
                            "tool points (the view draws planar2 and elbow3)",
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

  json times = json::array();
  for (std::size_t r : kept) times.push_back(roundTo(t[r], 1e6));
  j["t"] = std::move(times);
  if (dim == 2)
    fillArm<2>(csv, c, kept, dim, robot, j, out.points);
  else
    fillArm<3>(csv, c, kept, dim, robot, j, out.points);

  json target = json::array(), clearance = json::array(), mode = json::array(),
       pairs = json::array(), modes = json::array();
  std::vector<std::string> mode_names;
  for (std::size_t r : kept) {
    for (int i = 0; i < dim; ++i) target.push_back(position(*csv.number(r, c.target[i])));
    const std::optional<double> cl =
        c.clearance >= 0 ? csv.number(r, c.clearance, true) : std::nullopt;
    clearance.push_back(cl ? json(roundTo(*cl, 1e6)) : json());
    std::string m = c.mode >= 0 ? std::string(csv.field(r, c.mode)) : std::string();
    auto it = std::find(mode_names.begin(), mode_names.end(), m);
    if (it == mode_names.end()) it = mode_names.insert(mode_names.end(), m);
    mode.push_back(it - mode_names.begin());
    // The closest-point pair while the field acts: the tool point and the sensed surface point
    // within the repulsion range of it.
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
  j["pairs"] = std::move(pairs);

  // The start: summary "start", else the first row's tool point.
  std::vector<double> start;
  if (const in_json* s = field(summary, "start"))
    start = vector(summary_file, "start", *s, static_cast<std::size_t>(dim),
                   static_cast<std::size_t>(dim));
  else
    for (int i = 0; i < dim; ++i) start.push_back(*csv.number(0, c.tool[i]));
  j["start"] = rounded(start);

  json obstacles = json::array();
  if (const in_json* obs = field(summary, "obstacles")) {
    if (!obs->is_array()) badField(summary_file, "obstacles", "an array", *obs);
    for (std::size_t i = 0; i < obs->size(); ++i)
      obstacles.push_back(shapeOf(summary_file, i, (*obs)[i], dim));
  }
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
