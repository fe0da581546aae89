// impnav.inspect and impnav.Arm: one state of an arm's plant, computed by the library function
// behind `impnav inspect` (io/inspect.hpp), returned as numpy arrays under the CLI's keys.
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/inspect.hpp"

namespace impnav::python {
namespace {

// A 1-D vector argument, or zeros of `n` when None.
std::vector<double> values(const py::object& v, const char* name, int n) {
  if (v.is_none()) return std::vector<double>(static_cast<std::size_t>(n), 0.0);
  const DoubleArray a = DoubleArray::ensure(v);
  if (!a) throw Error(fmt::format("--{}: expected numbers", name));
  if (a.ndim() != 1) throw Error(fmt::format("--{}: expected a 1-D array, got {} dimensions", name, a.ndim()));
  return std::vector<double>(a.data(), a.data() + a.size());
}

py::dict toDict(const InspectResult& r) {
  py::dict d;
  d["x"] = r.x;
  d["J"] = r.J;
  d["Jdot_qd"] = r.Jdot_qd;
  d["M"] = r.M;
  d["bias"] = r.bias;
  d["qdd"] = r.qdd;
  if (r.has_frame) {
    d["R"] = Eigen::MatrixXd(r.R);
    d["Jr"] = r.Jr;
  }
  return d;
}

InspectArm loadArm(const std::string& robot, const std::optional<std::string>& tool,
                   const py::object& gravity, double payload, double viscous, double coulomb) {
  InspectArmOptions o;
  o.robot = robot;
  o.tool = tool.value_or("");
  if (!gravity.is_none()) o.gravity = values(gravity, "gravity", 0);
  o.payload = payload;
  o.viscous = viscous;
  o.coulomb = coulomb;
  return InspectArm::load(o);
}

py::dict inspectState(const InspectArm& arm, const py::object& q, const py::object& qd,
                      const py::object& tau) {
  if (q.is_none()) throw Error("--q is required (or use --batch)");
  const std::vector<double> qv = values(q, "q", arm.dof());
  arm.checkCount(qv.size(), "q");
  const std::vector<double> qdv = values(qd, "qd", arm.dof());
  arm.checkCount(qdv.size(), "qd");
  const std::vector<double> tauv = values(tau, "tau", arm.dof());
  return toDict(arm.inspect(qv, qdv, tauv));
}

// One entry of the dict (an owned object: the dict is a temporary).
py::object field(const py::dict& d, const char* key) { return d[key]; }

}  // namespace

void bindInspect(py::module_& m) {
  py::class_<InspectArm>(m, "Arm", R"doc(
An arm's plant: kinematics and dynamics of one state at a time.

robot: "elbow3" or "planar2" (the thesis arms), "panda" or "ur5e" (bundled arms), or the path of
a URDF / MJCF file. tool: arms from files only, the tool link (default: the end link). gravity
[m/s^2]: 3 values (2 in the plane for planar2); default (0, 0, -9.81). payload [kg] is a point
mass at the tool point; viscous [N m s/rad] and coulomb [N m] set every joint's friction.
Bad input raises ValueError with the message `impnav inspect` prints.)doc")
      .def(py::init([](const std::string& robot, const std::optional<std::string>& tool,
                       const py::object& gravity, double payload, double viscous, double coulomb) {
             return loadArm(robot, tool, gravity, payload, viscous, coulomb);
           }),
           py::arg("robot"), py::kw_only(), py::arg("tool") = py::none(),
           py::arg("gravity") = py::none(), py::arg("payload") = 0.0, py::arg("viscous") = 0.0,
           py::arg("coulomb") = 0.0)
      .def_property_readonly("robot", &InspectArm::robot, "the name or file it was loaded from")
      .def_property_readonly("dof", &InspectArm::dof, "number of joints n")
      .def_property_readonly("dim", &InspectArm::dim,
                             "coordinates of the tool point: 2 (planar2) or 3")
      .def_property_readonly("is_chain", &InspectArm::isChain,
                             "a bundled arm or an arm from a file (has R and Jr)")
      .def("inspect", &inspectState, py::arg("q"), py::arg("qd") = py::none(),
           py::arg("tau") = py::none(),
           "The state as `impnav inspect` reports it: a dict of numpy arrays x (d), J (d x n), "
           "Jdot_qd (d), M (n x n), bias (n), qdd (n), and for chain arms R (3 x 3) and Jr "
           "(3 x n). qd and tau default to zeros.")
      .def("position", [](const InspectArm& a, const py::object& q) {
             return field(inspectState(a, q, py::none(), py::none()), "x");
           }, py::arg("q"), "tool point x(q) [m]")
      .def("jacobian", [](const InspectArm& a, const py::object& q) {
             return field(inspectState(a, q, py::none(), py::none()), "J");
           }, py::arg("q"), "tool-point Jacobian J(q) (d x n) [m/rad]")
      .def("mass_matrix", [](const InspectArm& a, const py::object& q) {
             return field(inspectState(a, q, py::none(), py::none()), "M");
           }, py::arg("q"), "joint-space mass matrix M(q) (n x n) [kg m^2]")
      .def("bias", [](const InspectArm& a, const py::object& q, const py::object& qd) {
             return field(inspectState(a, q, qd, py::none()), "bias");
           }, py::arg("q"), py::arg("qd") = py::none(), "C(q, qd) qd + G(q) [N m]")
      .def("forward_dynamics",
           [](const InspectArm& a, const py::object& q, const py::object& qd, const py::object& tau) {
             return field(inspectState(a, q, qd, tau), "qdd");
           }, py::arg("q"), py::arg("qd") = py::none(), py::arg("tau") = py::none(),
           "qdd = M^-1 (tau - bias - friction) [rad/s^2]");

  m.def("inspect",
        [](const std::string& robot, const py::object& q, const py::object& qd,
           const py::object& tau, const py::object& gravity, const std::optional<std::string>& tool,
           double payload, double viscous, double coulomb) {
          const InspectArm arm = loadArm(robot, tool, gravity, payload, viscous, coulomb);
          return inspectState(arm, q, qd, tau);
        },
        py::arg("robot"), py::arg("q"), py::arg("qd") = py::none(), py::arg("tau") = py::none(),
        py::arg("gravity") = py::none(), py::arg("tool") = py::none(), py::kw_only(),
        py::arg("payload") = 0.0, py::arg("viscous") = 0.0, py::arg("coulomb") = 0.0,
        "`impnav inspect` from Python: Arm(robot, ...).inspect(q, qd, tau), a dict of numpy "
        "arrays under the CLI's keys.");
}

}  // namespace impnav::python
