// Reading a sweep SPEC's values: every check names the SPEC file, the key and the line, in the
// form "<file>: <key>: <reason> (line L)", thrown as impnav::Error.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "impnav/io/scenario.hpp"

namespace impnav::sweep_detail {

class SpecReader {
 public:
  explicit SpecReader(std::string origin) : origin_(std::move(origin)) {}
  const std::string& origin() const { return origin_; }

  [[noreturn]] void fail(const YAML::Node& where, std::string_view path,
                         std::string_view reason) const;
  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view path,
                         std::string_view reason) const;

  // `n` is a mapping with only the `allowed` keys, each once.
  void keys(const YAML::Node& n, const std::string& path,
            std::initializer_list<std::string_view> allowed) const;

  double number(const YAML::Node& n, const std::string& path) const;       // finite
  double positive(const YAML::Node& n, const std::string& path) const;     // > 0
  double nonnegative(const YAML::Node& n, const std::string& path) const;  // >= 0
  long integer(const YAML::Node& n, const std::string& path, long lo, long hi) const;
  // [lo, hi] with lo <= hi, or one number (lo = hi).
  std::pair<double, double> range(const YAML::Node& n, const std::string& path) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& path) const;  // non-empty

 private:
  std::string origin_;
};

// Removes "<origin>: " in front of a scenario message and its "(line L)" (the line of the
// generated text, meaningless to the user); returns the key path it names, if any.
std::string stripScenarioMessage(const std::string& message, const std::string& origin,
                                 std::string* key = nullptr);

// Parses a scenario made from the SPEC; an error names the SPEC key `where` and, when the
// scenario key it names is found in `lines` (a tree of the SPEC), its line.
AnyScenario checkedScenario(const SpecReader& r, const std::string& text, const std::string& where,
                            const YAML::Node& where_node, const YAML::Node& lines);

}  // namespace impnav::sweep_detail
