// The 3-D view of a run of an arm from a file (view_parts.hpp): the chain read again from the file
// summary.json names, checked against the recorded tool points, its collision shapes in their
// body frames once and every body's pose per kept frame, and the closest points of every link
// shape and obstacle within the repulsion range.
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/geometry/distance.hpp"
#include "impnav/geometry/shapes.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/chain_shapes.hpp"
#include "view_parts.hpp"

namespace impnav::view_detail {
namespace {

std::string textField(const in_json& summary, const fs::path& file, const char* name) {
  const in_json* v = field(summary, name);
  if (!v) return {};
  if (!v->is_string()) badField(file, name, "a string", *v);
  return v->get<std::string>();
}

// The chain of the run: the file summary.json names (robot_file, tool link `tool`), else the
// bundled arm of that name (a run folder moved to where the recorded path does not exist).
Chain runChain(const in_json& summary, const fs::path& summary_file) {
  const std::string robot = textField(summary, summary_file, "robot");
  const std::string file = textField(summary, summary_file, "robot_file");
  ChainOptions options;
  options.tool = textField(summary, summary_file, "tool");
  std::error_code ec;
  try {
    if (!file.empty() && fs::is_regular_file(file, ec)) return loadChainFile(file, options);
    if (isBundledArm(robot)) return loadBundledArm(robot, options);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: robot_file: {}", summary_file.string(), e.what()));
  }
  throw Error(fmt::format("{}: robot_file '{}': no such file (the view reads the arm's "
                          "kinematics and collision shapes from it{})",
                          summary_file.string(), file,
                          fs::path(file).is_relative()
                              ? "; a relative path is relative to the folder the run was made "
                                "in: run impnav view there"
                              : ""));
}

json point(const Vec3& p) { return {position(p.x()), position(p.y()), position(p.z())}; }

// [w, x, y, z], rounded like the positions (1e-5 is ~2e-5 rad: far below a pixel).
json quaternion(const Mat3& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  return {position(q.w()), position(q.x()), position(q.y()), position(q.z())};
}

// A collision shape of the chain in its body frame, as the page draws it.
json linkJson(const ChainShape& s) {
  json j;
  const geometry::LinkShape shape = linkShapeOf(s);
  if (const auto* sp = std::get_if<geometry::Sphere>(&shape)) {
    j["type"] = "sphere";
    j["center"] = point(sp->center);
    j["radius"] = position(sp->radius);
  } else if (const auto* c = std::get_if<geometry::Capsule>(&shape)) {
    j["type"] = "capsule";
    j["from"] = point(c->a);
    j["to"] = point(c->b);
    j["radius"] = position(c->radius);
  } else if (const auto* cy = std::get_if<geometry::Cylinder>(&shape)) {
    j["type"] = "cylinder";
    j["center"] = point(cy->center);
    j["axis"] = point(cy->axis);
    j["height"] = position(cy->height);
    j["radius"] = position(cy->radius);
  } else if (const auto* b = std::get_if<geometry::Box>(&shape)) {
    j["type"] = "box";
    j["center"] = point(b->center);
    j["size"] = point(b->size);
    j["quaternion"] = quaternion(b->rotation);
  }
  j["body"] = s.body;
  j["link"] = s.link;
  return j;
}

Vec3 vec3(const json& a) {
  Vec3 v = Vec3::Zero();
  for (std::size_t i = 0; i < std::min<std::size_t>(a.size(), 3); ++i) v[static_cast<int>(i)] = a[i];
  return v;
}

// An obstacle of the page's shape list as a geometry shape (the closest points); nullopt for a
// type the page does not know. A degenerate shape is an error naming it.
std::optional<geometry::MovingShape> obstacleOf(const json& s, std::size_t index,
                                                const fs::path& summary_file) {
  const std::string type = s.value("type", std::string());
  geometry::MovingShape m;
  if (type == "sphere") {
    m.shape = geometry::Sphere{vec3(s["center"]), s["radius"].get<double>()};
  } else if (type == "box") {
    Mat3 R = Mat3::Identity();
    if (s.contains("quaternion")) {
      const json& q = s["quaternion"];
      R = Eigen::Quaterniond(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                             q[3].get<double>())
              .normalized()
              .toRotationMatrix();
    }
    m.shape = geometry::Box{vec3(s["center"]), vec3(s["size"]), R};
  } else if (type == "capsule") {
    m.shape = geometry::Capsule{vec3(s["from"]), vec3(s["to"]), s["radius"].get<double>()};
  } else if (type == "cylinder") {
    const Vec3 axis = vec3(s["axis"]);
    m.shape = geometry::Cylinder{vec3(s["center"]), axis.norm() > 0.0 ? Vec3(axis.normalized()) : axis,
                                 s["height"].get<double>(), s["radius"].get<double>()};
  } else if (type == "plane") {
    const Vec3 n = vec3(s["normal"]);
    m.shape = geometry::HalfSpace{vec3(s["point"]), n.norm() > 0.0 ? Vec3(n.normalized()) : n};
  } else {
    return std::nullopt;
  }
  try {
    geometry::validate(m.shape, fmt::format("obstacles[{}]", index));
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}", summary_file.string(), e.what()));
  }
  if (s.contains("velocity")) m.velocity = vec3(s["velocity"]);
  return m;
}

}  // namespace

