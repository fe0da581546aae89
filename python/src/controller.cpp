// impnav.Controller and impnav.Plant: the control step and the plant of a scenario, one step per
// call, for closed loops written in Python. Controller.step wraps controlStep
// (control/controller.hpp) on the scenario's arm, target, obstacles and controller section;
// Plant.step does what simulate() (sim/simulate.hpp) does between two control steps: the
// actuators' clip, the integrator, the joint stops. Numpy arrays go in and out without copies
// (float64, C-contiguous; anything else is converted once), and nothing on the C++ side of a
// step allocates.
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "bindings.hpp"
#include "impnav/control/controller.hpp"
#include "impnav/core/error.hpp"
#include "impnav/model/arm_terms.hpp"
#include "impnav/sim/integrators.hpp"
#include "impnav/sim/simulate.hpp"  // kMaxJointRate

namespace impnav::python {
namespace {

// The arms the step classes take: the fixed-size ones (chain arms' scenarios are run by run()).
template <class S>
constexpr int fixedDof() {
  if constexpr (std::is_same_v<S, Scenario<2>>) return 2;
  if constexpr (std::is_same_v<S, Scenario<3>>) return 3;
  return 0;
}

// The data of a float64, native-order, C-contiguous 1-D numpy array of n values (writable when
// asked), read straight from the array object: no conversion, no new Python object. nullptr
// for anything else.
double* directData(py::handle h, int n, bool writable) {
  namespace d = py::detail;
  if (!py::isinstance<py::array>(h)) return nullptr;
  const auto* a = d::array_proxy(h.ptr());
  const auto* descr = d::array_descriptor_proxy(a->descr);
  if (a->nd != 1 || a->dimensions[0] != n || descr->type_num != d::npy_api::NPY_DOUBLE_ ||
      descr->byteorder == '>' || !(a->flags & d::npy_api::NPY_ARRAY_C_CONTIGUOUS_) ||
      (writable && !(a->flags & d::npy_api::NPY_ARRAY_WRITEABLE_)))
    return nullptr;
  return reinterpret_cast<double*>(a->data);
}

// A vector argument of n values: a float64 array as it is, anything else (a list, another
// dtype) converted once into `holder`.
const double* input(py::handle h, int n, const char* name, py::object& holder) {
  if (const double* p = directData(h, n, false)) return p;
  DoubleArray a = DoubleArray::ensure(h);
  if (!a || a.ndim() != 1 || a.shape(0) != n)
    throw Error(fmt::format("{}: expected {} values (a 1-D array of numbers)", name, n));
  holder = a;
  return a.data();
}

// The caller's output array, written in place.
double* output(py::handle out, int n) {
  double* p = directData(out, n, true);
  if (!p)
    throw Error(fmt::format("out: expected a writable C-contiguous float64 array of {} values", n));
  return p;
}

template <int N>
py::array_t<double> vectorArray(const Vec<N>& v) {
  py::array_t<double> a(N);
  for (int i = 0; i < N; ++i) a.mutable_at(i) = v[i];
  return a;
}

class StepBase {
 public:
  virtual ~StepBase() = default;
  virtual int dof() const = 0;
};

template <int N>
class ControllerN final : public StepBase {
 public:
  explicit ControllerN(Scenario<N> sc) : sc_(std::move(sc)), model_(buildModel(sc_.arm)) {}
  int dof() const override { return N; }

  void step(const double* q, const double* qd, double t, double dt, double* tau) {
    const Vec<N> qv = Eigen::Map<const Vec<N>>(q);
    const Vec<N> qdv = Eigen::Map<const Vec<N>>(qd);
    last_ = controlStep<N>(model_, sc_.controller, sc_.target, sc_.obstacles, qv, qdv, t, dt,
                           state_, terms_);
    Eigen::Map<Vec<N>> tau_out(tau);
    tau_out = last_.tau;
  }
  void reset() {
    state_ = ControlState<N>{};
    last_ = ControlOutput<N>{};
  }
  const Scenario<N>& scenario() const { return sc_; }
  const ControlOutput<N>& last() const { return last_; }

