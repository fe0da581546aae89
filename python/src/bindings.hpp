// The Python module impnav._core (python/impnav/__init__.py re-exports it): one binding file per
// area, each registering its part of the module (docs/python.md).
//
//   inspect.cpp     impnav.inspect, impnav.Arm           (io/inspect.hpp)
//   controller.cpp  impnav.Controller, impnav.Plant      (control/controller.hpp, sim/integrators.hpp)
//   run.cpp         impnav.run, impnav.sweep             (io/run.hpp, sweep/sweep.hpp)
//   scenario_source.cpp  a scenario from a path, YAML text or a dict
//
// Every impnav::Error becomes a ValueError with the message the CLI prints after "impnav: error: ".
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "impnav/sim/scenario.hpp"

namespace impnav::python {

namespace py = pybind11;

// float64, C-contiguous: a numpy array of that kind passes without a copy.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bindInspect(py::module_& m);
void bindController(py::module_& m);
void bindRun(py::module_& m);

// A scenario from a path (str or os.PathLike: loadScenario, the CLI's messages), YAML text (a
// str holding a newline or starting with '{': parseScenario, named "scenario") or a dict (as
// JSON, which is YAML; named "scenario").
AnyScenario scenarioFrom(const py::object& source);

// The text of a YAML source for loaders that take text: nullopt when `source` is a path.
std::optional<std::string> yamlText(const py::object& source);

}  // namespace impnav::python
