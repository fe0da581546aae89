// Loading a scenario: one YAML file of docs/scenario-format.md, read, validated and resolved into
// the plain data of sim/scenario.hpp.
//
// Everything is checked at load time (types, domains, unknown keys, dimensions, reachability of
// the start and the target, joint limits, obstacles covering the start or the target); an error
// throws impnav::Error with "FILE: KEY: reason". A loaded Scenario can always start.
#pragma once

#include <filesystem>
#include <string>

#include "impnav/sim/scenario.hpp"  // the Scenario it fills

namespace impnav {

// Loads and validates one file. Throws impnav::Error("<file>: <key>: <reason>").
AnyScenario loadScenario(const std::filesystem::path& file);

// The text of a scenario file, with loadScenario's checks (a regular file, not a folder, FIFO or
// device; at most the size limit). Throws impnav::Error("<file>: <reason>"). For the sweep's
// `base:` file.
std::string readScenarioFile(const std::filesystem::path& file);

// Same, from YAML text; `origin` names it in messages (and gives the default name).
AnyScenario parseScenario(const std::string& yaml_text, const std::string& origin);

}  // namespace impnav
