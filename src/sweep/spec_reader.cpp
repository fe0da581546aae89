// Reading a sweep SPEC's values (src/sweep/spec_reader.hpp).
#include "spec_reader.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <regex>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "key_path.hpp"
#include "yaml_text.hpp"

namespace impnav::sweep_detail {

void SpecReader::fail(const YAML::Node& where, std::string_view path,
                      std::string_view reason) const {
  fail(where.IsDefined() ? where.Mark() : YAML::Mark::null_mark(), path, reason);
}
void SpecReader::fail(const YAML::Mark& mark, std::string_view path,
                      std::string_view reason) const {
  const std::string line = mark.line >= 0 ? fmt::format(" (line {})", mark.line + 1) : "";
  if (path.empty()) throw Error(fmt::format("{}: {}{}", origin_, reason, line));
  throw Error(fmt::format("{}: {}: {}{}", origin_, path, reason, line));
}

void SpecReader::keys(const YAML::Node& n, const std::string& path,
                      std::initializer_list<std::string_view> allowed) const {
  std::string list;
  for (std::string_view a : allowed) list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
  if (!n.IsMap())
    fail(n, path, fmt::format("expected a mapping with the keys {}, got {}", list, describe(n)));
  std::vector<std::string> seen;
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (!it->first.IsScalar()) fail(it->first, path, "a key must be a plain name");
    const std::string k = it->first.Scalar();
    const std::string kp = path.empty() ? k : path + "." + k;
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      fail(it->first, kp, fmt::format("unknown key; expected one of: {}", list));
    if (std::find(seen.begin(), seen.end(), k) != seen.end())
      fail(it->first, kp, "duplicate key");
    seen.push_back(k);
  }
}

double SpecReader::number(const YAML::Node& n, const std::string& path) const {
  std::optional<double> x;
  if (n.IsScalar() && n.Tag() == "?") x = parseFiniteDouble(n.Scalar());
  if (!x) fail(n, path, fmt::format("must be a finite number, got {}", describe(n)));
  return *x;
}
double SpecReader::positive(const YAML::Node& n, const std::string& path) const {
  const double x = number(n, path);
  if (!(x > 0.0)) fail(n, path, fmt::format("must be a number > 0, got {}", describe(n)));
  return x;
}
double SpecReader::nonnegative(const YAML::Node& n, const std::string& path) const {
  const double x = number(n, path);
  if (!(x >= 0.0)) fail(n, path, fmt::format("must be a number >= 0, got {}", describe(n)));
  return x;
}
long SpecReader::integer(const YAML::Node& n, const std::string& path, long lo, long hi) const {
  std::optional<double> x;
  if (n.IsScalar() && n.Tag() == "?") x = parseFiniteDouble(n.Scalar());
  if (!x || *x != std::floor(*x) || *x < static_cast<double>(lo) ||
      *x > static_cast<double>(hi))
    fail(n, path, fmt::format("must be an integer from {} to {}, got {}", lo, hi, describe(n)));
  return static_cast<long>(*x);
}
std::pair<double, double> SpecReader::range(const YAML::Node& n, const std::string& path) const {
  if (n.IsScalar()) {
    const double x = number(n, path);
    return {x, x};
  }
  if (!n.IsSequence() || n.size() != 2)
    fail(n, path, fmt::format("expected [lo, hi] or one number, got {}", describe(n)));
  const double lo = number(n[0], path + "[0]"), hi = number(n[1], path + "[1]");
  if (lo > hi) fail(n, path, fmt::format("lo must be <= hi, got [{:g}, {:g}]", lo, hi));
  return {lo, hi};
}
std::vector<double> SpecReader::numbers(const YAML::Node& n, const std::string& path) const {
  if (!n.IsSequence() || n.size() == 0)
    fail(n, path, fmt::format("expected a list of numbers, got {}", describe(n)));
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i)
    out.push_back(number(n[i], fmt::format("{}[{}]", path, i)));
  return out;
}

// Removes "<origin>: " in front of a scenario message and its "(line L)" (the line of the
// generated text, meaningless to the user); returns the key path it names, if any.
std::string stripScenarioMessage(const std::string& message, const std::string& origin,
                                 std::string* key) {
  std::string m = message;
  if (m.rfind(origin + ": ", 0) == 0) m.erase(0, origin.size() + 2);
  static const std::regex line(R"( \(line \d+\)$)");
  m = std::regex_replace(m, line, "");
  if (key) {
    const std::size_t colon = m.find(": ");
    *key = colon == std::string::npos ? "" : m.substr(0, colon);
    if (!parsePath(*key)) key->clear();
  }
  return m;
}

// Parses a scenario made from the SPEC; an error names the SPEC key `where` and, when the
// scenario key it names is found in `lines` (a tree of the SPEC), its line.
AnyScenario checkedScenario(const SpecReader& r, const std::string& text, const std::string& where,
                            const YAML::Node& where_node, const YAML::Node& lines) {
  const std::string origin = fmt::format("{}: {}", r.origin(), where);
  try {
    return parseScenario(text, origin);
  } catch (const Error& e) {
    std::string key;
    const std::string m = stripScenarioMessage(e.what(), origin, &key);
    YAML::Mark mark = where_node.IsDefined() ? where_node.Mark() : YAML::Mark::null_mark();
    if (!key.empty() && lines.IsMap()) {
      const YAML::Mark found = deepestMark(lines, *parsePath(key));
      if (found.line >= 0) mark = found;
    }
    r.fail(mark, where, m);
  }
}

}  // namespace impnav::sweep_detail