bool isChainRun(const in_json& summary) {
  const in_json* file = field(summary, "robot_file");
  if (file && file->is_string() && !file->get<std::string>().empty()) return true;
  const in_json* robot = field(summary, "robot");
  return robot && robot->is_string() && isBundledArm(robot->get<std::string>());
}

int fillChainArm(const ChainArmInput& in, json& out, json& pairs, int& points) {
  const Csv& csv = in.csv;
  const Chain chain = runChain(in.summary, in.summary_file);
  const int n = chain.dof;
  if (static_cast<int>(in.columns.q.size()) != n)
    throw Error(fmt::format("{}: {} joint columns, but the arm of {} has {} joints: the file "
                            "does not belong to that arm",
                            csv.file.string(), in.columns.q.size(), chain.source, n));
  ChainData data = makeChainData(chain);

  // The bodies that carry a shape, and the base's own shapes (body -1: they never move).
  std::vector<int> bodies;
  std::vector<geometry::LinkShape> local;
  json links = json::array();
  for (const ChainShape& s : chain.shapes) {
    if (s.body >= 0 && std::find(bodies.begin(), bodies.end(), s.body) == bodies.end())
      bodies.push_back(s.body);
    local.push_back(linkShapeOf(s));
    links.push_back(linkJson(s));
  }
  std::sort(bodies.begin(), bodies.end());

  std::vector<geometry::MovingShape> obstacles;
  for (std::size_t i = 0; i < in.obstacles.size(); ++i)
    if (auto o = obstacleOf(in.obstacles[i], i, in.summary_file)) obstacles.push_back(*o);
  const bool field_acts = in.range >= 0.0 && !obstacles.empty() && !chain.shapes.empty();
  std::vector<geometry::Shape> posed(chain.shapes.size());

  json arm = json::array(), pose = json::array();
  double worst = 0.0;
  std::size_t worst_row = 0;
  for (std::size_t r : in.kept) {
    ChainVec q(n);
    for (int i = 0; i < n; ++i) q[i] = *csv.number(r, in.columns.q[static_cast<std::size_t>(i)]);
    chainKinematics(chain, data, q);
    Vec3 x;
    for (int i = 0; i < 3; ++i) x[i] = *csv.number(r, in.columns.tool[static_cast<std::size_t>(i)]);
    if (const double e = (data.tool_p - x).norm(); !(e <= worst)) {
      worst = e;
      worst_row = r;
    }

    // The chain points: the base, each joint origin not on the previous point by construction,
    // the tool point.
    std::vector<Vec3> pts{Vec3::Zero()};
    for (int i = 0; i < n; ++i)
      if (chain.joints[static_cast<std::size_t>(i)].origin.squaredNorm() > 0.0)
        pts.push_back(data.p[static_cast<std::size_t>(i)]);
    pts.push_back(data.tool_p);
    points = static_cast<int>(pts.size());
    for (const Vec3& p : pts)
      for (int i = 0; i < 3; ++i) arm.push_back(position(p[i]));

    for (int b : bodies) {
      const geometry::RigidTransform T = bodyPose(data, b);
      for (int i = 0; i < 3; ++i) pose.push_back(position(T.translation[i]));
      for (const json& c : quaternion(T.rotation)) pose.push_back(c);
    }

    // Closest points of every link shape and obstacle within the range (the field acts there).
    json pair = json::array();
    if (field_acts) {
      poseChainShapes(chain, data, local, posed);
      for (const geometry::MovingShape& o : obstacles) {
        const geometry::Shape obstacle = geometry::shapeAt(o, in.t[r]);
        for (const geometry::Shape& link : posed) {
          const geometry::DistanceResult d = geometry::signedDistance(link, obstacle);
          if (!(d.distance <= in.range) || !d.point_a.allFinite() || !d.point_b.allFinite())
            continue;
          for (const Vec3* p : {&d.point_a, &d.point_b})
            for (int i = 0; i < 3; ++i) pair.push_back(position((*p)[i]));
        }
      }
    }
    pairs.push_back(std::move(pair));
  }
  if (!(worst <= kFkTolerance))
    throw Error(fmt::format("{}:{}: the recorded joint positions do not give the recorded tool "
                            "point on the arm of {} (off by {:.3g} m): the file does not belong "
                            "to that arm",
                            csv.file.string(), csv.rows[worst_row].line, chain.source, worst));

  out["points"] = points;
  out["arm"] = std::move(arm);
  out["links"] = std::move(links);
  json body_list = json::array();
  for (int b : bodies) body_list.push_back(b);
  out["link_bodies"] = std::move(body_list);
  out["body_pose"] = std::move(pose);
  return static_cast<int>(chain.shapes.size());
}

}  // namespace impnav::view_detail
