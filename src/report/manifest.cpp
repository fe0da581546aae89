#include "impnav/report/manifest.hpp"

#include <algorithm>
#include <cctype>
#include <set>
#include <utility>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/io/yaml_reader.hpp"
#include "impnav/report/checks.hpp"

namespace impnav {
namespace {

using yaml::Map;
using yaml::Reader;
using yaml::Value;

constexpr std::uintmax_t kMaxManifestBytes = 4u << 20;

bool isName(const std::string& s) {
  if (s.empty() || s.size() > 100) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return s != "." && s != "..";
}

// A YAML scalar as a literal: true/false, null, a finite number, else a string. Quoted scalars
// are always strings.
CheckValue literal(const Reader& r, const Value& at) {
  const YAML::Node& n = at.node;
  CheckValue v;
  if (n.IsNull()) {
    v.kind = CheckValue::Kind::null;
    return v;
  }
  if (!n.IsScalar())
    r.fail(at, fmt::format("expected a number, true, false, null, a string or "
                           "{{run: ..., metric: ...}}, got {}", yaml::describe(n)));
  const std::string s = n.Scalar();
  if (n.Tag() != "!") {
    if (s == "true" || s == "false") {
      v.kind = CheckValue::Kind::boolean;
      v.boolean = s == "true";
      return v;
    }
    if (s == "null" || s == "~") return v;
    if (auto d = parseFiniteDouble(s)) {
      v.kind = CheckValue::Kind::number;
      v.number = *d;
      return v;
    }
  }
  v.kind = CheckValue::Kind::string;
  v.text = s;
  return v;
}

std::string optionalText(const Reader& r, const Map& m, std::string_view key) {
  if (auto v = m.get(key)) return r.text(*v);
  return "";
}

std::string requiredText(const Reader& r, const Map& m, std::string_view key) {
  return r.text(m.require(key, "a text"));
}

// A metric check on one of the figure's runs.
Check parseCheck(const Reader& r, const Value& item, const FigureSpec& spec,
                 std::vector<std::pair<Value, std::string>>& references) {
  const Map c(r, item, {"run", "metric", "op", "value", "note"});
  Check check;
  check.run = optionalText(r, c, "run");
  if (check.run.empty()) {
    if (spec.runs.size() != 1)
      r.failAt(c.self(), "run", "missing (the figure has several runs: say which one)");
    check.run = spec.runs[0].run;
  }
  bool listed = false;
  for (const FigureRun& fr : spec.runs) listed = listed || fr.run == check.run;
  if (!listed)
    r.fail(*c.get("run"), fmt::format("'{}' is not one of this figure's runs", check.run));
  const Value metric = c.require("metric", "a metric of summary.json");
  check.metric = r.text(metric);
  try {
    validateMetric(check.metric);
  } catch (const Error& e) {
    r.fail(metric, e.what());
  }
  const Value op = c.require("op", "==, !=, <, <=, > or >=");
  check.op = r.text(op);
  static const std::set<std::string> kOps = {"==", "!=", "<", "<=", ">", ">="};
  if (!kOps.count(check.op))
    r.fail(op, fmt::format("'{}' is not an operator (==, !=, <, <=, >, >=)", check.op));
  const Value value = c.require("value", "a literal or {run, metric, scale}");
  if (value.node.IsMap()) {
    const Map v(r, value, {"run", "metric", "scale"});
    check.value.kind = CheckValue::Kind::metric;
    check.value.run = optionalText(r, v, "run");
    if (check.value.run.empty()) check.value.run = check.run;
    if (!isName(check.value.run))
      r.fail(*v.get("run"), fmt::format("'{}' is not a scenario name", check.value.run));
    references.emplace_back(v.has("run") ? *v.get("run") : r.child(value, "run", {}, value.mark),
                            check.value.run);
    const Value vm = v.require("metric", "a metric of summary.json");
    check.value.text = r.text(vm);
    try {
      validateMetric(check.value.text);
    } catch (const Error& e) {
      r.fail(vm, e.what());
    }
    if (auto scale = v.get("scale")) {
      const std::string text = r.text(*scale);
      const auto d = parseFiniteDouble(text);
      if (!d) r.fail(*scale, fmt::format("'{}' is not a number", text));
      check.value.scale = *d;
    }
  } else {
    check.value = literal(r, value);
  }
  const CheckValue::Kind k2 = check.value.kind;
  const bool ordering = check.op != "==" && check.op != "!=";
  if (ordering && k2 != CheckValue::Kind::number && k2 != CheckValue::Kind::metric)
    r.fail(op, fmt::format("'{}' compares numbers, but the value is not a number", check.op));
  check.note = optionalText(r, c, "note");
  return check;
}

// The runs a figure draws: scenario names, or {run, label}.
std::vector<FigureRun> parseRuns(const Reader& r, const Value& runs) {
  if (!runs.node.IsSequence() || runs.node.size() == 0)
    r.fail(runs, fmt::format("expected a non-empty list of scenario names, got {}",
                             yaml::describe(runs.node)));
  std::vector<FigureRun> out;
  for (const Value& item : r.items(runs)) {
    FigureRun fr;
    if (item.node.IsMap()) {
      const Map m(r, item, {"run", "label"});
      fr.run = requiredText(r, m, "run");
      fr.label = optionalText(r, m, "label");
    } else if (item.node.IsScalar()) {
      fr.run = item.node.Scalar();
    } else {
      r.fail(item, fmt::format("expected a scenario name or {{run: ..., label: ...}}, got {}",
                               yaml::describe(item.node)));
    }
    if (!isName(fr.run))
      r.fail(item, fmt::format("'{}' is not a scenario name (letters, digits, _ - . only; it "
                               "names the scenario file <name>.yaml)", fr.run));
    for (const FigureRun& other : out)
      if (other.run == fr.run) r.fail(item, fmt::format("'{}' appears twice", fr.run));
    out.push_back(fr);
  }
  return out;
}

FigureSpec parseFigure(const Reader& r, const Value& item, std::set<std::string>& ids,
                       std::vector<std::pair<Value, std::string>>& references) {
  if (!item.node.IsMap())
    r.fail(item, fmt::format("expected a mapping, got {}", yaml::describe(item.node)));
  // The id first: messages about the figure's other keys carry it ("figures[3] (fig4_2_2)").
  const YAML::Node id_node = item.node["id"];
  if (!id_node) r.failAt(item, "id", "missing; expected a name (letters, digits, _ and -)");
  FigureSpec spec;
  const Value id = r.child(item, "id", id_node, id_node.Mark());
  spec.id = r.text(id);
  if (!isName(spec.id) || spec.id.find('.') != std::string::npos)
    r.fail(id, fmt::format("'{}' is not a valid id (letters, digits, _ and - only)", spec.id));
  if (!ids.insert(spec.id).second) r.fail(id, fmt::format("'{}' appears twice", spec.id));

  const Map f(r, Reader::labelled(item, spec.id),
              {"id", "figures", "title", "caption", "claim", "runs", "overlay", "checks", "notes"});
  spec.figures = requiredText(r, f, "figures");
  spec.title = requiredText(r, f, "title");
  spec.caption = optionalText(r, f, "caption");
  spec.claim = requiredText(r, f, "claim");
  spec.notes = optionalText(r, f, "notes");
  if (auto o = f.get("overlay")) spec.overlay = r.boolean(*o);
  spec.runs = parseRuns(r, f.require("runs", "a non-empty list of scenario names"));
  if (spec.overlay && spec.runs.size() < 2)
    r.fail(*f.get("overlay"), "an overlay needs at least two runs");
  if (auto checks = f.get("checks")) {
    if (!checks->node.IsSequence() && !checks->node.IsNull())
      r.fail(*checks, fmt::format("expected a list, got {}", yaml::describe(checks->node)));
    if (checks->node.IsSequence())
      for (const Value& c : r.items(*checks)) {
        if (!c.node.IsMap())
          r.fail(c, fmt::format("expected a mapping, got {}", yaml::describe(c.node)));
        spec.checks.push_back(parseCheck(r, c, spec, references));
      }
  }
  return spec;
}

}  // namespace

std::vector<std::string> Manifest::allRuns() const {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const FigureSpec& f : figures)
    for (const FigureRun& r : f.runs)
      if (seen.insert(r.run).second) out.push_back(r.run);
  for (const FigureSpec& f : figures)
    for (const Check& c : f.checks)
      if (c.value.kind == CheckValue::Kind::metric && seen.insert(c.value.run).second)
        out.push_back(c.value.run);
  return out;
}

