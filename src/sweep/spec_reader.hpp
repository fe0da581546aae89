// What the sweep SPEC needs beyond the one YAML reader (io/yaml_reader.hpp): ranges, lists of
// numbers of any length, and scenarios made from the SPEC, whose errors are placed at the SPEC
// key that made them ("<file>: <key>: <reason> (line L)", impnav::Error).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/io/yaml_reader.hpp"

namespace impnav::sweep_detail {

// [lo, hi] with lo <= hi, or one number (lo = hi).
std::pair<double, double> readRange(const yaml::Reader& r, const yaml::Value& v);
// A non-empty list of finite numbers.
std::vector<double> readNumbers(const yaml::Reader& r, const yaml::Value& v);
// The value of a mapping's key, for keys that are key paths (not checked against a schema).
yaml::Value entryOf(const yaml::Reader& r, const yaml::Value& map, const YAML::Node& key,
                    const YAML::Node& value);

// A scenario error as "KEY: reason" (the key path within the scenario, from Error::key()), without
// the name of the generated text or its line.
std::string scenarioProblem(const Error& e);

// Parses a scenario made from the SPEC; an error names the SPEC key `where` and, when the
// scenario key it names is found in `lines` (a tree of the SPEC), its line.
AnyScenario checkedScenario(const yaml::Reader& r, const std::string& text,
                            const yaml::Value& where, const YAML::Node& lines);

}  // namespace impnav::sweep_detail
