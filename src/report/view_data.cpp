// The 3-D view's reading of a run folder (view_parts.hpp): trajectory.csv, the checked fields of
// summary.json, and its obstacles as the page's shape list.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "view_parts.hpp"

namespace impnav::view_detail {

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

int Csv::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

int Csv::require(std::string_view name) const {
  const int c = column(name);
  if (c < 0) throw Error(fmt::format("{}:1: the header has no column '{}'", file.string(), name));
  return c;
}

namespace {

// Where the field that starts at `from` ends in `line`: at the comma after it, or the line's end.
// A field that starts with '"' runs to its closing quote ('""' is a quote inside, RFC 4180), so
// that a link name with a comma in the closest_link column stays one field.
std::size_t fieldEnd(std::string_view line, std::size_t from) {
  std::size_t k = from;
  if (k < line.size() && line[k] == '"') {
    for (++k; k < line.size(); ++k) {
      if (line[k] != '"') continue;
      if (k + 1 < line.size() && line[k + 1] == '"') {
        ++k;
        continue;
      }
      ++k;
      break;
    }
  }
  return std::min(line.find(',', k), line.size());
}

std::size_t fieldCount(std::string_view line) {
  std::size_t n = 1;
  for (std::size_t at = fieldEnd(line, 0); at < line.size(); at = fieldEnd(line, at + 1)) ++n;
  return n;
}

}  // namespace

std::string_view Csv::field(std::size_t r, int c) const {
  const std::string_view t = rows[r].text;
  std::size_t from = 0;
  for (int k = 0; k < c; ++k) from = fieldEnd(t, from) + 1;
  return t.substr(from, fieldEnd(t, from) - from);
}

std::string Csv::unquoted(std::size_t r, int c) const {
  const std::string_view f = field(r, c);
  if (f.size() < 2 || f.front() != '"' || f.back() != '"') return std::string(f);
  std::string out;
  for (std::size_t k = 1; k + 1 < f.size(); ++k) {
    out += f[k];
    if (f[k] == '"' && k + 2 < f.size() && f[k + 1] == '"') ++k;
  }
  return out;
}

std::optional<double> Csv::number(std::size_t r, int c, bool optional) const {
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

namespace {

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = fieldEnd(line, start);
    out.push_back(line.substr(start, end - start));
    if (end >= line.size()) return out;
    start = end + 1;
  }
}

}  // namespace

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
    const std::size_t fields = fieldCount(line);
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

namespace {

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

}  // namespace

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

}  // namespace impnav::view_detail