Manifest parseManifest(const std::string& yaml_text, const std::string& origin) {
  const Reader r(origin, ": ");
  const YAML::Node root =
      yaml::loadOneDocument(r, yaml_text, "a manifest", "the manifest is empty; it needs figures");
  if (!root.IsMap())
    r.fail(root.Mark(), "", "", fmt::format("expected a mapping with 'figures', got {}",
                                            yaml::describe(root)));
  const Map top(r, r.root(root), {"title", "scenarios", "figures"});
  Manifest m;
  m.file = origin;
  m.title = optionalText(r, top, "title");
  if (auto v = top.get("scenarios")) {
    m.scenarios = r.text(*v);
    const std::filesystem::path p(m.scenarios);
    bool climbs = false;
    for (const auto& part : p) climbs = climbs || part == "..";
    if (m.scenarios.empty() || p.is_absolute() || climbs)
      r.fail(*v, fmt::format("'{}' must be a folder below the manifest's own (e.g. thesis)",
                             printableExcerpt(m.scenarios)));
  }
  m.scenario_dir = std::filesystem::path(origin).parent_path() / m.scenarios;
  if (m.title.empty()) m.title = "impnav: the thesis' figures, reproduced";
  const Value figs = top.require("figures", "a list of figures");
  if (!figs.node.IsSequence())
    r.fail(figs, fmt::format("expected a list, got {}", yaml::describe(figs.node)));
  std::set<std::string> ids;
  std::vector<std::pair<Value, std::string>> references;  // runs named by metric references
  for (const Value& item : r.items(figs)) m.figures.push_back(parseFigure(r, item, ids, references));
  // A metric reference may name any run of the manifest (e.g. 3.1.5's torques against 3.1.1's).
  std::set<std::string> all;
  for (const FigureSpec& f : m.figures)
    for (const FigureRun& fr : f.runs) all.insert(fr.run);
  for (const auto& [where, run] : references)
    if (!all.count(run)) r.fail(where, fmt::format("'{}' is not a run of any figure", run));
  return m;
}

Manifest loadManifest(const std::filesystem::path& file) {
  std::string text;
  try {
    text = yaml::readInputFile(file, "manifest", kMaxManifestBytes);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: cannot be read ({})", file.string(), e.reason()), e.site());
  }
  Manifest m = parseManifest(text, file.string());
  m.file = file;
  m.scenario_dir = file.parent_path() / m.scenarios;
  return m;
}

}  // namespace impnav
