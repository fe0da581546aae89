// Reading a sweep SPEC's values (src/sweep/spec_reader.hpp).
#include "spec_reader.hpp"

#include <fmt/format.h>

#include "impnav/io/parse.hpp"
#include "key_path.hpp"

namespace impnav::sweep_detail {

std::pair<double, double> readRange(const yaml::Reader& r, const yaml::Value& v) {
  if (v.node.IsScalar()) {
    const double x = r.number(v);
    return {x, x};
  }
  if (!v.node.IsSequence() || v.node.size() != 2)
    r.fail(v, fmt::format("expected [lo, hi] or one number, got {}", yaml::describe(v.node)));
  const std::vector<yaml::Value> items = r.items(v);
  const double lo = r.number(items[0]), hi = r.number(items[1]);
  if (lo > hi) r.fail(v, fmt::format("lo must be <= hi, got [{:g}, {:g}]", lo, hi));
  return {lo, hi};
}

std::vector<double> readNumbers(const yaml::Reader& r, const yaml::Value& v) {
  if (!v.node.IsSequence() || v.node.size() == 0)
    r.fail(v, fmt::format("expected a list of numbers, got {}", yaml::describe(v.node)));
  std::vector<double> out;
  for (const yaml::Value& x : r.items(v)) out.push_back(r.number(x));
  return out;
}

yaml::Value entryOf(const yaml::Reader& r, const yaml::Value& map, const YAML::Node& key,
                    const YAML::Node& value) {
  if (!key.IsScalar())
    r.fail(key.Mark(), map.path, map.shown,
           fmt::format("a key must be a key path, got {}", yaml::describe(key)));
  const YAML::Mark mark = value.IsNull() || value.Mark().line < 0 ? key.Mark() : value.Mark();
  const std::string& k = key.Scalar();
  return r.child(map, parsePath(k) ? k : printableExcerpt(k), value, mark);
}

std::string scenarioProblem(const Error& e) {
  return e.key().empty() ? e.reason() : fmt::format("{}: {}", e.key(), e.reason());
}

AnyScenario checkedScenario(const yaml::Reader& r, const std::string& text,
                            const yaml::Value& where, const YAML::Node& lines) {
  const std::string origin = fmt::format("{}: {}", r.origin(), where.shown);
  try {
    return parseScenario(text, origin);
  } catch (const Error& e) {
    YAML::Mark mark = where.mark;
    if (const std::optional<Path> key = parsePath(e.key()); key && lines.IsMap()) {
      const YAML::Mark found = deepestMark(lines, *key);
      if (found.line >= 0) mark = found;
    }
    r.fail(mark, where.path, where.shown, scenarioProblem(e));
  }
}

}  // namespace impnav::sweep_detail
