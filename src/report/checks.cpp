#include "impnav/report/checks.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/summary_reader.hpp"

namespace impnav {

using json = nlohmann::json;

struct SummarySet::Impl {
  struct Entry {
    json summary;
    std::string origin;
  };
  std::map<std::string, Entry> runs;
};

namespace {

// A parsed metric: an optional reduction over a path of fields and indices.
struct Step {
  std::string field;  // empty for an index
  std::size_t index = 0;
};
struct Metric {
  std::string reduction;  // "", max, min, maxabs, sum
  std::vector<Step> path;
};

bool identStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool identChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

Metric parseMetric(const std::string& text) {
  auto bad = [&](const std::string& why) -> Error {
    return Error(fmt::format("metric '{}': {} (expected e.g. reached, max_abs_torque[2], "
                             "flags_count.rescaled or max(max_abs_torque))", text, why));
  };
  Metric m;
  std::string s = text;
  while (!s.empty() && s.back() == ' ') s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(0, 1);
  if (s.empty()) throw bad("empty");
  const std::size_t paren = s.find('(');
  if (paren != std::string::npos) {
    m.reduction = s.substr(0, paren);
    if (m.reduction != "max" && m.reduction != "min" && m.reduction != "maxabs" &&
        m.reduction != "sum")
      throw bad(fmt::format("unknown reduction '{}' (max, min, maxabs, sum)", m.reduction));
    if (s.back() != ')') throw bad("missing ')'");
    s = s.substr(paren + 1, s.size() - paren - 2);
  }
  std::size_t i = 0;
  bool expect_field = true;
  while (i < s.size()) {
    if (expect_field) {
      if (!identStart(s[i])) throw bad(fmt::format("a field name was expected at '{}'",
                                                   s.substr(i)));
      std::size_t j = i;
      while (j < s.size() && identChar(s[j])) ++j;
      m.path.push_back({s.substr(i, j - i), 0});
      i = j;
      expect_field = false;
    } else if (s[i] == '.') {
      ++i;
      expect_field = true;
    } else if (s[i] == '[') {
      std::size_t j = i + 1;
      while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
      if (j == i + 1 || j >= s.size() || s[j] != ']')
        throw bad("an index must be a number in brackets, 0-based: [0], [1], ...");
      if (j - i - 1 > 6) throw bad("index too large");
      m.path.push_back({"", static_cast<std::size_t>(std::stoul(s.substr(i + 1, j - i - 1)))});
      i = j + 1;
    } else {
      throw bad(fmt::format("unexpected '{}'", s.substr(i)));
    }
  }
  if (expect_field) throw bad("ends where a field name was expected");
  return m;
}

std::string shortJson(const json& v) {
  std::string s = v.dump();
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

std::string showNumber(double d) { return fmt::format("{:.6g}", d); }

std::string showValue(const json& v) {
  if (v.is_number()) return showNumber(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_null()) return "null";
  if (v.is_string()) return fmt::format("\"{}\"", v.get<std::string>());
  if (v.is_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i)
      out += (i ? ", " : "") + showValue(v[i]);
    return out + "]";
  }
  return shortJson(v);
}

// Why a field is null, where the output contract says.
std::string nullHint(const std::string& field) {
  if (field == "time_to_reach") return " (the run never reached the target)";
  if (field == "min_clearance") return " (the scene has no obstacles)";
  if (field == "max_path_deviation" || field == "overshoot") return " (the target moves)";
  if (field == "max_tracking_error_last_period") return " (the target does not move)";
  return "";
}

struct Value {
  json v;
  std::string null_text;  // why it is null, for the report
};

Value lookup(const SummarySet::Impl::Entry& entry, const std::string& run,
             const std::string& text, bool allow_array = false) {
  const Metric m = parseMetric(text);
  const json* cur = &entry.summary;
  std::string where;
  for (const Step& step : m.path) {
    if (cur->is_null()) return {json(nullptr), fmt::format("{} is null", where)};
    if (!step.field.empty()) {
      if (!cur->is_object())
        throw Error(fmt::format("{}: metric '{}': {} is {}, not an object with field '{}'",
                                entry.origin, text, where, shortJson(*cur), step.field));
      const auto it = cur->find(step.field);
      if (it == cur->end()) {
        std::string fields;
        for (auto f = cur->begin(); f != cur->end(); ++f)
          fields += fmt::format("{}{}", fields.empty() ? "" : ", ", f.key());
        throw Error(fmt::format("{}: metric '{}': '{}' is not a field of {} (run '{}'; fields: "
                                "{})", entry.origin, text, step.field,
                                where.empty() ? "the summary" : where, run, fields));
      }
      where += (where.empty() ? "" : ".") + step.field;
      cur = &*it;
    } else {
      if (!cur->is_array())
        throw Error(fmt::format("{}: metric '{}': {} is {}, not an array to index", entry.origin,
                                text, where, shortJson(*cur)));
      if (step.index >= cur->size())
        throw Error(fmt::format("{}: metric '{}': index [{}] is out of range: {} has {} "
                                "elements (indices are 0-based)", entry.origin, text, step.index,
                                where, cur->size()));
      where += fmt::format("[{}]", step.index);
      cur = &(*cur)[step.index];
    }
  }
  if (cur->is_null()) return {json(nullptr), fmt::format("{} is null{}", where,
                                                         m.path.size() == 1 ? nullHint(where)
                                                                            : "")};
  if (m.reduction.empty()) {
    if (!allow_array && (cur->is_array() || cur->is_object()))
      throw Error(fmt::format("{}: metric '{}' is {}: pick an element ({}[0]) or a reduction "
                              "(max({}))", entry.origin, text, shortJson(*cur), text, text));
    return {*cur, ""};
  }
  if (!cur->is_array() || cur->empty())
    throw Error(fmt::format("{}: metric '{}': {}(...) needs a non-empty array of numbers, got {}",
                            entry.origin, text, m.reduction, shortJson(*cur)));
  double acc = m.reduction == "max" || m.reduction == "maxabs" ? -INFINITY
               : m.reduction == "min"                          ? INFINITY
                                                               : 0.0;
  for (std::size_t i = 0; i < cur->size(); ++i) {
    const json& e = (*cur)[i];
    if (e.is_null()) return {json(nullptr), fmt::format("{}[{}] is null", where, i)};
    if (!e.is_number())
      throw Error(fmt::format("{}: metric '{}': {}[{}] is {}, not a number", entry.origin, text,
                              where, i, shortJson(e)));
    const double d = e.get<double>();
    if (m.reduction == "max") acc = std::max(acc, d);
    else if (m.reduction == "min") acc = std::min(acc, d);
    else if (m.reduction == "maxabs") acc = std::max(acc, std::abs(d));
    else acc += d;
  }
  return {json(acc), ""};
}

enum class Type { number, boolean, string, null };

Type typeOf(const json& v) {
  if (v.is_number()) return Type::number;
  if (v.is_boolean()) return Type::boolean;
  if (v.is_string()) return Type::string;
  return Type::null;
}

const char* typeName(Type t) {
  switch (t) {
    case Type::number: return "a number";
    case Type::boolean: return "true/false";
    case Type::string: return "a string";
    case Type::null: return "null";
  }
  return "?";
}

bool compare(const json& a, const std::string& op, const json& b) {
  if (a.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (op == "==") return x == y;
    if (op == "!=") return x != y;
    if (op == "<") return x < y;
    if (op == "<=") return x <= y;
    if (op == ">") return x > y;
    return x >= y;
  }
  const bool eq = a == b;
  return op == "==" ? eq : !eq;
}

}  // namespace

SummarySet::SummarySet() : impl_(std::make_unique<Impl>()) {}
SummarySet::~SummarySet() = default;
SummarySet::SummarySet(SummarySet&&) noexcept = default;
SummarySet& SummarySet::operator=(SummarySet&&) noexcept = default;

void SummarySet::load(const std::string& run, const std::filesystem::path& run_dir) {
  std::optional<json> j = readSummary(run_dir);
  if (!j) return;
  impl_->runs[run] = {std::move(*j), (run_dir / "summary.json").string()};
}

void SummarySet::add(const std::string& run, const std::string& json_text,
                     const std::string& origin) {
  impl_->runs[run] = {parseSummary(json_text, origin), origin};
}

bool SummarySet::contains(const std::string& run) const { return impl_->runs.count(run) > 0; }

std::string SummarySet::origin(const std::string& run) const {
  const auto it = impl_->runs.find(run);
  return it == impl_->runs.end() ? "" : it->second.origin;
}

std::string SummarySet::show(const std::string& run, const std::string& metric) const {
  const auto it = impl_->runs.find(run);
  if (it == impl_->runs.end()) return "no summary";
  return showValue(lookup(it->second, run, metric, true).v);
}

void validateMetric(const std::string& metric) { (void)parseMetric(metric); }

CheckResult evaluateCheck(const Check& check, const SummarySet& summaries,
                          const std::string& context) {
  CheckResult r;
  r.check = check;
  const std::string ctx = context.empty() ? "" : context + ": ";
  const CheckValue& want = check.value;

  // What it is compared with.
  json expected;
  std::string expected_text;
  std::string expected_null;  // the reference is null: the check fails
  switch (want.kind) {
    case CheckValue::Kind::number: expected = want.number; break;
    case CheckValue::Kind::boolean: expected = want.boolean; break;
    case CheckValue::Kind::string: expected = want.text; break;
    case CheckValue::Kind::null: expected = nullptr; break;
    case CheckValue::Kind::metric: {
      const auto it = summaries.impl().runs.find(want.run);
      const std::string ref = fmt::format("{}: {}", want.run, want.text);
      if (it == summaries.impl().runs.end()) {
        expected_null = fmt::format("{} has no summary.json (it did not run)", want.run);
        expected_text = ref;
        break;
      }
      Value v;
      try {
        v = lookup(it->second, want.run, want.text);
      } catch (const Error& e) {
        throw Error(ctx + e.what());
      }
      if (v.v.is_null()) {
        expected_null = fmt::format("{}: {}", want.run, v.null_text);
        expected_text = ref;
        break;
      }
      if (v.v.is_number()) {
        expected = want.scale * v.v.get<double>();
        expected_text = want.scale == 1.0
                            ? fmt::format("{} (= {})", showNumber(expected.get<double>()), ref)
                            : fmt::format("{} (= {} × {})", showNumber(expected.get<double>()),
                                          showNumber(want.scale), ref);
      } else {
        if (want.scale != 1.0)
          throw Error(fmt::format("{}{}: a scale needs a number, {} is {}", ctx,
                                  summaries.origin(want.run), ref, showValue(v.v)));
        expected = v.v;
        expected_text = fmt::format("{} (= {})", showValue(v.v), ref);
      }
      break;
    }
  }
  if (expected_text.empty()) expected_text = showValue(expected);
  r.expected = fmt::format("{} {}", check.op, expected_text);

  const auto it = summaries.impl().runs.find(check.run);
  if (it == summaries.impl().runs.end()) {
    r.actual = "no summary";
    r.message = fmt::format("{} has no summary.json (it did not run)", check.run);
    return r;
  }
  Value actual;
  try {
    actual = lookup(it->second, check.run, check.metric);
  } catch (const Error& e) {
    throw Error(ctx + e.what());
  }
  r.actual = showValue(actual.v);
  if (!expected_null.empty()) {
    r.message = fmt::format("{} = {}, but the reference is missing: {}", check.metric, r.actual,
                            expected_null);
    return r;
  }
  const bool ordering = check.op != "==" && check.op != "!=";
  if (actual.v.is_null() || expected.is_null()) {
    if (ordering) {  // only a null actual gets here: the literal of an ordering is a number
      r.message = fmt::format("{}, expected {} {}", actual.null_text, check.op, expected_text);
    } else if (actual.v.is_null() && expected.is_null()) {
      r.passed = check.op == "==";
      r.message = r.passed ? fmt::format("{}, as expected", actual.null_text)
                           : fmt::format("{}, expected a value", actual.null_text);
    } else if (actual.v.is_null()) {
      r.passed = check.op == "!=";
      r.message = r.passed ? fmt::format("{} (!= {})", actual.null_text, expected_text)
                           : fmt::format("{}, expected {}", actual.null_text, expected_text);
    } else {
      r.passed = check.op == "!=";
      r.message = fmt::format("{} = {}{}", check.metric, r.actual,
                              r.passed ? " (not null)" : ", expected null");
    }
    return r;
  }
  const Type ta = typeOf(actual.v), tb = typeOf(expected);
  if (ta != tb)
    throw Error(fmt::format("{}{}: metric '{}' is {} ({}), but the check compares it with {} "
                            "({})", ctx, it->second.origin, check.metric, typeName(ta), r.actual,
                            typeName(tb), expected_text));
  if (ordering && ta != Type::number)
    throw Error(fmt::format("{}{}: metric '{}' is {}: '{}' compares numbers only", ctx,
                            it->second.origin, check.metric, typeName(ta), check.op));
  r.passed = compare(actual.v, check.op, expected);
  r.message = r.passed ? fmt::format("{} = {} {} {}", check.metric, r.actual, check.op,
                                     expected_text)
                       : fmt::format("{} = {}, expected {} {}", check.metric, r.actual, check.op,
                                     expected_text);
  return r;
}

std::vector<CheckResult> evaluateChecks(const FigureSpec& figure, const SummarySet& summaries) {
  std::vector<CheckResult> out;
  for (std::size_t i = 0; i < figure.checks.size(); ++i)
    out.push_back(evaluateCheck(figure.checks[i], summaries,
                                fmt::format("figure {}: checks[{}]", figure.id, i)));
  return out;
}

}  // namespace impnav
