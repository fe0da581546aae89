#include "impnav/report/manifest.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/report/checks.hpp"

namespace impnav {
namespace {

// Where a key is, for messages: "FILE: figures[3] (fig4_2_2): checks[1]: op".
struct Where {
  std::string text;
  Where operator/(const std::string& key) const { return {text + ": " + key}; }
  [[noreturn]] void fail(const std::string& reason) const {
    throw Error(fmt::format("{}: {}", text, reason));
  }
};

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: return fmt::format("'{}'", n.Scalar().substr(0, 60));
    default: return "nothing";
  }
}

void onlyKeys(const YAML::Node& map, const Where& where, std::initializer_list<const char*> keys) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    bool known = false;
    for (const char* k : keys) known = known || key == k;
    if (!known) {
      std::string list;
      for (const char* k : keys) list += fmt::format("{}{}", list.empty() ? "" : ", ", k);
      (where / key).fail(fmt::format("unknown key (expected one of: {})", list));
    }
  }
}

std::string text(const YAML::Node& map, const char* key, const Where& where, bool required) {
  const YAML::Node n = map[key];
  if (!n) {
    if (required) (where / key).fail("missing");
    return "";
  }
  if (!n.IsScalar()) (where / key).fail(fmt::format("expected text, got {}", describe(n)));
  return n.Scalar();
}

bool isName(const std::string& s) {
  if (s.empty() || s.size() > 100) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return s != "." && s != "..";
}

