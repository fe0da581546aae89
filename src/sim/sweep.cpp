// Sweeps (include/impnav/sim/sweep.hpp; user docs: docs/sweeps.md).
//
// Planning happens once, up front: the SPEC is checked, the base scenario and every variant are
// validated, the scenes are generated (each from its own random stream, in parallel) and the
// random samples drawn. A run is then (variant, grid point, sample, scene): its scenario is the
// base's YAML tree with the scene's, the sample's and the grid point's edits applied and the
// variant's overlay merged on top, dumped to text and parsed by parseScenario like any file.
#include "impnav/sim/sweep.hpp"

#include <time.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <iterator>
#include <limits>
#include <mutex>
#include <regex>
#include <string_view>
#include <thread>
#include <tuple>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"

namespace impnav {
namespace {

constexpr double kMaxRuns = 1e7;
constexpr std::uintmax_t kMaxSpecBytes = 16u << 20;
constexpr int kDefaultAttempts = 1000;
constexpr int kPointTries = 100000;      // draws for one start or target point
constexpr int kObstacleTries = 100;      // draws for one obstacle before the scene is redrawn
constexpr int kStuckSamples = 40;        // records per stuck window (sweeps without --keep-runs)
constexpr int kTargetPathSamples = 200;  // checked positions of a moving target

// ---------------------------------------------------------------------------------------------
// Random streams: splitmix64, keyed by (seed, stream, index). The n-th number of a stream is a
// pure function of those, so nothing depends on threads or on the order of work.

constexpr std::uint64_t kStreamScene = 0x5CE7E5ull;
constexpr std::uint64_t kStreamSample = 0x5A3F1Eull;

constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index)
      : state_(mix64(mix64(seed + 0x9E3779B97F4A7C15ull * (stream + 1)) ^ index)) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix64(state_);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  long integer(long lo, long hi) {  // [lo, hi]
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<long>(next() % span);
  }

 private:
  std::uint64_t state_;
};

double processCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// ---------------------------------------------------------------------------------------------
// Text

std::string num(double x) { return fmt::format("{}", x); }

// Generated numbers are rounded before they are used, so that what runs is exactly what the files
// show, in few digits: scene geometry to 1 µm, random values to 6 significant digits.
double toMicrons(double x) { return std::round(x * 1e6) / 1e6; }
double toSignificant(double x) { return *parseFiniteDouble(fmt::format("{:.6g}", x)); }

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Emits a node keeping what YAML::Dump loses: a quoted scalar stays quoted (a quoted "3" must
// still be rejected as a string by the scenario parser), explicit tags stay.
void emit(YAML::Emitter& out, const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      out << YAML::BeginMap;
      for (auto it = n.begin(); it != n.end(); ++it) {
        out << YAML::Key;
        emit(out, it->first);
        out << YAML::Value;
        emit(out, it->second);
      }
      out << YAML::EndMap;
      return;
    case YAML::NodeType::Sequence:
      out << YAML::BeginSeq;
      for (auto it = n.begin(); it != n.end(); ++it) emit(out, *it);
      out << YAML::EndSeq;
      return;
    case YAML::NodeType::Scalar: {
      const std::string& tag = n.Tag();
      if (tag == "!") {
        out << YAML::DoubleQuoted << n.Scalar();
      } else if (tag.empty() || tag == "?") {
        out << n.Scalar();
      } else {
        out << YAML::VerbatimTag(tag) << n.Scalar();
      }
      return;
    }
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined: break;
  }
  out << YAML::Null;
}

// A direct block-style writer for the trees a sweep builds (about ten times faster than
// YAML::Emitter, whose plain-scalar checks cost more than parsing the text again). Plain scalars
// of the SPEC are written as they were read: in block context they are valid as they stand.
// Anything it is not sure of makes it give up, and dumpYaml falls back to YAML::Emitter.
class BlockWriter {
 public:
  bool write(const YAML::Node& n) {
    if (!n.IsMap()) return false;
    return map(n, 0);
  }
  std::string& text() { return out_; }

 private:
  static bool plainTag(const YAML::Node& n) { return n.Tag() == "?" || n.Tag().empty(); }
  static bool collectionTag(const YAML::Node& n) {
    const std::string& t = n.Tag();
    return t.empty() || t == "?" || t == "!";
  }
  // Text that is a plain scalar as it stands, in flow context too, and not null or a boolean
  // (numbers, names, run names).
  static bool simple(const std::string& s) {
    if (s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL") return false;
    for (char c : s)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '+' ||
            c == '-'))
        return false;
    return s.front() != '-' || (s.size() > 1 && s[1] != ' ');
  }
  static bool hasControl(const std::string& s) {
    return std::any_of(s.begin(), s.end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u < 32 || u == 127;
    });
  }
  void quoted(const std::string& s) {
    out_ += '"';
    for (char c : s) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (c == '\n') {
        out_ += "\\n";
      } else if (c == '\t') {
        out_ += "\\t";
      } else if (u < 32 || u == 127) {
        out_ += fmt::format("\\x{:02x}", u);
      } else {
        out_ += c;
      }
    }
    out_ += '"';
  }
  bool scalar(const YAML::Node& n) {
    const std::string& t = n.Tag();
    const std::string& s = n.Scalar();
    if (t == "?" && !s.empty() && !hasControl(s)) {
      out_ += s;  // plain in the SPEC: plain here
    } else if (t.empty() && simple(s)) {
      out_ += s;  // made by the sweep: numbers and names
    } else if (t == "!" || t.empty() || t == "?") {
      quoted(s);
    } else {
      if (t.find_first_of("<> \t\n") != std::string::npos) return false;
      out_ += "!<" + t + "> ";
      quoted(s);
    }
    return true;
  }
  bool key(const YAML::Node& k) {
    if (!k.IsScalar() || (k.Tag() != "?" && !k.Tag().empty())) return false;
    const std::string& s = k.Scalar();
    if (s.empty() || s.size() > 200 || hasControl(s)) return false;
    if (k.Tag() == "?" || simple(s))
      out_ += s;
    else
      quoted(s);
    out_ += ':';
    return true;
  }
  // A flow list when every item is a simple scalar: [0.4, 0.0, 0.25].
  bool flowList(const YAML::Node& n) {
    for (auto it = n.begin(); it != n.end(); ++it)
      if (!it->IsScalar() || !plainTag(*it) || !simple(it->Scalar())) return false;
    out_ += '[';
    bool first = true;
    for (auto it = n.begin(); it != n.end(); ++it) {
      if (!first) out_ += ", ";
      first = false;
      out_ += it->Scalar();
    }
    out_ += ']';
    return true;
  }
  // After "key:" or "-": the value on the same line, or the collection on the next lines.
  bool value(const YAML::Node& v, int indent) {
    switch (v.Type()) {
      case YAML::NodeType::Scalar:
        out_ += ' ';
        if (!scalar(v)) return false;
        out_ += '\n';
        return true;
      case YAML::NodeType::Null:
      case YAML::NodeType::Undefined: out_ += " ~\n"; return true;
      case YAML::NodeType::Sequence:
        if (!collectionTag(v)) return false;
        if (v.size() == 0) {
          out_ += " []\n";
          return true;
        }
        out_ += ' ';
        if (flowList(v)) {
          out_ += '\n';
          return true;
        }
        out_.pop_back();
        out_ += '\n';
        return seq(v, indent + 2);
      case YAML::NodeType::Map:
        if (!collectionTag(v)) return false;
        if (v.size() == 0) {
          out_ += " {}\n";
          return true;
        }
        out_ += '\n';
        return map(v, indent + 2);
    }
    return false;
  }
  bool map(const YAML::Node& n, int indent) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      out_.append(static_cast<std::size_t>(indent), ' ');
      if (!key(it->first) || !value(it->second, indent)) return false;
    }
    return true;
  }
  bool seq(const YAML::Node& n, int indent) {
    for (auto it = n.begin(); it != n.end(); ++it) {
      out_.append(static_cast<std::size_t>(indent), ' ');
      out_ += '-';
      if (!value(*it, indent)) return false;
    }
    return true;
  }

  std::string out_;
};

std::string dumpYaml(const YAML::Node& n) {
  BlockWriter w;
  if (w.write(n)) return std::move(w.text());
  YAML::Emitter out;
  emit(out, n);
  return std::string(out.c_str()) + "\n";
}

std::string flowYaml(const YAML::Node& n) {
  YAML::Emitter out;
  out.SetSeqFormat(YAML::Flow);
  out.SetMapFormat(YAML::Flow);
  emit(out, n);
  return out.c_str();
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Sequence:
      return n.size() == 1 ? "a list of 1 item" : fmt::format("a list of {} items", n.size());
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Scalar:
      return n.Tag() == "!" ? fmt::format("\"{}\"", printableExcerpt(n.Scalar())) : printableExcerpt(n.Scalar());
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

// ---------------------------------------------------------------------------------------------
// Key paths: `controller.repulsion.gain`, `obstacles[0].center`, `start[2]`.

struct Seg {
  std::string key;  // a mapping key, or
  long index = -1;  // a list index
};
using Path = std::vector<Seg>;

std::optional<Path> parsePath(std::string_view s) {
  Path out;
  std::size_t i = 0;
  auto isName = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  };
  while (true) {
    const std::size_t begin = i;
    while (i < s.size() && isName(s[i])) ++i;
    if (i == begin) return std::nullopt;
    out.push_back(Seg{std::string(s.substr(begin, i - begin)), -1});
    while (i < s.size() && s[i] == '[') {
      const std::size_t d = ++i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
      if (i == d || i >= s.size() || s[i] != ']' || i - d > 6) return std::nullopt;
      out.push_back(Seg{"", std::stol(std::string(s.substr(d, i - d)))});
      ++i;
    }
    if (i == s.size()) return out;
    if (s[i] != '.') return std::nullopt;
    ++i;
  }
}

