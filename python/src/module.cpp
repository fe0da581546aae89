#include <exception>

#include "bindings.hpp"
#include "impnav/core/error.hpp"

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  m.doc() = "impnav's C++ library (robot-arm control with collision avoidance by artificial "
            "impedance); use it through the package `impnav`.";
  m.attr("__version__") = IMPNAV_VERSION;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const impnav::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  impnav::python::bindInspect(m);
  impnav::python::bindController(m);
  impnav::python::bindRun(m);
}
