// Writers of a run's files: trajectory.csv and summary.json (docs/outputs.md).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "impnav/io/atomic_file.hpp"  // writeFileAtomically, for the writers of these files
#include "impnav/io/scenario.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {

// trajectory.csv as text (header + rows).
template <int N>
std::string trajectoryCsv(const SimResult<N>& result);

// summary.json as a JSON object (contract fields first, then impnav's additions).
template <int N>
nlohmann::ordered_json summaryJson(const Scenario<N>& scenario, const SimResult<N>& result);

}  // namespace impnav