 private:
  Scenario<N> sc_;
  Model<N> model_;
  ControlState<N> state_;
  ArmTerms<N> terms_;
  ControlOutput<N> last_;
};

template <int N>
class PlantN final : public StepBase {
 public:
  explicit PlantN(Scenario<N> sc) : sc_(std::move(sc)), model_(buildModel(sc_.arm)) { reset(); }
  int dof() const override { return N; }

  // Throws std::runtime_error (RuntimeError), the state left as it was, when the step would
  // leave a state that simulate() ends a run on (status 3): not finite, or a joint rate beyond
  // kMaxJointRate.
  bool step(const double* tau_commanded) {
    const PlantState<N> before = state_;
    const Vec<N> tau = clipTorque(sc_.arm, Vec<N>(Eigen::Map<const Vec<N>>(tau_commanded)));
    // As simulate(): the acceleration at the start of the step from the arm terms at this state.
    computeArmTerms(model_, state_.q, state_.qd, terms_);
    const Vec<N> qdd0 = accelerationFromTerms(model_, terms_, state_.qd, tau);
    integrateFrom(model_, state_, tau, qdd0, sc_.dt, sc_.integrator);
    if (!state_.q.allFinite() || !state_.qd.allFinite() ||
        state_.qd.cwiseAbs().maxCoeff() > kMaxJointRate) {
      state_ = before;
      throw std::runtime_error(fmt::format(
          "step {}, t = {:g} s: the state is no longer finite or a joint rate exceeds {:g} rad/s: "
          "the integration is unstable (dt too large for the gains?)",
          steps_ + 1, static_cast<double>(steps_ + 1) * sc_.dt, kMaxJointRate));
    }
    ++steps_;
    state_.t = static_cast<double>(steps_) * sc_.dt;  // as simulate()'s clock, k dt
    return sc_.joint_stops && applyJointStops(sc_.arm, state_);
  }
  void reset() {
    state_ = PlantState<N>{};
    state_.q = sc_.start_q;
    steps_ = 0;
  }
  const Scenario<N>& scenario() const { return sc_; }
  const PlantState<N>& state() const { return state_; }

