#include "impnav/io/summary_reader.hpp"

#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "impnav/core/error.hpp"

namespace impnav {

nlohmann::json parseSummary(const std::string& json_text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(json_text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not valid JSON: {}", origin, e.what()));
  }
  if (!j.is_object()) throw Error(fmt::format("{}: expected a JSON object", origin));
  return j;
}

std::optional<nlohmann::json> readSummary(const std::filesystem::path& run_dir) {
  const std::filesystem::path file = run_dir / "summary.json";
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(fmt::format("{}: error while reading", file.string()));
  return parseSummary(text, file.string());
}

}  // namespace impnav
