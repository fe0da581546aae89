// What the pictures need of a run: summary.json (any field may be missing) and the CSV scan.
#include "plot_parts.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/summary_reader.hpp"

namespace impnav::plot {

namespace {

using json = nlohmann::json;

double number(const json& v, const std::string& where, const std::string& field) {
  if (!v.is_number())
    throw Error(fmt::format("{}: field '{}': expected a number, got {}", where, field,
                            v.dump().substr(0, 60)));
  const double d = v.get<double>();
  if (!std::isfinite(d))
    throw Error(fmt::format("{}: field '{}': not a finite number", where, field));
  return d;
}

std::vector<double> numbers(const json& v, const std::string& where, const std::string& field,
                            bool null_is_inf = false) {
  if (!v.is_array())
    throw Error(fmt::format("{}: field '{}': expected an array of numbers, got {}", where, field,
                            v.dump().substr(0, 60)));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (null_is_inf && v[i].is_null()) {
      out.push_back(kInf);
      continue;
    }
    out.push_back(number(v[i], where, fmt::format("{}[{}]", field, i)));
  }
  return out;
}

Vec3 point(const std::vector<double>& v, const std::string& where = "",
           const std::string& field = "") {
  if (v.size() != 3)
    throw Error(fmt::format("{}: field '{}': expected 3 coordinates", where, field));
  return Vec3(v[0], v[1], v[2]);
}

Vec3 point3(const json& o, const char* key, const std::string& where, const std::string& f) {
  const std::string field = f + "." + key;
  if (!o.contains(key)) throw Error(fmt::format("{}: field '{}': missing", where, field));
  return point(numbers(o[key], where, field), where, field);
}

Vec3 unit3(const json& o, const char* key, const std::string& where, const std::string& f) {
  const Vec3 v = point3(o, key, where, f);
  if (!(v.norm() > 0.0)) throw Error(fmt::format("{}: field '{}.{}': zero vector", where, f, key));
  return v.normalized();
}

// An obstacle of summary.json with a `shape` other than a sphere (docs/outputs.md): into
// m.solids; false for a sphere (read as before) and a shape the pictures do not know (skipped,
// true).
bool readSolid(const json& o, const std::string& where, const std::string& f, RunMeta& m) {
  const auto kind = o.find("shape");
  if (kind == o.end() || !kind->is_string() || *kind == "sphere") return false;
  const std::string k = kind->get<std::string>();
  SolidObstacle solid;
  if (k == "box") {
    geometry::Box b;
    b.center = point3(o, "center", where, f);
    b.size = point3(o, "size", where, f);
    if (auto q = o.find("orientation"); q != o.end() && q->is_object() && q->contains("quaternion")) {
      const std::vector<double> w = numbers((*q)["quaternion"], where, f + ".orientation.quaternion");
      if (w.size() != 4) throw Error(fmt::format("{}: field '{}.orientation.quaternion': expected [w, x, y, z]", where, f));
      b.rotation = Eigen::Quaterniond(w[0], w[1], w[2], w[3]).normalized().toRotationMatrix();
    }
    solid.shape.shape = b;
  } else if (k == "capsule") {
    solid.shape.shape = geometry::Capsule{point3(o, "from", where, f), point3(o, "to", where, f),
                                          number(o.value("radius", json()), where, f + ".radius")};
  } else if (k == "cylinder") {
    geometry::Cylinder c;
    c.center = point3(o, "center", where, f);
    c.axis = unit3(o, "axis", where, f);
    c.height = number(o.value("height", json()), where, f + ".height");
    c.radius = number(o.value("radius", json()), where, f + ".radius");
    solid.shape.shape = c;
  } else if (k == "plane") {
    solid.shape.shape = geometry::HalfSpace{point3(o, "point", where, f), unit3(o, "normal", where, f)};
  } else {
    return true;  // a shape this version does not draw
  }
  if (o.contains("velocity") && !o["velocity"].is_null())
    solid.shape.velocity = point3(o, "velocity", where, f);
  m.solids.push_back(solid);
  return true;
}

}  // namespace