 private:
  Scenario<N> sc_;
  Model<N> model_;
  PlantState<N> state_;
  ArmTerms<N> terms_;
  long steps_ = 0;
};

template <template <int> class T>
std::unique_ptr<StepBase> make(const py::object& source, const char* what) {
  AnyScenario any = scenarioFrom(source);
  return std::visit(
      [&](auto& sc) -> std::unique_ptr<StepBase> {
        using S = std::decay_t<decltype(sc)>;
        constexpr int n = fixedDof<S>();
        if constexpr (n == 0) {
          throw Error(fmt::format("{}: {}: only the thesis arms (elbow3, planar2) have a step "
                                  "class yet; impnav.run() runs any scenario", sc.name, what));
        } else {
          return std::make_unique<T<n>>(std::move(sc));
        }
      },
      any);
}

// Calls f with the typed object (ControllerN<2|3> or PlantN<2|3>).
template <template <int> class T, class F>
decltype(auto) with(StepBase& b, F&& f) {
  if (b.dof() == 2) return f(static_cast<T<2>&>(b));
  return f(static_cast<T<3>&>(b));
}

struct Controller {
  std::unique_ptr<StepBase> impl;
};
struct Plant {
  std::unique_ptr<StepBase> impl;
};

}  // namespace

void bindController(py::module_& m) {
  py::class_<Controller>(m, "Controller", R"doc(
The control step of a scenario: its arm, target, obstacles and `controller` section.

source: a scenario file's path, its YAML text, or a dict of the same keys. The thesis arms
(elbow3, planar2). step() carries the controller's memory (trap timer, navigation side) from one
call to the next; reset() forgets it.)doc")
      .def(py::init([](const py::object& source) {
             return Controller{make<ControllerN>(source, "impnav.Controller")};
           }),
           py::arg("source"))
      .def(
          "step",
          [](Controller& c, py::handle q, py::handle qd, double t, double dt,
             py::handle out) -> py::object {
            const int n = c.impl->dof();
            py::object q_holder, qd_holder;
            const double* qp = input(q, n, "q", q_holder);
            const double* qdp = input(qd, n, "qd", qd_holder);
            if (out.is_none()) {
              py::array_t<double> tau(n);
              double* taup = tau.mutable_data();
              with<ControllerN>(*c.impl, [&](auto& ctl) { ctl.step(qp, qdp, t, dt, taup); });
              return tau;
            }
            double* taup = output(out, n);
            with<ControllerN>(*c.impl, [&](auto& ctl) { ctl.step(qp, qdp, t, dt, taup); });
            return py::reinterpret_borrow<py::object>(out);
          },
          py::arg("q"), py::arg("qd"), py::arg("t"), py::arg("dt"), py::arg("out") = py::none(),
          "Joint torques tau [N m] commanded at time t [s] for joints q [rad] and rates qd "
          "[rad/s], sampling period dt [s] (before the actuators clip them). With out (a "
          "float64 array of n values) tau is written there and out is returned.")
      .def("reset", [](Controller& c) { with<ControllerN>(*c.impl, [](auto& ctl) { ctl.reset(); }); },
           "Forget the memory of earlier steps.")
      .def_property_readonly("dof", [](const Controller& c) { return c.impl->dof(); })
      .def_property_readonly("name", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return ctl.scenario().name; });
      })
      .def_property_readonly("dt", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return ctl.scenario().dt; });
      }, "the scenario's simulation.dt [s]")
      .def_property_readonly("duration", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return ctl.scenario().duration; });
      }, "the scenario's simulation.duration [s]")
      .def_property_readonly("start_q", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return vectorArray(ctl.scenario().start_q); });
      }, "the resolved start joints [rad]")
      .def_property_readonly("x", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return vectorArray(ctl.last().x); });
      }, "the tool point of the last step [m]")
      .def_property_readonly("target", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return vectorArray(ctl.last().target); });
      }, "the target point of the last step [m]")
      .def_property_readonly("mode", [](const Controller& c) {
        return with<ControllerN>(*c.impl, [](auto& ctl) { return std::string(toString(ctl.last().mode)); });
      }, "the mode of the last step: impedance, navigation or pd");

  py::class_<Plant>(m, "Plant", R"doc(
The simulated arm of a scenario: its `robot` (with its joint stops unless robot.joint_stops is
false), started at the scenario's start joints, stepped by simulation.dt with
simulation.integrator. step(tau) clips tau to the torque limits as the actuators do, as
`impnav run` does between two control steps.)doc")
      .def(py::init([](const py::object& source) {
             return Plant{make<PlantN>(source, "impnav.Plant")};
           }),
           py::arg("source"))
      .def(
          "step",
          [](Plant& p, py::handle tau) {
            py::object holder;
            const double* taup = input(tau, p.impl->dof(), "tau", holder);
            return with<PlantN>(*p.impl, [&](auto& plant) { return plant.step(taup); });
          },
          py::arg("tau"),
          "Advance one step dt with the commanded torques tau [N m]; returns whether a joint "
          "was put back on its stop.")
      .def("reset", [](Plant& p) { with<PlantN>(*p.impl, [](auto& plant) { plant.reset(); }); },
           "Back to the start joints at rest, t = 0.")
      .def_property_readonly("dof", [](const Plant& p) { return p.impl->dof(); })
      .def_property_readonly("dt", [](const Plant& p) {
        return with<PlantN>(*p.impl, [](auto& plant) { return plant.scenario().dt; });
      }, "simulation.dt [s]")
      .def_property_readonly("q", [](const Plant& p) {
        return with<PlantN>(*p.impl, [](auto& plant) { return vectorArray(plant.state().q); });
      }, "joint angles [rad] (a copy)")
      .def_property_readonly("qd", [](const Plant& p) {
        return with<PlantN>(*p.impl, [](auto& plant) { return vectorArray(plant.state().qd); });
      }, "joint rates [rad/s] (a copy)")
      .def_property_readonly("t", [](const Plant& p) {
        return with<PlantN>(*p.impl, [](auto& plant) { return plant.state().t; });
      }, "time [s]");
}

}  // namespace impnav::python