std::string pathText(const Path& p, std::size_t upto) {
  std::string out;
  for (std::size_t i = 0; i < upto && i < p.size(); ++i) {
    if (p[i].index >= 0)
      out += fmt::format("[{}]", p[i].index);
    else
      out += (out.empty() ? "" : ".") + p[i].key;
  }
  return out;
}

// The node at `path`, creating missing mapping keys (and turning a null into a mapping) when
// `create`; throws Error(reason) when the path cannot be followed.
YAML::Node nodeAt(YAML::Node root, const Path& path, std::size_t depth, bool create) {
  YAML::Node cur = root;
  for (std::size_t i = 0; i < depth; ++i) {
    const Seg& s = path[i];
    if (s.index < 0) {
      if (!cur.IsMap()) {
        if (create && (cur.IsNull() || !cur.IsDefined()))
          cur = YAML::Node(YAML::NodeType::Map);
        else
          throw Error(fmt::format("{}: cannot set '{}': {} is {}, not a mapping",
                                  pathText(path, path.size()), s.key,
                                  i ? pathText(path, i) : "the scenario", describe(cur)));
      }
      YAML::Node next = cur[s.key];
      cur.reset(next);
    } else {
      if (!cur.IsSequence())
        throw Error(fmt::format("{}: {} is {}, not a list", pathText(path, path.size()),
                                pathText(path, i), describe(cur)));
      if (static_cast<std::size_t>(s.index) >= cur.size())
        throw Error(fmt::format("{}: index {} is past the end of {} ({} item{})",
                                pathText(path, path.size()), s.index, pathText(path, i),
                                cur.size(), cur.size() == 1 ? "" : "s"));
      YAML::Node next = cur[static_cast<std::size_t>(s.index)];
      cur.reset(next);
    }
  }
  return cur;
}

void setAt(YAML::Node root, const Path& path, const YAML::Node& value) {
  YAML::Node parent = nodeAt(root, path, path.size() - 1, true);
  const Seg& last = path.back();
  if (last.index < 0) {
    if (!parent.IsMap()) {
      if (parent.IsNull() || !parent.IsDefined())
        parent = YAML::Node(YAML::NodeType::Map);
      else
        throw Error(fmt::format("{}: {} is {}, not a mapping", pathText(path, path.size()),
                                path.size() > 1 ? pathText(path, path.size() - 1) : "the scenario",
                                describe(parent)));
    }
    parent[last.key] = value;
  } else {
    nodeAt(root, path, path.size(), false);  // checks the index
    parent[static_cast<std::size_t>(last.index)] = value;
  }
}

void removeAt(YAML::Node root, const Path& path) {
  if (path.back().index >= 0)
    throw Error(fmt::format("{}: null deletes a key; a list item cannot be deleted (give the "
                            "whole list instead)", pathText(path, path.size())));
  YAML::Node parent;
  try {
    parent = nodeAt(root, path, path.size() - 1, false);
  } catch (const Error&) {
    return;  // nothing there to delete
  }
  if (parent.IsMap()) parent.remove(path.back().key);
}

// Merges `overlay` (a mapping whose keys may be key paths) into `target`: mappings merge key by
// key, anything else replaces, null deletes.
void mergeInto(YAML::Node target, const YAML::Node& overlay) {
  for (auto it = overlay.begin(); it != overlay.end(); ++it) {
    const std::string key = it->first.Scalar();
    const std::optional<Path> path = parsePath(key);
    if (!path) throw Error(fmt::format("'{}' is not a key path", printableExcerpt(key)));
    const YAML::Node value = it->second;
    if (value.IsNull()) {
      removeAt(target, *path);
    } else if (value.IsMap()) {
      YAML::Node sub = nodeAt(target, *path, path->size(), true);
      if (!sub.IsMap()) sub = YAML::Node(YAML::NodeType::Map);
      mergeInto(sub, value);
    } else {
      setAt(target, *path, YAML::Clone(value));
    }
  }
}

// The node at a path, or the deepest node that exists on the way (for pointing at a line).
YAML::Mark deepestMark(const YAML::Node& root, const Path& path) {
  YAML::Node cur = root;
  for (const Seg& s : path) {
    const YAML::Node& c = cur;
    const auto i = static_cast<std::size_t>(std::max(s.index, 0L));
    if (s.index < 0 ? !c.IsMap() : !(c.IsSequence() && i < c.size())) break;
    const YAML::Node next = s.index < 0 ? c[s.key] : c[i];
    if (!next.IsDefined() || next.Mark().line < 0) break;
    cur.reset(next);
  }
  return cur.Mark();
}

// An edit of a run's scenario: the value to put at a key path. Generated numbers are kept as
// numbers and turned into nodes directly (parsing their text for every run would cost more than
// a short simulation); anything else is YAML text.
struct Edit {
  enum class Shape { text, scalar, list, balls };
  Path path;
  std::string value;            // the value as YAML text (Shape::text)
  Shape shape = Shape::text;
  std::vector<double> numbers;  // scalar: 1; list: n; balls: (width + 1) per ball (centre, radius)
  int width = 0;                // balls: coordinates per centre
};

std::string num(double x);

YAML::Node numberNode(double x) { return YAML::Node(num(x)); }

YAML::Node listNode(const double* x, std::size_t n) {
  YAML::Node list(YAML::NodeType::Sequence);
  list.SetStyle(YAML::EmitterStyle::Flow);
  for (std::size_t i = 0; i < n; ++i) list.push_back(numberNode(x[i]));
  return list;
}

YAML::Node materialize(const Edit& e) {
  switch (e.shape) {
    case Edit::Shape::scalar: return numberNode(e.numbers.at(0));
    case Edit::Shape::list: return listNode(e.numbers.data(), e.numbers.size());
    case Edit::Shape::balls: {
      YAML::Node list(YAML::NodeType::Sequence);
      const auto stride = static_cast<std::size_t>(e.width) + 1;
      for (std::size_t k = 0; k + stride <= e.numbers.size(); k += stride) {
        YAML::Node ball(YAML::NodeType::Map);
        ball.SetStyle(YAML::EmitterStyle::Flow);
        ball["center"] = listNode(e.numbers.data() + k, stride - 1);
        ball["radius"] = numberNode(e.numbers[k + stride - 1]);
        list.push_back(ball);
      }
      return list;
    }
    case Edit::Shape::text: break;
  }
  return YAML::Load(e.value);
}

// ---------------------------------------------------------------------------------------------
// Reading the SPEC

class SpecReader {
 public:
  explicit SpecReader(std::string origin) : origin_(std::move(origin)) {}
  const std::string& origin() const { return origin_; }