RunMeta readMeta(const fs::path& run_dir) {
  RunMeta m;
  m.dir = run_dir;
  m.name = run_dir.filename().string();
  if (m.name.empty() || m.name == ".") m.name = fs::absolute(run_dir).lexically_normal()
                                                    .parent_path().filename().string();
  const std::string where = (run_dir / "summary.json").string();
  const std::optional<json> summary = readSummary(run_dir);
  if (!summary) return m;  // pictures from the CSV alone
  const json& s = *summary;
  m.has_summary = true;
  if (auto it = s.find("scenario"); it != s.end() && it->is_string()) m.name = it->get<std::string>();
  if (auto it = s.find("obstacles"); it != s.end() && !it->is_null()) {
    if (!it->is_array())
      throw Error(fmt::format("{}: field 'obstacles': expected an array", where));
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& o = (*it)[i];
      const std::string f = fmt::format("obstacles[{}]", i);
      if (o.is_object() && readSolid(o, where, f, m)) continue;
      if (!o.is_object() || !o.contains("center") || !o.contains("radius"))
        throw Error(fmt::format("{}: field '{}': expected {{\"center\": [...], \"radius\": r}}",
                                where, f));
      const std::vector<double> c = numbers(o["center"], where, f + ".center");
      if (c.size() < 2 || c.size() > 3)
        throw Error(fmt::format("{}: field '{}.center': expected 2 or 3 coordinates", where, f));
      ObstacleShape shape;
      for (std::size_t d = 0; d < c.size(); ++d) shape.center[d] = c[d];
      shape.radius = number(o["radius"], where, f + ".radius");
      m.obstacles.push_back(shape);
      if (c.size() == 3 && o.contains("velocity") && !o["velocity"].is_null()) {  // moving
        geometry::MovingShape moving{geometry::Sphere{point(c), shape.radius},
                                     point(numbers(o["velocity"], where, f + ".velocity"), where,
                                           f + ".velocity")};
        if (moving.velocity != Vec3::Zero()) m.solids.push_back({moving, true});
      }
    }
  }
  if (auto it = s.find("joint_limits"); it != s.end() && !it->is_null()) {
    if (!it->is_array()) throw Error(fmt::format("{}: field 'joint_limits': expected an array", where));
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::vector<double> l = numbers((*it)[i], where, fmt::format("joint_limits[{}]", i));
      if (l.size() != 2)
        throw Error(fmt::format("{}: field 'joint_limits[{}]': expected [min, max]", where, i));
      m.joint_limits.push_back({l[0], l[1]});
    }
  }
  if (auto it = s.find("torque_limits"); it != s.end() && !it->is_null())
    m.torque_limits = numbers(*it, where, "torque_limits", true);
  if (auto c = s.find("controller"); c != s.end() && c->is_object()) {
    if (auto r = c->find("repulsion"); r != c->end() && r->is_object()) {
      if (auto range = r->find("range"); range != r->end() && !range->is_null())
        m.sense_range = number(*range, where, "controller.repulsion.range");
    }
  }
  if (auto it = s.find("reached"); it != s.end() && it->is_boolean()) m.reached = it->get<bool>();
  if (auto it = s.find("time_to_reach"); it != s.end() && !it->is_null())
    m.time_to_reach = number(*it, where, "time_to_reach");
  if (auto it = s.find("final_error"); it != s.end() && !it->is_null())
    m.final_error = number(*it, where, "final_error");
  if (auto it = s.find("start"); it != s.end() && !it->is_null())
    m.start = numbers(*it, where, "start");
  if (auto it = s.find("robot_file"); it != s.end() && it->is_string())
    m.robot_file = it->get<std::string>();
  if (auto it = s.find("tool"); it != s.end() && it->is_string()) m.tool = it->get<std::string>();
  if (auto it = s.find("error"); it != s.end() && !it->is_null()) {
    if (it->is_object()) {
      if (auto r = it->find("reason"); r != it->end() && r->is_string())
        m.error_reason = r->get<std::string>();
      if (auto t = it->find("time"); t != it->end() && t->is_number())
        m.error_time = t->get<double>();
    } else if (it->is_string()) {
      m.error_reason = it->get<std::string>();
    }
    if (m.error_reason.empty()) m.error_reason = "error";
  }
  return m;
}

std::string csvName(const fs::path& file, const fs::path& from_dir) {
  std::error_code ec;
  fs::path rel = fs::relative(file, from_dir, ec);
  if (ec || rel.empty()) rel = fs::absolute(file);
  return rel.generic_string();
}

RunPlot loadRun(const fs::path& dir, const fs::path& script_dir, const std::string& var,
                const std::string& label) {
  RunPlot r;
  r.meta = readMeta(dir);
  r.scan = scanTrajectory(dir / "trajectory.csv", r.meta.sense_range);
  r.data = csvName(dir / "trajectory.csv", script_dir);
  r.var = var;
  r.label = label.empty() ? r.meta.name : label;
  r.every = std::max<std::size_t>(1, (r.scan.rows + kMaxPointsPerCurve - 1) / kMaxPointsPerCurve);
  r.sensed_every = std::max<std::size_t>(1, r.scan.sensed_in_range / kSensedMarks);
  return r;
}

}  // namespace impnav::plot