// A YAML scalar as a literal: true/false, null, a finite number, else a string. Quoted scalars
// are always strings.
CheckValue literal(const YAML::Node& n, const Where& where) {
  CheckValue v;
  if (n.IsNull()) {
    v.kind = CheckValue::Kind::null;
    return v;
  }
  if (!n.IsScalar()) where.fail(fmt::format("expected a number, true, false, null, a string or "
                                            "{{run: ..., metric: ...}}, got {}", describe(n)));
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
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: not valid YAML: {}", origin, e.what()));
  }
  const Where top{origin};
  if (!root.IsMap()) top.fail(fmt::format("expected a mapping with 'figures', got {}",
                                          describe(root)));
  onlyKeys(root, top, {"title", "figures"});
  Manifest m;
  m.file = origin;
  m.title = text(root, "title", top, false);
  if (m.title.empty()) m.title = "impnav: the thesis' figures, reproduced";
  const YAML::Node figs = root["figures"];
  if (!figs) (top / "figures").fail("missing");
  if (!figs.IsSequence()) (top / "figures").fail(fmt::format("expected a list, got {}",
                                                             describe(figs)));
  std::set<std::string> ids;
  for (std::size_t i = 0; i < figs.size(); ++i) {
    const YAML::Node f = figs[i];
    Where w{fmt::format("{}: figures[{}]", origin, i)};
    if (!f.IsMap()) w.fail(fmt::format("expected a mapping, got {}", describe(f)));
    FigureSpec spec;
    spec.id = text(f, "id", w, true);
    if (!isName(spec.id) || spec.id.find('.') != std::string::npos)
      (w / "id").fail(fmt::format("'{}' is not a valid id (letters, digits, _ and - only)",
                                  spec.id));
    if (!ids.insert(spec.id).second) (w / "id").fail(fmt::format("'{}' appears twice", spec.id));
    w = Where{fmt::format("{}: figures[{}] ({})", origin, i, spec.id)};
    onlyKeys(f, w, {"id", "figures", "title", "caption", "claim", "runs", "overlay", "checks",
                    "notes"});
    spec.figures = text(f, "figures", w, true);
    spec.title = text(f, "title", w, true);
    spec.caption = text(f, "caption", w, false);
    spec.claim = text(f, "claim", w, true);
    spec.notes = text(f, "notes", w, false);
    if (const YAML::Node o = f["overlay"]) {
      if (!o.IsScalar() || (o.Scalar() != "true" && o.Scalar() != "false"))
        (w / "overlay").fail(fmt::format("expected true or false, got {}", describe(o)));
      spec.overlay = o.Scalar() == "true";
    }
    const YAML::Node runs = f["runs"];
    if (!runs) (w / "runs").fail("missing");
    if (!runs.IsSequence() || runs.size() == 0)
      (w / "runs").fail(fmt::format("expected a non-empty list of scenario names, got {}",
                                    describe(runs)));
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const Where wr = w / fmt::format("runs[{}]", k);
      FigureRun fr;
      if (runs[k].IsMap()) {
        onlyKeys(runs[k], wr, {"run", "label"});
        fr.run = text(runs[k], "run", wr, true);
        fr.label = text(runs[k], "label", wr, false);
      } else if (runs[k].IsScalar()) {
        fr.run = runs[k].Scalar();
      } else {
        wr.fail(fmt::format("expected a scenario name or {{run: ..., label: ...}}, got {}",
                            describe(runs[k])));
      }
      if (!isName(fr.run))
        wr.fail(fmt::format("'{}' is not a scenario name (letters, digits, _ - . only; it names "
                            "scenarios/thesis/<name>.yaml)", fr.run));
      for (const FigureRun& other : spec.runs)
        if (other.run == fr.run) wr.fail(fmt::format("'{}' appears twice", fr.run));
      spec.runs.push_back(fr);
    }
    if (spec.overlay && spec.runs.size() < 2)
      (w / "overlay").fail("an overlay needs at least two runs");
    if (const YAML::Node checks = f["checks"]) {
      if (!checks.IsSequence() && !checks.IsNull())
        (w / "checks").fail(fmt::format("expected a list, got {}", describe(checks)));
      for (std::size_t k = 0; checks.IsSequence() && k < checks.size(); ++k) {
        const YAML::Node c = checks[k];
        const Where wc = w / fmt::format("checks[{}]", k);
        if (!c.IsMap()) wc.fail(fmt::format("expected a mapping, got {}", describe(c)));
        onlyKeys(c, wc, {"run", "metric", "op", "value", "note"});
        Check check;
        check.run = text(c, "run", wc, false);
        if (check.run.empty()) {
          if (spec.runs.size() != 1)
            (wc / "run").fail("missing (the figure has several runs: say which one)");
          check.run = spec.runs[0].run;
        }
        bool listed = false;
        for (const FigureRun& r : spec.runs) listed = listed || r.run == check.run;
        if (!listed) (wc / "run").fail(fmt::format("'{}' is not one of this figure's runs",
                                                   check.run));
        check.metric = text(c, "metric", wc, true);
        try {
          validateMetric(check.metric);
        } catch (const Error& e) {
          (wc / "metric").fail(e.what());
        }
        check.op = text(c, "op", wc, true);
        static const std::set<std::string> kOps = {"==", "!=", "<", "<=", ">", ">="};
        if (!kOps.count(check.op))
          (wc / "op").fail(fmt::format("'{}' is not an operator (==, !=, <, <=, >, >=)", check.op));
        const YAML::Node v = c["value"];
        if (!v) (wc / "value").fail("missing");
        if (v.IsMap()) {
          onlyKeys(v, wc / "value", {"run", "metric", "scale"});
          check.value.kind = CheckValue::Kind::metric;
          check.value.run = text(v, "run", wc / "value", false);
          if (check.value.run.empty()) check.value.run = check.run;
          if (!isName(check.value.run))
            (wc / "value" / "run").fail(fmt::format("'{}' is not a scenario name",
                                                    check.value.run));
          check.value.text = text(v, "metric", wc / "value", true);
          try {
            validateMetric(check.value.text);
          } catch (const Error& e) {
            (wc / "value" / "metric").fail(e.what());
          }
          const std::string scale = text(v, "scale", wc / "value", false);
          if (!scale.empty()) {
            const auto d = parseFiniteDouble(scale);
            if (!d) (wc / "value" / "scale").fail(fmt::format("'{}' is not a number", scale));
            check.value.scale = *d;
          }
        } else {
          check.value = literal(v, wc / "value");
        }
        const CheckValue::Kind k2 = check.value.kind;
        const bool ordering = check.op != "==" && check.op != "!=";
        if (ordering && k2 != CheckValue::Kind::number && k2 != CheckValue::Kind::metric)
          (wc / "op").fail(fmt::format("'{}' compares numbers, but the value is not a number",
                                       check.op));
        check.note = text(c, "note", wc, false);
        spec.checks.push_back(check);
      }
    }
    m.figures.push_back(spec);
  }
  // A metric reference may name any run of the manifest (e.g. 3.1.5's torques against 3.1.1's).
  std::set<std::string> all;
  for (const FigureSpec& f : m.figures)
    for (const FigureRun& r : f.runs) all.insert(r.run);
  for (std::size_t i = 0; i < m.figures.size(); ++i)
    for (std::size_t k = 0; k < m.figures[i].checks.size(); ++k) {
      const Check& c = m.figures[i].checks[k];
      if (c.value.kind == CheckValue::Kind::metric && !all.count(c.value.run))
        throw Error(fmt::format("{}: figures[{}] ({}): checks[{}]: value: run: '{}' is not a run "
                                "of any figure", origin, i, m.figures[i].id, k, c.value.run));
    }
  return m;
}

Manifest loadManifest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot be read (no such file?)", file.string()));
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Manifest m = parseManifest(buffer.str(), file.string());
  m.file = file;
  return m;
}

}  // namespace impnav
