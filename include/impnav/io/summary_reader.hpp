// The one reader of a run's summary.json (written by io/outputs.hpp, format in docs/outputs.md),
// for the pictures, the report and the checks.
//
// Reading is lenient about the fields (each user picks what it needs and checks it), strict about
// the file: it must be JSON and an object, else impnav::Error("FILE: not valid JSON: ...") or
// ("FILE: expected a JSON object").
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace impnav {

// RUN_DIR/summary.json, or nullopt when there is none (the run did not get that far).
std::optional<nlohmann::json> readSummary(const std::filesystem::path& run_dir);

// The same from text; `origin` names it in messages.
nlohmann::json parseSummary(const std::string& json_text, const std::string& origin);

}  // namespace impnav