  [[noreturn]] void fail(const YAML::Node& where, std::string_view path,
                         std::string_view reason) const {
    fail(where.IsDefined() ? where.Mark() : YAML::Mark::null_mark(), path, reason);
  }
  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view path,
                         std::string_view reason) const {
    const std::string line = mark.line >= 0 ? fmt::format(" (line {})", mark.line + 1) : "";
    if (path.empty()) throw Error(fmt::format("{}: {}{}", origin_, reason, line));
    throw Error(fmt::format("{}: {}: {}{}", origin_, path, reason, line));
  }

  void keys(const YAML::Node& n, const std::string& path,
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

  double number(const YAML::Node& n, const std::string& path) const {
    std::optional<double> x;
    if (n.IsScalar() && n.Tag() == "?") x = parseFiniteDouble(n.Scalar());
    if (!x) fail(n, path, fmt::format("must be a finite number, got {}", describe(n)));
    return *x;
  }
  double positive(const YAML::Node& n, const std::string& path) const {
    const double x = number(n, path);
    if (!(x > 0.0)) fail(n, path, fmt::format("must be a number > 0, got {}", describe(n)));
    return x;
  }
  double nonnegative(const YAML::Node& n, const std::string& path) const {
    const double x = number(n, path);
    if (!(x >= 0.0)) fail(n, path, fmt::format("must be a number >= 0, got {}", describe(n)));
    return x;
  }
  long integer(const YAML::Node& n, const std::string& path, long lo, long hi) const {
    std::optional<double> x;
    if (n.IsScalar() && n.Tag() == "?") x = parseFiniteDouble(n.Scalar());
    if (!x || *x != std::floor(*x) || *x < static_cast<double>(lo) ||
        *x > static_cast<double>(hi))
      fail(n, path, fmt::format("must be an integer from {} to {}, got {}", lo, hi, describe(n)));
    return static_cast<long>(*x);
  }
  // [lo, hi] with lo <= hi, or one number (lo = hi).
  std::pair<double, double> range(const YAML::Node& n, const std::string& path) const {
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
  std::vector<double> numbers(const YAML::Node& n, const std::string& path) const {
    if (!n.IsSequence() || n.size() == 0)
      fail(n, path, fmt::format("expected a list of numbers, got {}", describe(n)));
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(number(n[i], fmt::format("{}[{}]", path, i)));
    return out;
  }

 private:
  std::string origin_;
};

// Removes "<origin>: " in front of a scenario message and its "(line L)" (the line of the
// generated text, meaningless to the user); returns the key path it names, if any.
std::string stripScenarioMessage(const std::string& message, const std::string& origin,
                                 std::string* key = nullptr) {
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

// ---------------------------------------------------------------------------------------------
// The plan

struct RandomKey {
  std::string key;
  Path path;
  enum class Kind { uniform, log_uniform, choice } kind = Kind::uniform;
  std::vector<double> lo, hi;  // uniform / log_uniform, per component
  bool vector = false;         // [[lo...], [hi...]]
  YAML::Node choices;          // choice (only read while planning)
};

struct SceneSpec {
  long count = 0;
  long min_obstacles = 1, max_obstacles = 1;
  double min_radius = 0.05, max_radius = 0.05;
  std::optional<double> lateral;  // [m]; default: half of each obstacle's radius
  double along_lo = 0.25, along_hi = 0.75;
  std::optional<double> margin;
  long attempts = kDefaultAttempts;
  bool endpoints = false;
  std::vector<double> region_min, region_max;  // empty: the arm's reach
  double min_distance = 0.0, max_distance = std::numeric_limits<double>::infinity();
  double joint_margin = 0.1;
  double min_singular_value = 0.05;
};

// One column group of runs.csv for a swept key: its names and how a value splits into cells.
struct Columns {
  std::vector<std::string> names;
  bool components = false;  // a list of scalars, one cell each
};

Columns columnsFor(const std::string& key, const std::vector<YAML::Node>& values) {
  std::size_t width = 0;
  bool all_scalar = true, all_lists = true;
  for (const YAML::Node& v : values) {
    all_scalar = all_scalar && v.IsScalar();
    bool scalars = v.IsSequence() && v.size() > 0;
    if (scalars)
      for (std::size_t i = 0; i < v.size(); ++i) scalars = scalars && v[i].IsScalar();
    if (scalars && (width == 0 || width == v.size()))
      width = v.size();
    else
      all_lists = false;
  }
  Columns c;
  if (!all_scalar && all_lists && width > 0) {
    c.components = true;
    for (std::size_t i = 0; i < width; ++i) c.names.push_back(fmt::format("{}[{}]", key, i));
  } else {
    c.names.push_back(key);
  }
  return c;
}

void appendCells(const Columns& c, const YAML::Node& v, std::vector<std::string>& cells) {
  if (c.components) {
    for (std::size_t i = 0; i < v.size(); ++i) cells.push_back(v[i].Scalar());
  } else {
    cells.push_back(v.IsScalar() ? v.Scalar() : flowYaml(v));
  }
}

template <class S>
struct ScenarioDof;
template <int N>
struct ScenarioDof<Scenario<N>> {
  static constexpr int value = N;
};

template <int N>
std::vector<double> toStd(const Vec<N>& v) {
  return std::vector<double>(v.data(), v.data() + N);
}

std::string listYaml(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

// Runs fn(context, i) for i in [begin, end) on `threads` threads (the caller's among them);
// `tick(done)` is called from the calling thread after each item it finishes.
template <class MakeContext, class Fn>
void parallelFor(std::size_t begin, std::size_t end, int threads, MakeContext make, Fn fn,
                 const std::function<void(std::size_t)>& tick = {}) {
  std::atomic<std::size_t> next{begin}, done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&](bool caller) {
    try {
      auto context = make();
      for (;;) {
        const std::size_t i = next.fetch_add(1);
        if (i >= end) break;
        fn(context, i);
        const std::size_t d = done.fetch_add(1) + 1;
        if (caller && tick) tick(d);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!error) error = std::current_exception();
      next.store(end);
    }
  };
  const std::size_t n = end > begin ? end - begin : 0;
  const std::size_t wanted = static_cast<std::size_t>(std::max(threads, 1));
  const int helpers = static_cast<int>(std::min(wanted, std::max<std::size_t>(n, 1))) - 1;
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(helpers));
  for (int t = 0; t < helpers; ++t) pool.emplace_back(work, false);
  work(true);
  for (std::thread& t : pool) t.join();
  if (tick) tick(done.load());
  if (error) std::rethrow_exception(error);
}

}  // namespace

// ---------------------------------------------------------------------------------------------

struct Sweep::Impl {
  std::string origin, name, description;
  std::uint64_t seed = 0;
  int threads = 1;
  std::optional<std::filesystem::path> keep_runs_dir;

  std::string base_yaml;
  int dof = 3;
  bool target_is_map = false;

  std::vector<std::string> variant_names;
  std::vector<std::string> variant_yaml;   // overlays
  std::vector<std::vector<Edit>> grid_edits, sample_edits, scene_edits;
  std::vector<std::vector<std::string>> grid_cells, sample_cells;
  std::vector<std::string> columns;
  bool has_grid = false, has_random = false, has_scenes = false;
  std::vector<SweepScene> scenes;
  double margin = 0.0;
  StuckCriterion stuck;
  double plan_s = 0.0;

  std::size_t G() const { return grid_edits.size(); }
  std::size_t R() const { return sample_edits.size(); }
  std::size_t S() const { return std::max<std::size_t>(scene_edits.size(), 1); }
  std::size_t V() const { return variant_names.size(); }
  std::size_t runs() const { return V() * G() * R() * S(); }

  struct Index {
    std::size_t v, g, r, s;
  };
  Index split(std::size_t run) const {
    Index ix;
    ix.s = run % S();
    run /= S();
    ix.r = run % R();
    run /= R();
    ix.g = run % G();
    ix.v = run / G();
    return ix;
  }

  std::string runName(std::size_t run) const {
    return fmt::format("run{:06}-{}", run, variant_names[split(run).v]);
  }
  std::string runOrigin(std::size_t run) const {
    return fmt::format("{}: run {} ({})", origin, run, runName(run));
  }

  // The run's scenario tree: base, scene, sample, grid point, variant, name.
  YAML::Node build(const YAML::Node& base, const std::vector<YAML::Node>& overlays,
                   std::size_t run) const {
    const Index ix = split(run);
    YAML::Node n = YAML::Clone(base);
    auto apply = [&](const std::vector<Edit>& edits) {
      for (const Edit& e : edits) setAt(n, e.path, materialize(e));
    };
    if (!scene_edits.empty()) apply(scene_edits[ix.s]);
    apply(sample_edits[ix.r]);
    apply(grid_edits[ix.g]);
    if (overlays[ix.v].IsMap()) mergeInto(n, overlays[ix.v]);
    n["name"] = runName(run);
    return n;
  }

  std::vector<YAML::Node> loadOverlays() const {
    std::vector<YAML::Node> out;
    for (const std::string& y : variant_yaml) out.push_back(YAML::Load(y));
    return out;
  }

  std::vector<std::string> parameterValues(std::size_t run) const {
    const Index ix = split(run);
    std::vector<std::string> out = grid_cells[ix.g];
    out.insert(out.end(), sample_cells[ix.r].begin(), sample_cells[ix.r].end());
    return out;
  }
};

