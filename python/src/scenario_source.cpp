#include <optional>
#include <string>

#include "bindings.hpp"
#include "impnav/io/scenario.hpp"

namespace impnav::python {

std::optional<std::string> yamlText(const py::object& source) {
  if (py::isinstance<py::dict>(source))
    return py::module_::import("json").attr("dumps")(source).cast<std::string>();
  if (py::isinstance<py::str>(source)) {
    const std::string text = source.cast<std::string>();
    if (text.find('\n') != std::string::npos || (!text.empty() && text.front() == '{')) return text;
    return std::nullopt;
  }
  return std::nullopt;
}

AnyScenario scenarioFrom(const py::object& source) {
  if (const std::optional<std::string> text = yamlText(source)) return parseScenario(*text, "scenario");
  const std::string path = py::str(py::module_::import("os").attr("fspath")(source));
  return loadScenario(path);
}

}  // namespace impnav::python
