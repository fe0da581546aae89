// Writers of a run's files: trajectory.csv and summary.json (docs/outputs.md).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "impnav/io/scenario.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {

// trajectory.csv as text (header + rows).
template <int N>
std::string trajectoryCsv(const SimResult<N>& result);

// summary.json as a JSON object (contract fields first, then impnav's additions).
template <int N>
nlohmann::ordered_json summaryJson(const Scenario<N>& scenario, const SimResult<N>& result);

// Writes `text` to `file` through a temporary name in the same folder and a rename, so that a
// reader never sees a partial file under the final name. Throws impnav::Error on failure.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

}  // namespace impnav
