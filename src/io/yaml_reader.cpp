#include "impnav/io/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"

namespace impnav::yaml {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// YAML's and C's spellings of NaN and infinity, and numbers too large for a double.
bool looksNonFinite(const std::string& s) {
  std::string t = lower(s);
  if (!t.empty() && (t.front() == '+' || t.front() == '-')) t.erase(0, 1);
  if (t == ".nan" || t == "nan" || t == ".inf" || t == "inf" || t == "infinity") return true;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0' && !std::isfinite(v);
}

bool isQuoted(const YAML::Node& n) { return n.Tag() == "!"; }

std::string joinKeys(const std::vector<std::string_view>& keys, std::string_view sep = ", ") {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) out += fmt::format("{}{}", i ? sep : "", keys[i]);
  return out;
}

// Edit distance with adjacent transpositions ("rnage" is one edit from "range").
std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// A plain (unquoted) scalar, or one explicitly tagged with one of `tags`.
bool isPlain(const YAML::Node& n, std::initializer_list<std::string_view> tags) {
  if (!n.IsScalar()) return false;
  const std::string& tag = n.Tag();
  if (tag == "?") return true;
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

// Counts the documents of a YAML stream without building them, and where each starts.
// yaml-cpp 0.7's LoadAll never ends on a stray ',' at the top level (jbeder/yaml-cpp#1040, fixed
// upstream by PR #1319): the parser keeps "finding" empty documents at the same place and
// LoadAll allocates until memory runs out. Counting with a bound and watching the start
// positions catches that.
class DocumentCounter : public YAML::EventHandler {
 public:
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& mark) override { starts.push_back(mark); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Messages

bool validUtf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;  // range of the first continuation byte
    if (b < 0x80) {
      ++i;
      continue;
    } else if (b >= 0xC2 && b <= 0xDF) {
      n = 1;
    } else if (b >= 0xE0 && b <= 0xEF) {
      n = 2;
      if (b == 0xE0) lo = 0xA0;
      if (b == 0xED) hi = 0x9F;
    } else if (b >= 0xF0 && b <= 0xF4) {
      n = 3;
      if (b == 0xF0) lo = 0x90;
      if (b == 0xF4) hi = 0x8F;
    } else {
      return false;
    }
    if (s.size() - i <= n) return false;
    for (std::size_t k = 1; k <= n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if (k == 1 ? (c < lo || c > hi) : (c < 0x80 || c > 0xBF)) return false;
    }
    i += n + 1;
  }
  return true;
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Sequence:
      return n.size() == 1 ? "a list of 1 item" : fmt::format("a list of {} items", n.size());
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar: {
      const std::string& s = n.Scalar();
      const bool numeric = parseFiniteDouble(s).has_value();
      if (numeric && !isQuoted(n)) return printableExcerpt(s);
      std::string out = fmt::format("\"{}\"", printableExcerpt(s));
      if (numeric) out += " (a quoted string, not a number)";
      else if (looksNonFinite(s)) out += " (NaN and infinity are not allowed)";
      return out;
    }
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

std::string suggestion(std::string_view written, const std::vector<std::string_view>& candidates) {
  if (written.size() > 64) return {};
  const std::string w = lower(written);
  std::string_view best;
  std::size_t best_d = 3;
  for (std::string_view c : candidates) {
    const std::size_t d = editDistance(w, c);
    const std::size_t allowed = std::max<std::size_t>(1, c.size() / 3);
    if (d <= allowed && d < best_d) {
      best = c;
      best_d = d;
    }
  }
  return best.empty() ? std::string() : fmt::format(" (did you mean '{}'?)", best);
}

std::string domainText(Domain d) {
  switch (d) {
    case Domain::positive: return "a number > 0";
    case Domain::nonnegative: return "a number >= 0";
    case Domain::any: break;
  }
  return "a finite number";
}

std::optional<double> plainNumber(const YAML::Node& n) {
  if (!isPlain(n, {"tag:yaml.org,2002:float", "tag:yaml.org,2002:int"})) return std::nullopt;
  return parseFiniteDouble(n.Scalar());
}

// ---------------------------------------------------------------------------------------------
// Reader

Reader::Reader(std::string origin, std::string separator)
    : origin_(std::move(origin)), separator_(std::move(separator)) {}

void Reader::fail(const YAML::Mark& mark, std::string_view path, std::string_view shown,
                  std::string_view reason, bool with_column) const {
  std::string line;
  if (mark.line >= 0 && with_column)
    line = fmt::format(" (line {}, column {})", mark.line + 1, mark.column + 1);
  else if (mark.line >= 0)
    line = fmt::format(" (line {})", mark.line + 1);
  // Keys and yaml-cpp's messages quote the file's bytes as they are: one line, and never a
  // control byte echoed to the terminal.
  auto clean = [](std::string s) {
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
    return s;
  };
  const std::string what = shown.empty() ? fmt::format("{}{}", reason, line)
                                         : fmt::format("{}: {}{}", shown, reason, line);
  ErrorSite site{origin_, clean(std::string(path)), clean(std::string(reason)),
                 mark.line >= 0 ? mark.line + 1 : 0};
  throw Error(fmt::format("{}: {}", origin_, clean(what)), std::move(site));
}

void Reader::fail(const Value& v, std::string_view reason) const {
  fail(v.mark, v.path, v.shown, reason);
}

void Reader::failAt(const Value& v, std::string_view key, std::string_view reason) const {
  const Value c = child(v, key, YAML::Node(), v.mark);
  fail(c.mark, c.path, c.shown, reason);
}

Value Reader::root(const YAML::Node& node) const { return Value{node, "", "", node.Mark()}; }

Value Reader::child(const Value& parent, std::string_view key, const YAML::Node& node,
                    const YAML::Mark& mark) const {
  const bool index = !key.empty() && key.front() == '[';
  auto join = [&](const std::string& base, std::string_view sep) {
    if (base.empty()) return std::string(key);
    return index ? base + std::string(key) : fmt::format("{}{}{}", base, sep, key);
  };
  // After a label ("figures[0] (f)") the next key follows ": ", never a bare ".".
  const bool after_label = !parent.shown.empty() && parent.shown.back() == ')';
  const std::string_view sep = after_label && !index ? std::string_view(": ")
                                                     : std::string_view(separator_);
  return Value{node, join(parent.path, "."), join(parent.shown, sep), mark};
}

std::vector<Value> Reader::items(const Value& list) const {
  std::vector<Value> out;
  std::size_t i = 0;
  for (auto it = list.node.begin(); it != list.node.end(); ++it, ++i) {
    const YAML::Node item = *it;
    const YAML::Mark mark = item.Mark().line >= 0 ? item.Mark() : list.mark;
    Value v = child(list, fmt::format("[{}]", i), item, mark);
    if (list.shown.empty()) v.shown = fmt::format("[{}]", i);
    out.push_back(std::move(v));
  }
  return out;
}

Value Reader::labelled(Value v, std::string_view label) {
  v.shown = fmt::format("{} ({})", v.shown, label);
  return v;
}

double Reader::number(const Value& v, Domain d) const {
  const std::optional<double> x = plainNumber(v.node);
  const bool in_domain = x && (d == Domain::any || (d == Domain::positive && *x > 0.0) ||
                               (d == Domain::nonnegative && *x >= 0.0));
  if (!in_domain) fail(v, fmt::format("must be {}, got {}", domainText(d), describe(v.node)));
  return *x;
}

int Reader::integer(const Value& v, int min, double max) const {
  const std::optional<double> x = plainNumber(v.node);
  if (!x || *x != std::floor(*x) || *x < min || *x > max)
    fail(v, fmt::format("must be an integer from {} to {:g}, got {}", min, max, describe(v.node)));
  return static_cast<int>(*x);
}

bool Reader::boolean(const Value& v) const {
  if (isPlain(v.node, {"tag:yaml.org,2002:bool"})) {
    if (v.node.Scalar() == "true") return true;
    if (v.node.Scalar() == "false") return false;
  }
  fail(v, fmt::format("must be true or false, got {}", describe(v.node)));
}

std::string Reader::text(const Value& v) const {
  if (!v.node.IsScalar()) fail(v, fmt::format("must be a text, got {}", describe(v.node)));
  if (!validUtf8(v.node.Scalar()))
    fail(v, "must be UTF-8 text; this one is not (save the file as UTF-8)");
  return v.node.Scalar();
}

std::string Reader::choice(const Value& v, const std::vector<std::string_view>& options) const {
  const std::string options_text = joinKeys(options, " | ");
  if (v.node.IsScalar()) {
    const std::string& s = v.node.Scalar();
    if (std::find(options.begin(), options.end(), s) != options.end()) return s;
    fail(v, fmt::format("must be one of {}, got {}{}", options_text, describe(v.node),
                        suggestion(s, options)));
  }
  fail(v, fmt::format("must be one of {}, got {}", options_text, describe(v.node)));
}

std::vector<double> Reader::numbers(const Value& v, std::size_t n, std::string_view owner,
                                    std::string_view what, Domain d) const {
  if (!v.node.IsSequence())
    fail(v, fmt::format("expected a list of {} {} for {}, got {}", n, what, owner,
                        describe(v.node)));
  if (v.node.size() != n)
    fail(v, fmt::format("expected {} {} for {}, got {}", n, what, owner, v.node.size()));
  std::vector<double> out;
  for (const Value& x : items(v)) out.push_back(number(x, d));
  return out;
}

// ---------------------------------------------------------------------------------------------
// Map

Map::Map(const Reader& r, Value v, std::vector<std::string_view> allowed)
    : r_(r), self_(std::move(v)), allowed_(std::move(allowed)) {
  if (!self_.node.IsMap())
    r_.fail(self_, fmt::format("expected a mapping with the keys {}, got {}", joinKeys(allowed_),
                               describe(self_.node)));
  for (auto it = self_.node.begin(); it != self_.node.end(); ++it) {
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    if (!key.IsScalar())
      r_.fail(key.Mark(), self_.path, self_.shown,
              fmt::format("a key must be a plain name, got {}", describe(key)));
    const std::string name = key.Scalar();
    // Allowed keys are plain names, so printableExcerpt() only changes keys that are reported
    // unknown.
    const Value at = r_.child(self_, printableExcerpt(name), value, key.Mark());
    // Unknown first: then at most one entry per allowed key is kept, and the duplicate scan
    // stays short whatever the file holds.
    if (std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end())
      r_.fail(key.Mark(), at.path, at.shown,
              fmt::format("unknown key{}; expected one of: {}", suggestion(name, allowed_),
                          joinKeys(allowed_)));
    for (std::size_t k = 0; k < keys_.size(); ++k)
      if (keys_[k] == name)
        r_.fail(key.Mark(), at.path, at.shown,
                fmt::format("duplicate key (first given on line {})", entries_[k].mark.line + 1));
    const YAML::Mark mark = value.IsNull() || value.Mark().line < 0 ? key.Mark() : value.Mark();
    keys_.push_back(name);
    entries_.push_back(Value{value, at.path, at.shown, mark});
  }
}

std::optional<Value> Map::get(std::string_view key) const {
  for (std::size_t k = 0; k < keys_.size(); ++k)
    if (keys_[k] == key) return entries_[k];
  return std::nullopt;
}

Value Map::require(std::string_view key, std::string_view expected) const {
  if (auto v = get(key)) return *v;
  r_.failAt(self_, key, fmt::format("missing; expected {}", expected));
}

// ---------------------------------------------------------------------------------------------
// Documents and files

YAML::Node loadOneDocument(const Reader& r, const std::string& text, std::string_view what,
                           std::string_view empty_reason) {
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentCounter counter;
    constexpr std::size_t kMaxDocuments = 100;
    bool stuck = false;
    while (counter.starts.size() < kMaxDocuments && parser.HandleNextDocument(counter)) {
      const std::size_t n = counter.starts.size();
      if (n >= 2 && counter.starts[n - 1].pos == counter.starts[n - 2].pos) {
        stuck = true;
        break;
      }
    }
    if (counter.starts.size() >= 2) {
      const YAML::Mark second = counter.starts[1];
      const YAML::Mark bad = stuck ? counter.starts.back() : second;
      const auto at = static_cast<std::size_t>(std::max(bad.pos, 0));
      if (stuck || (at < text.size() && text[at] == ','))
        r.fail(bad, "", "",
               fmt::format("malformed YAML: unexpected '{}'",
                           at < text.size() ? printableExcerpt(text.substr(at, 1)) : ""),
               true);
      const std::size_t n = counter.starts.size();
      r.fail(second, "", "",
             fmt::format("the file holds {}{} YAML documents (separated by ---); {} is one",
                         n >= kMaxDocuments ? "at least " : "", n, what));
    }
    YAML::Node root = YAML::Load(text);
    if (counter.starts.empty() || root.IsNull())
      r.fail(YAML::Mark::null_mark(), "", "", empty_reason);
    return root;
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark, "", "", fmt::format("malformed YAML: {}", e.msg), true);
  }
}

std::string readInputFile(const std::filesystem::path& file, std::string_view what,
                          std::uintmax_t max_bytes) {
  const std::string origin = file.string();
  // Error::reason() is the short cause ("no such file"), what() the whole sentence.
  auto fail = [&](const std::string& sentence, const std::string& cause) {
    throw Error(fmt::format("{}: {}", origin, sentence), ErrorSite{origin, "", cause, 0});
  };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) {
    const std::string cause = ec ? ec.message() : "no such file";
    fail(fmt::format("cannot read the {}: {}", what, cause), cause);
  }
  if (std::filesystem::is_directory(status))
    fail(fmt::format("is a directory, not a {}", what), "is a directory");
  if (!std::filesystem::is_regular_file(status))
    fail("is not a regular file", "is not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) fail(fmt::format("cannot read the {}: {}", what, ec.message()), ec.message());
  if (size > max_bytes) {
    const std::string cause = fmt::format("the file is {} bytes; a {} may be at most {} bytes",
                                          size, what, max_bytes);
    fail(cause, cause);
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(fmt::format("cannot open the {}", what), "cannot open");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(fmt::format("error while reading the {}", what), "read error");
  return text;
}

}  // namespace impnav::yaml