namespace {

// ---------------------------------------------------------------------------------------------
// Scenes

template <int N>
struct SceneContext {
  const Scenario<N>& base;
  const Model<N>& model;
  const SceneSpec& spec;
  double margin;
  bool target_is_map;
};

template <int N>
Vec<N> fromStd(const std::vector<double>& v) {
  Vec<N> out;
  for (int i = 0; i < N; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

// A tool point drawn in the region, reachable on the IK branch, at least joint_margin inside the
// joint limits and away from singularities.
template <int N>
std::optional<Vec<N>> drawPoint(Rng& rng, const SceneContext<N>& c, const Vec<N>& lo,
                                const Vec<N>& hi) {
  for (int k = 0; k < kPointTries; ++k) {
    Vec<N> x;
    for (int i = 0; i < N; ++i) x[i] = toMicrons(rng.uniform(lo[i], hi[i]));
    Vec<N> q;
    if (!inverseKinematicsUnchecked(c.model, x, q)) continue;
    bool ok = true;
    for (int i = 0; i < N; ++i)
      ok = ok && q[i] >= c.model.params.q_min[i] + c.spec.joint_margin &&
           q[i] <= c.model.params.q_max[i] - c.spec.joint_margin;
    if (!ok) continue;
    const Mat<N> J = toolJacobian(c.model, q);
    Eigen::SelfAdjointEigenSolver<Mat<N>> eig;
    eig.computeDirect(Mat<N>(J * J.transpose()), Eigen::EigenvaluesOnly);
    const double sigma = std::sqrt(std::max(eig.eigenvalues()[0], 0.0));
    if (sigma < c.spec.min_singular_value) continue;
    return x;
  }
  return std::nullopt;
}

// A unit vector perpendicular to d (random side).
template <int N>
Vec<N> sideways(Rng& rng, const Vec<N>& d, double& magnitude_fraction) {
  const Vec<N> u = d.normalized();
  if constexpr (N == 2) {
    const double t = rng.uniform(-1.0, 1.0);  // along the normal, uniform on [-1, 1]
    magnitude_fraction = std::abs(t);
    const Vec<N> normal(-u[1], u[0]);
    return t < 0.0 ? Vec<N>(-normal) : normal;
  } else {
    int least = 0;
    for (int i = 1; i < 3; ++i)
      if (std::abs(u[i]) < std::abs(u[least])) least = i;
    const Vec3 e1 = u.cross(Vec3::Unit(least)).normalized();
    const Vec3 e2 = u.cross(e1);
    const double a = rng.uniform(0.0, 2.0 * kPi);
    magnitude_fraction = std::sqrt(rng.uniform());  // uniform over the disc
    return std::cos(a) * e1 + std::sin(a) * e2;
  }
}

template <int N>
bool clearOf(const Vec<N>& c, double need, const Vec<N>& start, const Target<N>& target,
             double horizon) {
  if ((c - start).norm() < need) return false;
  if (target.motion == TargetMotion::fixed) return (c - target.position).norm() >= need;
  for (int k = 0; k <= kTargetPathSamples; ++k) {
    const double t = horizon * k / kTargetPathSamples;
    if ((c - target.positionAt(t)).norm() < need) return false;
  }
  return true;
}

// Draws scene `index`; returns its edits, or the last reason it failed.
template <int N>
std::optional<std::pair<SweepScene, std::vector<Edit>>> drawScene(
    const SceneContext<N>& c, std::uint64_t seed, std::size_t index, const YAML::Node& base_node,
    const std::string& origin, std::string& reason) {
  Rng rng(seed, kStreamScene, index);
  const SceneSpec& sp = c.spec;
  Vec<N> lo = Vec<N>::Zero(), hi = Vec<N>::Zero();
  if (sp.endpoints) {
    if (!sp.region_min.empty()) {
      lo = fromStd<N>(sp.region_min);
      hi = fromStd<N>(sp.region_max);
    } else {
      const ArmParameters<N>& a = c.model.params;
      double reach = 0.0;
      for (int i = (N == 3 ? 1 : 0); i < N; ++i)
        reach += a.links[static_cast<std::size_t>(i)].length;
      lo = Vec<N>::Constant(-reach);
      hi = Vec<N>::Constant(reach);
      if constexpr (N == 3) {
        lo[2] += a.base_height;
        hi[2] += a.base_height;
      }
    }
  }
  double horizon = c.base.duration;
  if (c.base.target.motion == TargetMotion::circle && c.base.target.omega != 0.0)
    horizon = std::min(horizon, 2.0 * kPi / std::abs(c.base.target.omega));

  for (long attempt = 1; attempt <= sp.attempts; ++attempt) {
    Vec<N> start = c.base.start_x;
    Target<N> target = c.base.target;
    if (sp.endpoints) {
      const std::optional<Vec<N>> a = drawPoint<N>(rng, c, lo, hi);
      const std::optional<Vec<N>> b = a ? drawPoint<N>(rng, c, lo, hi) : std::nullopt;
      if (!a || !b) {
        reason = fmt::format("no reachable start/target point found in scenes.endpoints.region "
                             "after {} draws", kPointTries);
        return std::nullopt;  // the region itself is the problem: more attempts will not help
      }
      const double d = (*b - *a).norm();
      if (d < sp.min_distance || d > sp.max_distance) {
        reason = "start and target not within scenes.endpoints.distance";
        continue;
      }
      start = *a;
      target.position = *b;
    }
    const Vec<N> seg = target.position - start;
    if (seg.norm() <= 0.0) {
      reason = "start and target coincide";
      continue;
    }
    SweepScene scene;
    scene.start = toStd<N>(start);
    scene.target = toStd<N>(target.position);
    scene.attempts = static_cast<int>(attempt);
    const long n = rng.integer(sp.min_obstacles, sp.max_obstacles);
    bool placed = true;
    for (long k = 0; k < n && placed; ++k) {
      placed = false;
      for (int t = 0; t < kObstacleTries; ++t) {
        const double r = std::clamp(toMicrons(rng.uniform(sp.min_radius, sp.max_radius)),
                                    sp.min_radius, sp.max_radius);
        const double s = rng.uniform(sp.along_lo, sp.along_hi);
        double fraction = 0.0;
        const Vec<N> dir = sideways<N>(rng, seg, fraction);
        const double lateral = sp.lateral ? *sp.lateral : 0.5 * r;
        Vec<N> centre = start + s * seg + (lateral * fraction) * dir;
        for (int i = 0; i < N; ++i) centre[i] = toMicrons(centre[i]);
        if (!clearOf<N>(centre, r + c.margin, start, target, horizon)) continue;
        scene.obstacles.push_back(SweepScene::Ball{toStd<N>(centre), r});
        placed = true;
        break;
      }
    }
    if (!placed) {
      reason = fmt::format("could not place an obstacle clear of the start and the target (radius "
                           "+ margin {:g} m)", c.margin);
      continue;
    }

    std::vector<Edit> edits;
    if (sp.endpoints) {
      edits.push_back(Edit{*parsePath("start"), "", Edit::Shape::list, scene.start, 0});
      edits.push_back(Edit{*parsePath(c.target_is_map ? "target.position" : "target"), "",
                           Edit::Shape::list, scene.target, 0});
    }
    Edit balls{*parsePath("obstacles"), "", Edit::Shape::balls, {}, N};
    for (const SweepScene::Ball& b : scene.obstacles) {
      balls.numbers.insert(balls.numbers.end(), b.center.begin(), b.center.end());
      balls.numbers.push_back(b.radius);
    }
    edits.push_back(std::move(balls));

    // The scene must make a valid scenario of the base.
    try {
      YAML::Node node = YAML::Clone(base_node);
      for (const Edit& e : edits) setAt(node, e.path, materialize(e));
      node["name"] = "scene";
      parseScenario(dumpYaml(node), origin);
    } catch (const Error& e) {
      reason = stripScenarioMessage(e.what(), origin);
      continue;
    }
    return std::make_pair(std::move(scene), std::move(edits));
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Running

// The steps the stuck test looks at: every `stride`-th and the last. Without --keep-runs exactly
// these are recorded; with it (every step recorded) the test sees the same ones, so runs.csv does
// not depend on --keep-runs.
int stuckStride(const StuckCriterion& c, double dt) {
  return static_cast<int>(std::clamp(std::floor(c.window / kStuckSamples / dt), 1.0, 1e9));
}

template <int N>
bool stuckAtEnd(const std::vector<StepRecord<N>>& records, const StuckCriterion& c, double dt) {
  if (records.empty()) return false;
  const StepRecord<N>& last = records.back();
  if (last.t < c.window) return false;
  const long stride = stuckStride(c, dt);
  for (auto it = records.rbegin(); it != records.rend() && it->t >= last.t - c.window - 1e-12;
       ++it) {
    if (it != records.rbegin() && std::lround(it->t / dt) % stride != 0) continue;
    if ((it->x - last.x).norm() > c.distance) return false;
  }
  return true;
}

template <int N>
void runOne(const Scenario<N>& given, const StuckCriterion& stuck,
            const std::optional<std::filesystem::path>& keep, SweepOutcome& out) {
  Scenario<N> sc = given;
  if (!keep) sc.record_every = stuckStride(stuck, sc.dt);
  SimResult<N> result = simulate(sc);
  out.metrics = result.metrics;
  out.status = result.metrics.status;
  if (result.metrics.error)
    out.error = fmt::format("step {}, t = {} s: {}", result.metrics.error->step,
                            result.metrics.error->time, result.metrics.error->reason);
  out.stuck =
      out.status == 0 && !out.metrics.reached && stuckAtEnd<N>(result.records, stuck, sc.dt);
  out.obstacles = static_cast<int>(sc.obstacles.size());
  out.start = toStd<N>(sc.start_x);
  out.target = toStd<N>(sc.target.position);
  if (keep) {
    const std::filesystem::path dir = *keep / sc.name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(fmt::format("{}: cannot create: {}", dir.string(), ec.message()));
    writeFileAtomically(dir / "trajectory.csv", trajectoryCsv(result));
    writeFileAtomically(dir / "summary.json", summaryJson(sc, result).dump(2) + "\n");
  }
}

nlohmann::ordered_json optJson(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

void statsJson(nlohmann::ordered_json& j, const SweepStats& s) {
  j["runs"] = s.runs;
  j["valid_runs"] = s.valid;
  j["invalid_runs"] = s.invalid;
  j["failed_runs"] = s.failed;
  j["success_rate"] = optJson(s.success_rate);
  j["collision_rate"] = optJson(s.collision_rate);
  j["trap_rate"] = optJson(s.trap_rate);
  j["trap_detected_rate"] = optJson(s.trap_detected_rate);
  j["stuck_rate"] = optJson(s.stuck_rate);
  j["reached_rate"] = optJson(s.reached_rate);
  j["timeout_rate"] = optJson(s.timeout_rate);
  j["failure_rate"] = optJson(s.failure_rate);
  j["mean_time_to_reach"] = optJson(s.mean_time_to_reach);
  j["mean_time_to_success"] = optJson(s.mean_time_to_success);
  j["mean_min_clearance"] = optJson(s.mean_min_clearance);
  j["steps"] = s.steps;
  j["run_seconds"] = s.run_seconds;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Classification and statistics

bool sweepCollided(const SweepOutcome& o) {
  return o.status != 2 && o.metrics.min_clearance && *o.metrics.min_clearance < 0.0;
}
bool sweepSucceeded(const SweepOutcome& o) {
  return o.status == 0 && o.metrics.reached && !sweepCollided(o);
}
bool sweepTrapped(const SweepOutcome& o) {
  return o.status != 2 && (o.metrics.trap_detected || (o.stuck && !o.metrics.reached));
}
bool sweepTimedOut(const SweepOutcome& o) {
  return o.status == 0 && !o.metrics.reached && !o.stuck;
}

SweepStats computeSweepStats(std::span<const SweepOutcome> outcomes) {
  SweepStats s;
  double reach_time = 0.0, success_time = 0.0, clearance = 0.0;
  long with_clearance = 0;
  for (const SweepOutcome& o : outcomes) {
    ++s.runs;
    if (o.status == 2) {
      ++s.invalid;
      continue;
    }
    ++s.valid;
    if (o.status == 3) ++s.failed;
    if (sweepSucceeded(o)) {
      ++s.succeeded;
      if (o.metrics.time_to_reach) success_time += *o.metrics.time_to_reach;
    }
    if (sweepCollided(o)) ++s.collided;
    if (sweepTrapped(o)) ++s.trapped;
    if (o.metrics.trap_detected) ++s.trap_detected;
    if (o.stuck && !o.metrics.reached) ++s.stuck;
    if (sweepTimedOut(o)) ++s.timed_out;
    if (o.metrics.reached) {
      ++s.reached;
      if (o.metrics.time_to_reach) reach_time += *o.metrics.time_to_reach;
    }
    if (o.metrics.min_clearance) {
      clearance += *o.metrics.min_clearance;
      ++with_clearance;
    }
    s.steps += o.metrics.steps;
    s.run_seconds += o.metrics.wall_time_s;
  }
  if (s.valid > 0) {
    const auto rate = [&](long k) { return static_cast<double>(k) / static_cast<double>(s.valid); };
    s.success_rate = rate(s.succeeded);
    s.collision_rate = rate(s.collided);
    s.trap_rate = rate(s.trapped);
    s.trap_detected_rate = rate(s.trap_detected);
    s.stuck_rate = rate(s.stuck);
    s.reached_rate = rate(s.reached);
    s.timeout_rate = rate(s.timed_out);
    s.failure_rate = rate(s.failed);
  }
  if (s.reached > 0) s.mean_time_to_reach = reach_time / static_cast<double>(s.reached);
  if (s.succeeded > 0) s.mean_time_to_success = success_time / static_cast<double>(s.succeeded);
  if (with_clearance > 0) s.mean_min_clearance = clearance / static_cast<double>(with_clearance);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Planning

Sweep::Sweep(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Sweep::Sweep(Sweep&&) noexcept = default;
Sweep& Sweep::operator=(Sweep&&) noexcept = default;
Sweep::~Sweep() = default;

Sweep Sweep::load(const std::filesystem::path& spec, const SweepOptions& options) {
  const std::string origin = spec.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec, ec))
    throw Error(fmt::format("{}: cannot read the sweep SPEC: {}", origin,
                            std::filesystem::exists(spec, ec) ? "not a regular file"
                                                              : "no such file"));
  if (std::filesystem::file_size(spec, ec) > kMaxSpecBytes)
    throw Error(fmt::format("{}: the SPEC is larger than {} bytes", origin, kMaxSpecBytes));
  std::ifstream in(spec, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the sweep SPEC", origin));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse(text, origin, options);
}

namespace {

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

}  // namespace

Sweep Sweep::parse(const std::string& yaml_text, const std::string& origin,
                   const SweepOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  auto impl = std::make_unique<Impl>();
  Impl& p = *impl;
  p.origin = origin;
  const SpecReader r(origin);

  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark, "", fmt::format("malformed YAML: {}", e.msg));
  }
  if (docs.size() != 1 || !docs[0].IsMap())
    r.fail(YAML::Mark::null_mark(), "",
           "a sweep SPEC is one YAML mapping with base and any of grid, random, scenes, "
           "variants");
  const YAML::Node top = docs[0];
  try {
    r.keys(top, "", {"name", "description", "seed", "threads", "base", "grid", "random", "scenes",
                     "variants", "stuck"});

    // name, description, seed
    if (const YAML::Node n = top["name"]) {
      if (!n.IsScalar()) r.fail(n, "name", "must be a text");
      p.name = n.Scalar();
    } else {
      p.name = std::filesystem::path(origin).stem().string();
    }
    if (const YAML::Node n = top["description"]) {
      if (!n.IsScalar()) r.fail(n, "description", "must be a text");
      p.description = n.Scalar();
    }
    if (options.seed) {
      p.seed = *options.seed;
    } else if (const YAML::Node n = top["seed"]) {
      const std::string s = n.IsScalar() ? n.Scalar() : "";
      const bool digits =
          !s.empty() && s.size() <= 20 && n.Tag() == "?" &&
          std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
      errno = 0;
      const unsigned long long v = digits ? std::strtoull(s.c_str(), nullptr, 10) : 0;
      if (!digits || errno == ERANGE)
        r.fail(n, "seed",
               fmt::format("must be an integer from 0 to 2^64 - 1, got {}", describe(n)));
      p.seed = v;
    }
    int threads = options.threads;
    if (threads <= 0)
      if (const YAML::Node n = top["threads"])
        threads = static_cast<int>(r.integer(n, "threads", 1, 1024));
    if (threads <= 0) threads = static_cast<int>(std::thread::hardware_concurrency());
    p.threads = std::max(threads, 1);
    p.keep_runs_dir = options.keep_runs_dir;

    if (const YAML::Node n = top["stuck"]) {
      r.keys(n, "stuck", {"window", "distance"});
      if (n["window"]) p.stuck.window = r.positive(n["window"], "stuck.window");
      if (n["distance"]) p.stuck.distance = r.positive(n["distance"], "stuck.distance");
    }

    // base
    const YAML::Node base_entry = top["base"];
    if (!base_entry) r.fail(top, "base", "missing; expected a scenario (a mapping, inline) or the "
                                         "path of a scenario file");
    YAML::Node base;
    if (base_entry.IsScalar()) {
      std::filesystem::path file = base_entry.Scalar();
      if (file.is_relative()) file = std::filesystem::path(origin).parent_path() / file;
      std::ifstream in(file, std::ios::binary);
      if (!in)
        r.fail(base_entry, "base", fmt::format("cannot read the scenario file {}", file.string()));
      const std::string text((std::istreambuf_iterator<char>(in)),
                             std::istreambuf_iterator<char>());
      try {
        base = YAML::Load(text);
      } catch (const YAML::ParserException& e) {
        r.fail(base_entry, "base", fmt::format("{}: malformed YAML: {}", file.string(), e.msg));
      }
    } else if (base_entry.IsMap()) {
      base = YAML::Clone(base_entry);
    } else {
      r.fail(base_entry, "base",
             fmt::format("expected a scenario (a mapping) or a file path, got {}",
                         describe(base_entry)));
    }
    if (!base.IsMap()) r.fail(base_entry, "base", "the scenario is not a mapping");
    base["name"] = "base";
    p.base_yaml = dumpYaml(base);
    const AnyScenario base_sc = checkedScenario(r, p.base_yaml, "base", base_entry,
                                                base_entry.IsMap() ? base_entry : YAML::Node());
    p.dof = std::holds_alternative<Scenario<3>>(base_sc) ? 3 : 2;
    p.target_is_map = base["target"].IsMap();

    // variants
    if (const YAML::Node vs = top["variants"]) {
      if (!vs.IsSequence() || vs.size() == 0)
        r.fail(vs, "variants", fmt::format("expected a list of {{name, <overlay keys>...}}, got {}",
                                           describe(vs)));
      for (std::size_t i = 0; i < vs.size(); ++i) {
        const YAML::Node v = vs[i];
        const std::string path = fmt::format("variants[{}]", i);
        if (!v.IsMap())
          r.fail(v, path, fmt::format("expected a mapping with name and overlay keys, got {}",
                                      describe(v)));
        const YAML::Node nm = v["name"];
        if (!nm || !nm.IsScalar()) r.fail(v, path + ".name", "missing; every variant needs a name");
        const std::string name = nm.Scalar();
        static const std::regex safe(R"([A-Za-z0-9_.+-]{1,64})");
        if (!std::regex_match(name, safe) || name == "." || name == "..")
          r.fail(nm, path + ".name",
                 fmt::format("\"{}\" must be 1 to 64 letters, digits or _ . + -", printableExcerpt(name)));
        const auto& names = p.variant_names;
        if (std::find(names.begin(), names.end(), name) != names.end())
          r.fail(nm, path + ".name", fmt::format("another variant is also named '{}'", name));
        YAML::Node overlay(YAML::NodeType::Map);
        for (auto it = v.begin(); it != v.end(); ++it) {
          if (!it->first.IsScalar()) r.fail(it->first, path, "a key must be a plain name");
          const std::string k = it->first.Scalar();
          if (k == "name") continue;
          if (!parsePath(k)) r.fail(it->first, path + "." + k, "not a key path (like "
                                                               "controller.repulsion.gain)");
          overlay[k] = YAML::Clone(it->second);
        }
        // Dry run on the base.
        YAML::Node trial = YAML::Clone(base);
        try {
          mergeInto(trial, overlay);
        } catch (const Error& e) {
          r.fail(v, path, e.what());
        }
        const AnyScenario vsc = checkedScenario(r, dumpYaml(trial),
                                                fmt::format("{} ({})", path, name), v,
                                                YAML::Node());
        if ((std::holds_alternative<Scenario<3>>(vsc) ? 3 : 2) != p.dof)
          r.fail(v, path, "a sweep runs one arm; a variant cannot change robot.model");
        p.variant_names.push_back(name);
        p.variant_yaml.push_back(dumpYaml(overlay));
      }
    } else {
      p.variant_names.push_back("base");
      p.variant_yaml.push_back("{}");
    }

    // scenes
    SceneSpec sp;
    if (const YAML::Node s = top["scenes"]) {
      r.keys(s, "scenes", {"count", "obstacles", "radius", "lateral", "along", "margin", "attempts",
                           "endpoints"});
      if (!s["count"]) r.fail(s, "scenes.count", "missing; how many scenes to generate");
      sp.count = r.integer(s["count"], "scenes.count", 1, static_cast<long>(kMaxRuns));
      if (const YAML::Node n = s["obstacles"]) {
        const auto [lo, hi] = r.range(n, "scenes.obstacles");
        if (lo != std::floor(lo) || hi != std::floor(hi) || lo < 0 || hi > 1000)
          r.fail(n, "scenes.obstacles", "expected [min, max] whole numbers from 0 to 1000");
        sp.min_obstacles = static_cast<long>(lo);
        sp.max_obstacles = static_cast<long>(hi);
      }
      if (const YAML::Node n = s["radius"]) {
        std::tie(sp.min_radius, sp.max_radius) = r.range(n, "scenes.radius");
        if (!(sp.min_radius > 0.0)) r.fail(n, "scenes.radius", "radii must be > 0");
      }
      if (const YAML::Node n = s["lateral"]) sp.lateral = r.nonnegative(n, "scenes.lateral");
      if (const YAML::Node n = s["along"]) {
        std::tie(sp.along_lo, sp.along_hi) = r.range(n, "scenes.along");
        if (sp.along_lo < 0.0 || sp.along_hi > 1.0)
          r.fail(n, "scenes.along", "fractions of the start-target segment, within [0, 1]");
      }
      if (const YAML::Node n = s["margin"]) sp.margin = r.nonnegative(n, "scenes.margin");
      if (const YAML::Node n = s["attempts"])
        sp.attempts = r.integer(n, "scenes.attempts", 1, 1000000);
      if (const YAML::Node e = s["endpoints"]) {
        r.keys(e, "scenes.endpoints", {"region", "distance", "joint_margin", "min_singular_value"});
        sp.endpoints = true;
        if (const YAML::Node g = e["region"]) {
          r.keys(g, "scenes.endpoints.region", {"min", "max"});
          if (!g["min"] || !g["max"])
            r.fail(g, "scenes.endpoints.region", "expected {min: [...], max: [...]}");
          sp.region_min = r.numbers(g["min"], "scenes.endpoints.region.min");
          sp.region_max = r.numbers(g["max"], "scenes.endpoints.region.max");
          for (const auto* v : {&sp.region_min, &sp.region_max})
            if (v->size() != static_cast<std::size_t>(p.dof))
              r.fail(g, "scenes.endpoints.region",
                     fmt::format("min and max need {} coordinates each", p.dof));
          for (int i = 0; i < p.dof; ++i)
            if (sp.region_min[static_cast<std::size_t>(i)] >
                sp.region_max[static_cast<std::size_t>(i)])
              r.fail(g, "scenes.endpoints.region", "min must be <= max in every coordinate");
        }
        if (const YAML::Node n = e["distance"])
          std::tie(sp.min_distance, sp.max_distance) = r.range(n, "scenes.endpoints.distance");
        if (const YAML::Node n = e["joint_margin"])
          sp.joint_margin = r.nonnegative(n, "scenes.endpoints.joint_margin");
        if (const YAML::Node n = e["min_singular_value"])
          sp.min_singular_value = r.nonnegative(n, "scenes.endpoints.min_singular_value");
      }
      // Default margin: the largest repulsion range of the base and the variants, plus the
      // success tolerance.
      double range = 0.0, tolerance = 0.0;
      const std::vector<YAML::Node> overlays = [&] {
        std::vector<YAML::Node> out;
        for (const std::string& y : p.variant_yaml) out.push_back(YAML::Load(y));
        return out;
      }();
      for (const YAML::Node& o : overlays) {
        YAML::Node trial = YAML::Clone(base);
        mergeInto(trial, o);
        const AnyScenario sc = parseScenario(dumpYaml(trial), origin);
        std::visit([&](const auto& x) {
          if (x.controller.repulsion.enabled) range = std::max(range, x.controller.repulsion.range);
          tolerance = std::max(tolerance, x.tolerance);
        }, sc);
      }
      p.margin = sp.margin ? *sp.margin : range + tolerance;
      p.has_scenes = true;

      // Generate, in parallel; scene i from stream (seed, scene, i).
      p.scenes.resize(static_cast<std::size_t>(sp.count));
      p.scene_edits.resize(static_cast<std::size_t>(sp.count));
      std::vector<std::string> failures(static_cast<std::size_t>(sp.count));
      const std::string scene_origin = fmt::format("{}: scenes", origin);
      std::visit([&](const auto& bsc) {
        constexpr int N = ScenarioDof<std::decay_t<decltype(bsc)>>::value;
        const Model<N> model = buildModel(bsc.arm);
        const SceneContext<N> ctx{bsc, model, sp, p.margin, p.target_is_map};
        parallelFor(0, static_cast<std::size_t>(sp.count), p.threads,
                    [&] { return YAML::Load(p.base_yaml); },
                    [&](YAML::Node& base_node, std::size_t i) {
                      std::string reason;
                      auto drawn = drawScene<N>(ctx, p.seed, i, base_node, scene_origin, reason);
                      if (drawn) {
                        p.scenes[i] = std::move(drawn->first);
                        p.scene_edits[i] = std::move(drawn->second);
                      } else {
                        failures[i] = reason.empty() ? "no valid scene" : reason;
                      }
                    });
      }, base_sc);
      for (std::size_t i = 0; i < failures.size(); ++i)
        if (!failures[i].empty())
          r.fail(s, "scenes", fmt::format("scene {}: no valid scene after {} attempts: {}", i,
                                          sp.attempts, failures[i]));
    }

    // A swept key must name a scenario key: a dry run on the base (plus scene 0) with one value
    // rejects typos ("unknown key") and impossible paths here rather than in every run.
    auto dryRun = [&](const YAML::Node& where, const std::string& spec_path, const Path& path,
                      const YAML::Node& value) {
      YAML::Node trial = YAML::Clone(base);
      try {
        if (!p.scene_edits.empty())
          for (const Edit& e : p.scene_edits[0]) setAt(trial, e.path, materialize(e));
        setAt(trial, path, value);
      } catch (const Error& e) {
        r.fail(where, spec_path, e.what());
      }
      trial["name"] = "trial";
      const std::string trial_origin = fmt::format("{}: {}", origin, spec_path);
      try {
        const AnyScenario sc = parseScenario(dumpYaml(trial), trial_origin);
        if ((std::holds_alternative<Scenario<3>>(sc) ? 3 : 2) != p.dof)
          r.fail(where, spec_path, "a sweep runs one arm; robot.model cannot change");
      } catch (const Error& e) {
        const std::string m = stripScenarioMessage(e.what(), trial_origin);
        if (m.find(": unknown key") != std::string::npos) r.fail(where, spec_path, m);
      }
    };
    auto sweptPath = [&](const YAML::Node& key, const std::string& parent) {
      if (!key.IsScalar()) r.fail(key, parent, "a key must be a key path");
      const std::string k = key.Scalar();
      const std::optional<Path> path = parsePath(k);
      if (!path) r.fail(key, parent + "." + k, "not a key path (like controller.repulsion.gain, "
                                               "obstacles[0].center or start[2])");
      if (path->front().key == "name")
        r.fail(key, parent + "." + k, "the runs' names are set by the sweep");
      return *path;
    };

    // random
    std::vector<RandomKey> random;
    long samples = 1;
    if (const YAML::Node rn = top["random"]) {
      if (!rn.IsMap()) r.fail(rn, "random", fmt::format("expected a mapping with samples and key "
                                                        "paths, got {}", describe(rn)));
      if (!rn["samples"]) r.fail(rn, "random.samples", "missing; how many random samples");
      samples = r.integer(rn["samples"], "random.samples", 1, static_cast<long>(kMaxRuns));
      for (auto it = rn.begin(); it != rn.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == "samples") continue;
        RandomKey k;
        k.path = sweptPath(it->first, "random");
        k.key = it->first.Scalar();
        const std::string kp = "random." + k.key;
        for (const RandomKey& other : random)
          if (other.key == k.key) r.fail(it->first, kp, "duplicate key");
        const YAML::Node d = it->second;
        if (!d.IsMap() || d.size() != 1)
          r.fail(d, kp, "expected one of {uniform: [lo, hi]}, {log_uniform: [lo, hi]}, "
                        "{choice: [...]}");
        r.keys(d, kp, {"uniform", "log_uniform", "choice"});
        if (const YAML::Node c = d["choice"]) {
          k.kind = RandomKey::Kind::choice;
          if (!c.IsSequence() || c.size() == 0)
            r.fail(c, kp + ".choice", fmt::format("expected a non-empty list of values, got {}",
                                                  describe(c)));
          k.choices = c;
        } else {
          const bool log = bool(d["log_uniform"]);
          k.kind = log ? RandomKey::Kind::log_uniform : RandomKey::Kind::uniform;
          const YAML::Node u = log ? d["log_uniform"] : d["uniform"];
          const std::string up = kp + (log ? ".log_uniform" : ".uniform");
          if (!u.IsSequence() || u.size() != 2)
            r.fail(u, up, fmt::format("expected [lo, hi] (numbers, or two lists for a vector), "
                                      "got {}", describe(u)));
          if (u[0].IsSequence()) {
            k.vector = true;
            k.lo = r.numbers(u[0], up + "[0]");
            k.hi = r.numbers(u[1], up + "[1]");
            if (k.lo.size() != k.hi.size())
              r.fail(u, up, "lo and hi need as many components each");
          } else {
            k.lo = {r.number(u[0], up + "[0]")};
            k.hi = {r.number(u[1], up + "[1]")};
          }
          for (std::size_t i = 0; i < k.lo.size(); ++i) {
            if (k.lo[i] > k.hi[i]) r.fail(u, up, "lo must be <= hi");
            if (log && !(k.lo[i] > 0.0)) r.fail(u, up, "log_uniform needs lo > 0");
          }
        }
        random.push_back(std::move(k));
      }
      if (random.empty()) r.fail(rn, "random", "no key path to sample; add e.g. "
                                               "controller.stiffness: {uniform: [2, 8]}");
      p.has_random = true;
    }

    // Draw the samples: sample i from stream (seed, sample, i), keys in the SPEC's order.
    std::vector<std::vector<YAML::Node>> drawn(static_cast<std::size_t>(samples));
    for (long i = 0; i < samples && p.has_random; ++i) {
      Rng rng(p.seed, kStreamSample, static_cast<std::uint64_t>(i));
      for (const RandomKey& k : random) {
        YAML::Node v;
        if (k.kind == RandomKey::Kind::choice) {
          v = YAML::Clone(k.choices[static_cast<std::size_t>(
              rng.integer(0, static_cast<long>(k.choices.size()) - 1))]);
        } else {
          std::vector<double> x(k.lo.size());
          for (std::size_t c = 0; c < x.size(); ++c) {
            const double u = rng.uniform();
            x[c] = k.kind == RandomKey::Kind::uniform
                       ? k.lo[c] + (k.hi[c] - k.lo[c]) * u
                       : std::exp(std::log(k.lo[c]) + (std::log(k.hi[c]) - std::log(k.lo[c])) * u);
            x[c] = std::clamp(toSignificant(x[c]), k.lo[c], k.hi[c]);
          }
          v = YAML::Load(k.vector ? listYaml(x) : num(x[0]));
        }
        drawn[static_cast<std::size_t>(i)].push_back(v);
      }
    }
    std::vector<Columns> random_columns;
    for (std::size_t k = 0; k < random.size(); ++k) {
      std::vector<YAML::Node> values;
      if (random[k].kind == RandomKey::Kind::choice)
        for (std::size_t i = 0; i < random[k].choices.size(); ++i)
          values.push_back(random[k].choices[i]);
      else
        for (const auto& d : drawn) values.push_back(d[k]);
      random_columns.push_back(columnsFor(random[k].key, values));
      if (!drawn.empty())
        dryRun(top["random"], "random." + random[k].key, random[k].path, drawn[0][k]);
    }
    for (long i = 0; i < samples; ++i) {
      std::vector<Edit> edits;
      std::vector<std::string> cells;
      for (std::size_t k = 0; k < random.size(); ++k) {
        const YAML::Node& v = drawn[static_cast<std::size_t>(i)][k];
        Edit e{random[k].path, flowYaml(v), Edit::Shape::text, {}, 0};
        if (random[k].kind != RandomKey::Kind::choice) {  // numbers: no YAML parse per run
          e.shape = random[k].vector ? Edit::Shape::list : Edit::Shape::scalar;
          if (random[k].vector)
            for (std::size_t c = 0; c < v.size(); ++c)
              e.numbers.push_back(*parseFiniteDouble(v[c].Scalar()));
          else
            e.numbers.push_back(*parseFiniteDouble(v.Scalar()));
        }
        edits.push_back(std::move(e));
        appendCells(random_columns[k], v, cells);
      }
      p.sample_edits.push_back(std::move(edits));
      p.sample_cells.push_back(std::move(cells));
    }

    // grid: the Cartesian product, the first key varying slowest.
    std::vector<Path> grid_paths;
    std::vector<std::vector<YAML::Node>> grid_values;
    std::vector<Columns> grid_columns;
    if (const YAML::Node gn = top["grid"]) {
      if (!gn.IsMap() || gn.size() == 0)
        r.fail(gn, "grid", fmt::format("expected a mapping of key paths to lists of values, got {}",
                                       describe(gn)));
      std::vector<std::string> seen;
      for (auto it = gn.begin(); it != gn.end(); ++it) {
        const Path path = sweptPath(it->first, "grid");
        const std::string k = it->first.Scalar();
        if (std::find(seen.begin(), seen.end(), k) != seen.end())
          r.fail(it->first, "grid." + k, "duplicate key");
        for (const RandomKey& rk : random)
          if (rk.key == k) r.fail(it->first, "grid." + k, "is also under random:");
        seen.push_back(k);
        const YAML::Node list = it->second;
        if (!list.IsSequence() || list.size() == 0)
          r.fail(list, "grid." + k, fmt::format("expected a non-empty list of values, got {}",
                                                describe(list)));
        std::vector<YAML::Node> values;
        for (std::size_t i = 0; i < list.size(); ++i) values.push_back(list[i]);
        dryRun(list, "grid." + k, path, values[0]);
        grid_paths.push_back(path);
        grid_columns.push_back(columnsFor(k, values));
        grid_values.push_back(std::move(values));
      }
      p.has_grid = true;
    }
    double points = 1.0;
    for (const auto& v : grid_values) points *= static_cast<double>(v.size());
    const double total = points * static_cast<double>(samples) *
                         static_cast<double>(std::max<std::size_t>(p.scenes.size(), 1)) *
                         static_cast<double>(p.variant_names.size());
    if (total > kMaxRuns)
      r.fail(top, "", fmt::format("{:.3g} runs (grid x samples x scenes x variants); at most {:g}",
                                  total, kMaxRuns));
    const auto G = static_cast<std::size_t>(points);
    for (std::size_t g = 0; g < G; ++g) {
      std::vector<Edit> edits;
      std::vector<std::string> cells;
      std::size_t rest = g;
      std::vector<std::size_t> pick(grid_values.size());
      for (std::size_t k = grid_values.size(); k-- > 0;) {
        pick[k] = rest % grid_values[k].size();
        rest /= grid_values[k].size();
      }
      for (std::size_t k = 0; k < grid_values.size(); ++k) {
        const YAML::Node& v = grid_values[k][pick[k]];
        edits.push_back(Edit{grid_paths[k], flowYaml(v), Edit::Shape::text, {}, 0});
        appendCells(grid_columns[k], v, cells);
      }
      p.grid_edits.push_back(std::move(edits));
      p.grid_cells.push_back(std::move(cells));
    }
    for (const Columns& c : grid_columns)
      p.columns.insert(p.columns.end(), c.names.begin(), c.names.end());
    for (const Columns& c : random_columns)
      p.columns.insert(p.columns.end(), c.names.begin(), c.names.end());
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: cannot read the YAML: {}", origin, e.what()));
  }
  p.plan_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return Sweep(std::move(impl));
}

// ---------------------------------------------------------------------------------------------
// Accessors

const std::string& Sweep::name() const { return impl_->name; }
std::uint64_t Sweep::seed() const { return impl_->seed; }
int Sweep::threads() const { return impl_->threads; }
std::size_t Sweep::runCount() const { return impl_->runs(); }
std::size_t Sweep::gridPoints() const { return impl_->G(); }
std::size_t Sweep::samples() const { return impl_->R(); }
const std::vector<SweepScene>& Sweep::scenes() const { return impl_->scenes; }
double Sweep::sceneMargin() const { return impl_->margin; }
double Sweep::planSeconds() const { return impl_->plan_s; }
const std::vector<std::string>& Sweep::variants() const { return impl_->variant_names; }
const StuckCriterion& Sweep::stuck() const { return impl_->stuck; }
const std::vector<std::string>& Sweep::parameterColumns() const { return impl_->columns; }
std::vector<std::string> Sweep::parameterValues(std::size_t run) const {
  return impl_->parameterValues(run);
}
std::size_t Sweep::variantOf(std::size_t run) const { return impl_->split(run).v; }

std::string Sweep::scenarioYaml(std::size_t run) const {
  const YAML::Node base = YAML::Load(impl_->base_yaml);
  return dumpYaml(impl_->build(base, impl_->loadOverlays(), run));
}

// ---------------------------------------------------------------------------------------------
// Running

SweepResult Sweep::run(const std::function<void(std::size_t, std::size_t)>& progress) const {
  const Impl& p = *impl_;
  SweepResult res;
  res.threads = p.threads;
  res.outcomes.resize(p.runs());
  const std::size_t per_variant = p.G() * p.R() * p.S();
  struct Context {
    YAML::Node base;
    std::vector<YAML::Node> overlays;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = processCpuSeconds();
  std::size_t finished = 0;
  for (std::size_t v = 0; v < p.V(); ++v) {
    const auto tv = std::chrono::steady_clock::now();
    const double cv = processCpuSeconds();
    const std::size_t begin = v * per_variant;
    parallelFor(
        begin, begin + per_variant, p.threads,
        [&] { return Context{YAML::Load(p.base_yaml), p.loadOverlays()}; },
        [&](Context& ctx, std::size_t i) {
          SweepOutcome& out = res.outcomes[i];
          const std::string origin = p.runOrigin(i);
          std::optional<AnyScenario> sc;
          try {
            sc = parseScenario(dumpYaml(p.build(ctx.base, ctx.overlays, i)), origin);
            if ((std::holds_alternative<Scenario<3>>(*sc) ? 3 : 2) != p.dof)
              throw Error("robot.model: a sweep runs one arm; this run's is another");
          } catch (const Error& e) {
            out.status = 2;
            out.error = stripScenarioMessage(e.what(), origin);
            return;
          } catch (const YAML::Exception& e) {
            out.status = 2;
            out.error = fmt::format("cannot build the scenario: {}", e.what());
            return;
          }
          try {
            std::visit([&](const auto& s) {
              constexpr int N = ScenarioDof<std::decay_t<decltype(s)>>::value;
              runOne<N>(s, p.stuck, p.keep_runs_dir, out);
            }, *sc);
          } catch (const Error&) {
            throw;  // writing a kept run failed: the sweep cannot do what was asked
          } catch (const std::exception& e) {
            out.status = 3;
            out.error = fmt::format("the run failed: {}", e.what());
          }
        },
        [&](std::size_t done) {
          if (progress) progress(finished + done, p.runs());
        });
    finished += per_variant;
    res.variant_wall_s.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count());
    res.variant_cpu_s.push_back(processCpuSeconds() - cv);
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.cpu_s = processCpuSeconds() - c0;
  return res;
}

// ---------------------------------------------------------------------------------------------
// Outputs

std::string Sweep::runsCsv(const SweepResult& result) const {
  const Impl& p = *impl_;
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  fmt::memory_buffer buf;
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "run,variant,grid,sample,scene");
  for (const std::string& c : p.columns) fmt::format_to(out, ",{}", csvField(c));
  fmt::format_to(out, ",obstacles");
  for (int i = 0; i < p.dof; ++i) fmt::format_to(out, ",start_{}", kAxis[i]);
  for (int i = 0; i < p.dof; ++i) fmt::format_to(out, ",target_{}", kAxis[i]);
  fmt::format_to(out, ",status,error,success,reached,time_to_reach,final_error,min_clearance,"
                      "collided,trap,trap_detected,stuck,navigation_time,max_path_deviation,"
                      "path_length,torque_limit_exceeded,max_joint_limit_excursion,steps\n");
  auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
  auto flag = [](bool b) { return b ? "true" : "false"; };
  for (std::size_t i = 0; i < p.runs(); ++i) {
    const Impl::Index ix = p.split(i);
    const SweepOutcome& o = result.outcomes.at(i);
    fmt::format_to(out, "{},{},{},{},{}", i, p.variant_names[ix.v],
                   p.has_grid ? std::to_string(ix.g) : "", p.has_random ? std::to_string(ix.r) : "",
                   p.has_scenes ? std::to_string(ix.s) : "");
    for (const std::string& c : p.parameterValues(i)) fmt::format_to(out, ",{}", csvField(c));
    const bool ran = o.status != 2;
    fmt::format_to(out, ",{}", ran ? std::to_string(o.obstacles) : "");
    for (int k = 0; k < 2 * p.dof; ++k) {
      const std::vector<double>& v = k < p.dof ? o.start : o.target;
      const auto c = static_cast<std::size_t>(k % p.dof);
      fmt::format_to(out, ",{}", ran && c < v.size() ? num(v[c]) : "");
    }
    fmt::format_to(out, ",{},{}", o.status, csvField(o.error));
    if (!ran) {
      fmt::format_to(out, ",,,,,,,,,,,,,,,\n");
      continue;
    }
    const RunMetrics& m = o.metrics;
    fmt::format_to(out, ",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", flag(sweepSucceeded(o)),
                   flag(m.reached), opt(m.time_to_reach), num(m.final_error), opt(m.min_clearance),
                   flag(sweepCollided(o)), flag(sweepTrapped(o)), flag(m.trap_detected),
                   flag(o.stuck && !m.reached), num(m.navigation_time), opt(m.max_path_deviation),
                   num(m.path_length), flag(m.torque_limit_exceeded),
                   num(m.max_joint_limit_excursion), m.steps);
  }
  return fmt::to_string(buf);
}

std::string Sweep::aggregateJson(const SweepResult& result) const {
  const Impl& p = *impl_;
  nlohmann::ordered_json j;
  j["spec"] = p.origin;
  j["name"] = p.name;
  j["description"] = p.description;
  j["seed"] = p.seed;
  j["threads"] = result.threads;
  const SweepStats all = computeSweepStats(result.outcomes);
  statsJson(j, all);
  j["plan_time_s"] = p.plan_s;
  j["wall_time_s"] = result.wall_s;
  j["cpu_time_s"] = result.cpu_s;
  const auto simulated = static_cast<double>(all.valid);
  j["episodes_per_second"] = result.wall_s > 0.0 ? simulated / result.wall_s : 0.0;
  j["steps_per_second"] =
      result.wall_s > 0.0 ? static_cast<double>(all.steps) / result.wall_s : 0.0;
  j["cpu_us_per_step"] =
      all.steps > 0 ? 1e6 * result.cpu_s / static_cast<double>(all.steps) : 0.0;
  j["grid_points"] = p.G();
  j["samples"] = p.R();
  j["scenes"] = p.scenes.size();
  j["variant_count"] = p.V();
  j["scene_margin"] =
      p.has_scenes ? nlohmann::ordered_json(p.margin) : nlohmann::ordered_json(nullptr);
  j["stuck"] = {{"window", p.stuck.window}, {"distance", p.stuck.distance}};
  j["definitions"] = {
      {"success", "ran to its end, reached the target (within tolerance to the end) and "
                  "min_clearance >= 0"},
      {"collided", "min_clearance < 0: the tool point entered an obstacle"},
      {"trap", "trap_detected (the controller's trap detector fired), or stuck: not reached "
               "and the tool within stuck.distance of its final point over the last "
               "stuck.window seconds"},
      {"timeout", "ran to its end, not reached, not stuck (still moving)"},
      {"rates", "over the valid runs (status 0 or 3); invalid runs (status 2) are not run"},
      {"mean_time_to_reach", "mean time_to_reach over the runs that reached, collided or not"},
      {"episodes_per_second", "simulated runs / wall time of their phase, on `threads` threads"},
      {"cpu_time_s", "CPU time of the whole process during the phase (all threads; scenario "
                     "building and parsing included)"}};
  nlohmann::ordered_json variants = nlohmann::ordered_json::object();
  const std::size_t per_variant = p.G() * p.R() * p.S();
  for (std::size_t v = 0; v < p.V(); ++v) {
    const std::span<const SweepOutcome> part(result.outcomes.data() + v * per_variant, per_variant);
    const SweepStats s = computeSweepStats(part);
    nlohmann::ordered_json vj;
    statsJson(vj, s);
    const double wall = v < result.variant_wall_s.size() ? result.variant_wall_s[v] : 0.0;
    const double cpu = v < result.variant_cpu_s.size() ? result.variant_cpu_s[v] : 0.0;
    vj["wall_time_s"] = wall;
    vj["cpu_time_s"] = cpu;
    vj["episodes_per_second"] = wall > 0.0 ? static_cast<double>(s.valid) / wall : 0.0;
    vj["steps_per_second"] = wall > 0.0 ? static_cast<double>(s.steps) / wall : 0.0;
    vj["cpu_us_per_step"] = s.steps > 0 ? 1e6 * cpu / static_cast<double>(s.steps) : 0.0;
    variants[p.variant_names[v]] = vj;
  }
  j["variants"] = variants;
  return j.dump(2) + "\n";
}

std::string Sweep::scenesJson() const {
  const Impl& p = *impl_;
  // One scene per line: a thousand scenes stay readable and diffable.
  std::string out = fmt::format("{{\n\"spec\": {},\n\"seed\": {},\n\"margin\": {},\n\"scenes\": [",
                                nlohmann::ordered_json(p.origin).dump(), p.seed, num(p.margin));
  for (std::size_t i = 0; i < p.scenes.size(); ++i) {
    const SweepScene& s = p.scenes[i];
    nlohmann::ordered_json obs = nlohmann::ordered_json::array();
    for (const SweepScene::Ball& b : s.obstacles)
      obs.push_back({{"center", b.center}, {"radius", b.radius}});
    const nlohmann::ordered_json j = {{"scene", i}, {"start", s.start}, {"target", s.target},
                                      {"obstacles", obs}, {"attempts", s.attempts}};
    out += (i ? ",\n  " : "\n  ") + j.dump();
  }
  return out + "\n]\n}\n";
}

void Sweep::write(const SweepResult& result, const std::filesystem::path& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw Error(fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message()));
  writeFileAtomically(dir / "runs.csv", runsCsv(result));
  if (impl_->has_scenes) writeFileAtomically(dir / "scenes.json", scenesJson());
  writeFileAtomically(dir / "aggregate.json", aggregateJson(result));
}

}  // namespace impnav
