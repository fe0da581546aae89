// Loading and validating scenario files (shared/spec/scenario.md; user docs:
// docs/scenario-format.md).
//
// The YAML is walked along the schema, never the other way round: every mapping is checked for
// unknown and duplicate keys before any of its values is read, every scalar is parsed strictly (no
// quoted numbers, no NaN or infinity, booleans only `true` / `false`), every value is checked
// against its domain, and then the scene as a whole (reachability, joint limits, obstacles over
// the start and over the target's whole path). The first problem found throws
// impnav::Error("<file>: <key path>: <reason> (line L)"); paths index lists from 0.
#include "impnav/io/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <regex>
#include <sstream>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/model/inverse_kinematics.hpp"
#include "impnav/model/kinematics.hpp"
#include "impnav/model/model.hpp"

namespace impnav {
namespace {

constexpr double kMaxSteps = 5e7;                       // duration / dt beyond this: error
constexpr std::uintmax_t kMaxFileBytes = 4u << 20;      // a scenario is a few dozen lines
constexpr double kMaxRecordEvery = 1e9;
constexpr std::size_t kMaxNameLength = 200;
constexpr std::size_t kMaxObstacles = 1000;
constexpr double kMaxObstacleExtent = 1e3;              // m: |centre coordinate|, radius
constexpr double kTargetSampleSpacing = 5e-4;           // m between checked target positions
constexpr double kMaxTargetSamples = 2e5;

// ---------------------------------------------------------------------------------------------
// Messages

// Well-formed UTF-8 (RFC 3629: no overlong forms, no surrogates, nothing past U+10FFFF), what
// the JSON outputs require of every text that reaches them (the name, the description).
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

// What a node holds, for "got ..." in messages.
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

template <int N>
std::string pointText(const Vec<N>& x) {
  std::string s = "(";
  for (int i = 0; i < N; ++i) s += fmt::format("{}{:g}", i ? ", " : "", x[i]);
  return s + ")";
}

std::string joinKeys(const std::vector<std::string_view>& keys) {
  std::string out;
  for (std::size_t i = 0; i < keys.size(); ++i) out += fmt::format("{}{}", i ? ", " : "", keys[i]);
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

// " (did you mean 'x'?)" when one candidate is close to what was written.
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

// ---------------------------------------------------------------------------------------------
// Reading values

// A YAML value with its key path ("controller.repulsion.range", "obstacles[2].center") and the
// place in the file to point at.
struct Value {
  YAML::Node node;
  std::string path;
  YAML::Mark mark;
};

std::string childPath(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : fmt::format("{}.{}", parent, key);
}

class Reader {
 public:
  explicit Reader(std::string origin) : origin_(std::move(origin)) {}

  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view path, std::string_view reason,
                         bool with_column = false) const {
    std::string line;
    if (mark.line >= 0 && with_column)
      line = fmt::format(" (line {}, column {})", mark.line + 1, mark.column + 1);
    else if (mark.line >= 0)
      line = fmt::format(" (line {})", mark.line + 1);
    // Keys and yaml-cpp's messages quote the file's bytes as they are: one line, and never a
    // control byte echoed to the terminal.
    std::string what = path.empty() ? fmt::format("{}{}", reason, line)
                                    : fmt::format("{}: {}{}", path, reason, line);
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 32 || c == 127) c = '?';
    throw Error(fmt::format("{}: {}", origin_, what));
  }
  [[noreturn]] void fail(const Value& v, std::string_view reason) const {
    fail(v.mark, v.path, reason);
  }

 private:
  std::string origin_;
};

// The items of a list, as Values ("obstacles[0]", ...).
std::vector<Value> items(const Value& v) {
  std::vector<Value> out;
  std::size_t i = 0;
  for (auto it = v.node.begin(); it != v.node.end(); ++it, ++i) {
    const YAML::Node item = *it;
    const YAML::Mark mark = item.Mark().line >= 0 ? item.Mark() : v.mark;
    out.push_back(Value{item, fmt::format("{}[{}]", v.path, i), mark});
  }
  return out;
}

// A mapping whose keys are checked at construction: each a plain name, unique, and one of
// `allowed`. Unknown keys are reported before any value is read, so a typo in a required key
// is named as the typo it is.
class Map {
 public:
  Map(const Reader& r, Value v, std::vector<std::string_view> allowed)
      : r_(r), self_(std::move(v)), allowed_(std::move(allowed)) {
    if (!self_.node.IsMap())
      r_.fail(self_, fmt::format("expected a mapping with the keys {}, got {}", joinKeys(allowed_),
                                 describe(self_.node)));
    for (auto it = self_.node.begin(); it != self_.node.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      if (!key.IsScalar())
        r_.fail(key.Mark(), self_.path,
                fmt::format("a key must be a plain name, got {}", describe(key)));
      const std::string name = key.Scalar();
      // Allowed keys are plain names, so printableExcerpt() only changes keys that are reported
      // unknown.
      const std::string path = childPath(self_.path, printableExcerpt(name));
      // Unknown first: then at most one entry per allowed key is kept, and the duplicate scan
      // stays short whatever the file holds.
      if (std::find(allowed_.begin(), allowed_.end(), name) == allowed_.end())
        r_.fail(key.Mark(), path,
                fmt::format("unknown key{}; expected one of: {}", suggestion(name, allowed_),
                            joinKeys(allowed_)));
      for (const Value& seen : entries_)
        if (seen.path == path)
          r_.fail(key.Mark(), path,
                  fmt::format("duplicate key (first given on line {})", seen.mark.line + 1));
      const YAML::Mark mark = value.IsNull() || value.Mark().line < 0 ? key.Mark() : value.Mark();
      entries_.push_back(Value{value, path, mark});
    }
  }

  std::optional<Value> get(std::string_view key) const {
    const std::string path = childPath(self_.path, key);
    for (const Value& v : entries_)
      if (v.path == path) return v;
    return std::nullopt;
  }
  bool has(std::string_view key) const { return get(key).has_value(); }

  Value require(std::string_view key, std::string_view expected) const {
    if (auto v = get(key)) return *v;
    r_.fail(self_.mark, childPath(self_.path, key), fmt::format("missing; expected {}", expected));
  }

  const Value& self() const { return self_; }

 private:
  const Reader& r_;
  Value self_;
  std::vector<std::string_view> allowed_;
  std::vector<Value> entries_;
};

enum class Domain { any, positive, nonnegative };

std::string domainText(Domain d) {
  switch (d) {
    case Domain::positive: return "a number > 0";
    case Domain::nonnegative: return "a number >= 0";
    case Domain::any: break;
  }
  return "a finite number";
}

// A plain (unquoted) scalar, or one explicitly tagged with one of `tags`.
bool isPlain(const YAML::Node& n, std::initializer_list<std::string_view> tags) {
  if (!n.IsScalar()) return false;
  const std::string& tag = n.Tag();
  if (tag == "?") return true;
  return std::find(tags.begin(), tags.end(), tag) != tags.end();
}

std::optional<double> plainNumber(const YAML::Node& n) {
  if (!isPlain(n, {"tag:yaml.org,2002:float", "tag:yaml.org,2002:int"})) return std::nullopt;
  return parseFiniteDouble(n.Scalar());
}

double number(const Reader& r, const Value& v, Domain d) {
  const std::optional<double> x = plainNumber(v.node);
  const bool in_domain = x && (d == Domain::any || (d == Domain::positive && *x > 0.0) ||
                               (d == Domain::nonnegative && *x >= 0.0));
  if (!in_domain) r.fail(v, fmt::format("must be {}, got {}", domainText(d), describe(v.node)));
  return *x;
}

int integer(const Reader& r, const Value& v, int min, double max) {
  const std::optional<double> x = plainNumber(v.node);
  if (!x || *x != std::floor(*x) || *x < min || *x > max)
    r.fail(v, fmt::format("must be an integer from {} to {:g}, got {}", min, max, describe(v.node)));
  return static_cast<int>(*x);
}

bool boolean(const Reader& r, const Value& v) {
  if (isPlain(v.node, {"tag:yaml.org,2002:bool"})) {
    if (v.node.Scalar() == "true") return true;
    if (v.node.Scalar() == "false") return false;
  }
  r.fail(v, fmt::format("must be true or false, got {}", describe(v.node)));
}

std::string text(const Reader& r, const Value& v) {
  if (!v.node.IsScalar()) r.fail(v, fmt::format("must be a text, got {}", describe(v.node)));
  if (!validUtf8(v.node.Scalar()))
    r.fail(v, "must be UTF-8 text; this one is not (save the file as UTF-8)");
  return v.node.Scalar();
}

std::string choice(const Reader& r, const Value& v, const std::vector<std::string_view>& options) {
  std::string options_text;
  for (std::size_t i = 0; i < options.size(); ++i)
    options_text += fmt::format("{}{}", i ? " | " : "", options[i]);
  if (v.node.IsScalar()) {
    const std::string& s = v.node.Scalar();
    if (std::find(options.begin(), options.end(), s) != options.end()) return s;
    r.fail(v, fmt::format("must be one of {}, got {}{}", options_text, describe(v.node),
                          suggestion(s, options)));
  }
  r.fail(v, fmt::format("must be one of {}, got {}", options_text, describe(v.node)));
}

// An N-vector: exactly N numbers (the arm's task-space dimension, or one per joint).
template <int N>
Vec<N> vector(const Reader& r, const Value& v, std::string_view robot, std::string_view what,
              Domain d = Domain::any) {
  if (!v.node.IsSequence())
    r.fail(v, fmt::format("expected a list of {} {} for {}, got {}", N, what, robot,
                          describe(v.node)));
  if (v.node.size() != static_cast<std::size_t>(N))
    r.fail(v, fmt::format("expected {} {} for {}, got {}", N, what, robot, v.node.size()));
  Vec<N> out;
  const std::vector<Value> xs = items(v);
  for (int i = 0; i < N; ++i) out[i] = number(r, xs[i], d);
  return out;
}

// One number for every joint, or a list of N.
template <int N>
Vec<N> perJoint(const Reader& r, const Value& v, std::string_view robot, Domain d) {
  if (v.node.IsSequence()) return vector<N>(r, v, robot, "numbers (one per joint)", d);
  if (!plainNumber(v.node))
    r.fail(v, fmt::format("expected {} for every joint or a list of {}, got {}", domainText(d), N,
                          describe(v.node)));
  return Vec<N>::Constant(number(r, v, d));
}

// ---------------------------------------------------------------------------------------------
// The robot

template <int N>
ArmParameters<N> builtinArm() {
  if constexpr (N == 3)
    return elbow3Parameters();
  else
    return planar2Parameters();
}

// Maps a checkParameters() message onto the key that holds the offending value.
std::string keyOfParameterError(const std::string& message) {
  static const std::regex link(R"(^link (\d+) (length|mass|centre of mass|inertia))");
  static const std::regex joint(R"(^joint (\d+) (limits|torque limit|viscous|Coulomb))");
  std::smatch m;
  if (std::regex_search(message, m, link)) {
    const int i = std::stoi(m[1].str()) - 1;
    const std::string field = m[2] == "centre of mass" ? "com" : m[2].str();
    return fmt::format("robot.links[{}].{}", i, field);
  }
  if (std::regex_search(message, m, joint)) {
    const int i = std::stoi(m[1].str()) - 1;
    if (m[2] == "limits") return fmt::format("robot.joint_limits[{}]", i);
    if (m[2] == "torque limit") return fmt::format("robot.torque_limits[{}]", i);
    return m[2] == "viscous" ? "robot.friction.viscous" : "robot.friction.coulomb";
  }
  if (message.rfind("base height", 0) == 0) return "robot.base_height";
  if (message.rfind("gravity", 0) == 0) return "robot.gravity";
  if (message.rfind("payload", 0) == 0) return "robot.payload";
  return "robot";
}

template <int N>
ArmParameters<N> parseRobot(const Reader& r, const Map& robot, const std::string& model) {
  ArmParameters<N> p = builtinArm<N>();
  const ArmParameters<N> builtin = p;

  if (auto v = robot.get("base_height")) {
    if constexpr (N == 3)
      p.base_height = number(r, *v, Domain::nonnegative);
    else
      r.fail(*v, "only elbow3 has a base height (L1); planar2's link lengths are "
                 "robot.links[i].length");
  }

  if (auto v = robot.get("links")) {
    if (!v->node.IsSequence())
      r.fail(*v, fmt::format("expected a list of {} links for {}, got {}", N, model,
                             describe(v->node)));
    if (v->node.size() != static_cast<std::size_t>(N))
      r.fail(*v, fmt::format("expected {} links for {}, got {}", N, model, v->node.size()));
    const std::vector<Value> links = items(*v);
    for (int i = 0; i < N; ++i) {
      const Map link(r, links[i], {"length", "mass", "com", "inertia"});
      LinkParameters& l = p.links[i];
      const LinkParameters& d = builtin.links[i];
      if (auto x = link.get("length")) {
        if (N == 3 && i == 0)
          r.fail(*x, "elbow3's first link is the vertical base link; its height is "
                     "robot.base_height");
        l.length = number(r, *x, Domain::positive);
        // The centre of mass keeps its place relative to the link (planar2: at the end;
        // elbow3: the middle) unless given.
        if (!link.has("com") && d.length > 0.0) l.com = d.com / d.length * l.length;
      }
      if (auto x = link.get("mass")) l.mass = number(r, *x, Domain::positive);
      if (auto x = link.get("com")) l.com = number(r, *x, Domain::any);
      if (auto x = link.get("inertia"))
        l.inertia = vector<3>(r, *x, model, "numbers [ixx, iyy, izz]", Domain::nonnegative);
    }
  }

  if (auto v = robot.get("gravity")) {
    const Vec<N> g = vector<N>(r, *v, model, "numbers");
    p.gravity = Vec3::Zero();
    p.gravity.template head<N>() = g;
  }
  if (auto v = robot.get("payload")) p.payload = number(r, *v, Domain::nonnegative);

  if (auto v = robot.get("friction")) {
    const Map friction(r, *v, {"viscous", "coulomb"});
    if (auto x = friction.get("viscous"))
      p.viscous = perJoint<N>(r, *x, model, Domain::nonnegative);
    if (auto x = friction.get("coulomb"))
      p.coulomb = perJoint<N>(r, *x, model, Domain::nonnegative);
  }

  if (auto v = robot.get("joint_limits")) {
    if (!v->node.IsSequence())
      r.fail(*v, fmt::format("expected a list of {} [min, max] pairs for {}, got {}", N, model,
                             describe(v->node)));
    if (v->node.size() != static_cast<std::size_t>(N))
      r.fail(*v, fmt::format("expected {} [min, max] pairs (one per joint) for {}, got {}", N,
                             model, v->node.size()));
    const std::vector<Value> pairs = items(*v);
    for (int i = 0; i < N; ++i) {
      const Vec<2> lim = vector<2>(r, pairs[i], model, "numbers [min, max] in rad");
      if (!(lim[0] < lim[1]))
        r.fail(pairs[i], fmt::format("min must be < max, got [{:g}, {:g}]", lim[0], lim[1]));
      p.q_min[i] = lim[0];
      p.q_max[i] = lim[1];
    }
  }

  if (auto v = robot.get("torque_limits")) {
    if (v->node.IsSequence()) {
      if (v->node.size() != static_cast<std::size_t>(N))
        r.fail(*v, fmt::format("expected {} torque limits (one per joint) for {}, got {}", N,
                               model, v->node.size()));
      const std::vector<Value> xs = items(*v);
      for (int i = 0; i < N; ++i) {
        if (xs[i].node.IsNull()) continue;  // null: this joint is unlimited
        if (!plainNumber(xs[i].node))
          r.fail(xs[i], fmt::format("must be a number > 0 (N m) or null for an unlimited joint, "
                                    "got {}", describe(xs[i].node)));
        p.tau_max[i] = number(r, xs[i], Domain::positive);
      }
    } else {
      if (!plainNumber(v->node))
        r.fail(*v, fmt::format("expected a number > 0 for every joint or a list of {} (a number "
                               "or null each), got {}", N, describe(v->node)));
      p.tau_max = Vec<N>::Constant(number(r, *v, Domain::positive));
    }
  }

  try {
    checkParameters(p);
  } catch (const Error& e) {
    const std::string key = keyOfParameterError(e.what());
    YAML::Mark mark = robot.self().mark;
    for (std::string_view k : {"links", "joint_limits", "torque_limits", "friction", "gravity",
                               "payload", "base_height"})
      if (auto v = robot.get(k); v && key.rfind(v->path, 0) == 0) mark = v->mark;
    r.fail(mark, key, e.what());
  }
  return p;
}

// ---------------------------------------------------------------------------------------------
// The scene

template <int N>
void parseStart(const Reader& r, const Value& v, const Model<N>& model, Scenario<N>& s) {
  const std::string& robot = model.params.name;
  if (v.node.IsSequence()) {
    s.start_x = vector<N>(r, v, robot, "numbers (the tool point, m)");
    try {
      s.start_q = inverseKinematics(model, s.start_x);
    } catch (const Error& e) {
      r.fail(v, e.what());
    }
    return;
  }
  if (!v.node.IsMap())
    r.fail(v, fmt::format("expected the tool point (a list of {} numbers) or {{joints: [...]}}, "
                          "got {}", N, describe(v.node)));
  const Map start(r, v, {"joints"});
  const Value joints = start.require("joints", fmt::format("{} joint angles in rad", N));
  s.start_q = vector<N>(r, joints, robot, "joint angles (rad)");
  for (int i = 0; i < N; ++i)
    if (!(s.start_q[i] >= model.params.q_min[i] && s.start_q[i] <= model.params.q_max[i]))
      r.fail(joints, fmt::format("q{} = {:g} rad is outside its joint limits [{:g}, {:g}]", i + 1,
                                 s.start_q[i], model.params.q_min[i], model.params.q_max[i]));
  s.start_x = toolPosition(model, s.start_q);
}

// Returns the Value of the target's position and of its motion block (if any), for messages.
template <int N>
std::pair<Value, std::optional<Value>> parseTarget(const Reader& r, const Value& v,
                                                   const std::string& robot, Target<N>& t) {
  if (v.node.IsSequence()) {
    t.motion = TargetMotion::fixed;
    t.position = vector<N>(r, v, robot, "numbers (the target point, m)");
    return {v, std::nullopt};
  }
  if (!v.node.IsMap())
    r.fail(v, fmt::format("expected the target point (a list of {} numbers) or "
                          "{{position: [...], motion: {{...}}}}, got {}", N, describe(v.node)));
  const Map target(r, v, {"position", "motion"});
  const Value position = target.require("position", fmt::format("a list of {} numbers (m)", N));
  t.position = vector<N>(r, position, robot, "numbers (the target point, m)");
  const std::optional<Value> mv = target.get("motion");
  if (!mv) return {position, std::nullopt};

  const Map motion(r, *mv, {"type", "radius", "omega", "velocity"});
  const std::string type =
      choice(r, motion.require("type", "static | line | circle"), {"static", "line", "circle"});
  auto forbid = [&](std::string_view key, std::string_view used_by) {
    if (auto x = motion.get(key))
      r.fail(*x, fmt::format("only for type {}; this motion is {}", used_by, type));
  };
  if (type == "static") {
    t.motion = TargetMotion::fixed;
    forbid("radius", "circle");
    forbid("omega", "circle");
    forbid("velocity", "line");
  } else if (type == "line") {
    t.motion = TargetMotion::line;
    forbid("radius", "circle");
    forbid("omega", "circle");
    const Value velocity =
        motion.require("velocity", fmt::format("a list of {} numbers (m/s)", N));
    t.velocity = vector<N>(r, velocity, robot, "numbers (m/s)");
  } else {
    t.motion = TargetMotion::circle;
    forbid("velocity", "line");
    t.radius = number(r, motion.require("radius", "a number > 0 (m)"), Domain::positive);
    t.omega = number(r, motion.require("omega", "a number (rad/s)"), Domain::any);
  }
  return {position, mv};
}

template <int N>
std::vector<Obstacle<N>> parseObstacles(const Reader& r, const Value& v, const std::string& robot) {
  if (!v.node.IsSequence())
    r.fail(v, fmt::format("expected a list of {{center, radius}}, got {}", describe(v.node)));
  if (v.node.size() > kMaxObstacles)
    r.fail(v, fmt::format("{} obstacles; at most {} are supported", v.node.size(), kMaxObstacles));
  std::vector<Obstacle<N>> out;
  for (const Value& item : items(v)) {
    const Map o(r, item, {"center", "radius"});
    Obstacle<N> ob;
    const Value center = o.require("center", fmt::format("a list of {} numbers (m)", N));
    ob.center = vector<N>(r, center, robot, "numbers");
    const Value radius = o.require("radius", "a number > 0 (m)");
    ob.radius = number(r, radius, Domain::positive);
    // Finite is not enough: squared distances to a centre 1e200 m away overflow to infinity.
    if (ob.center.cwiseAbs().maxCoeff() > kMaxObstacleExtent)
      r.fail(center, fmt::format("coordinates beyond ±{:g} m are not supported (the arms reach "
                                 "about a metre), got {}",
                                 kMaxObstacleExtent, pointText<N>(ob.center)));
    if (ob.radius > kMaxObstacleExtent)
      r.fail(radius, fmt::format("must be at most {:g} m, got {:g}", kMaxObstacleExtent, ob.radius));
    out.push_back(ob);
  }
  return out;
}

ControllerParams parseController(const Reader& r, const Map& c) {
  ControllerParams p;
  if (auto v = c.get("type"))
    p.type = choice(r, *v, {"impedance", "joint_pd"}) == "joint_pd" ? ControllerType::joint_pd
                                                                     : ControllerType::impedance;
  if (auto v = c.get("stiffness")) p.stiffness = number(r, *v, Domain::positive);
  if (auto v = c.get("damping")) p.damping = number(r, *v, Domain::nonnegative);
  if (auto v = c.get("joint_limit_damping"))
    p.joint_limit_damping = number(r, *v, Domain::nonnegative);
  if (auto v = c.get("saturation"))
    p.saturation = choice(r, *v, {"none", "rescale"}) == "rescale" ? Saturation::rescale
                                                                   : Saturation::none;

  if (auto v = c.get("repulsion")) {
    const Map m(r, *v, {"gain", "range", "damping"});
    p.repulsion.enabled = true;
    p.repulsion.gain = number(r, m.require("gain", "a number >= 0 (Ko)"), Domain::nonnegative);
    p.repulsion.range = number(r, m.require("range", "a number > 0 (R, m)"), Domain::positive);
    if (auto x = m.get("damping")) p.repulsion.damping = number(r, *x, Domain::nonnegative);
  }

  if (auto v = c.get("navigation")) {
    const Map m(r, *v, {"gain", "trap_speed", "trap_time"});
    p.navigation.enabled = true;
    p.navigation.gain = number(r, m.require("gain", "a number > 0 (Kc / Ks)"), Domain::positive);
    if (auto x = m.get("trap_speed")) p.navigation.trap_speed = number(r, *x, Domain::positive);
    if (auto x = m.get("trap_time")) p.navigation.trap_time = number(r, *x, Domain::positive);
  }

  if (auto v = c.get("compensation")) {
    const Map m(r, *v, {"inertia", "coriolis", "gravity", "friction"});
    if (auto x = m.get("inertia")) {
      if (x->node.IsScalar() && x->node.Scalar() == "none") {
        p.compensation.inertia_identity = true;
      } else if (plainNumber(x->node)) {
        p.compensation.inertia_scale = number(r, *x, Domain::positive);
      } else {
        r.fail(*x, fmt::format("must be a number > 0 (the scale of the controller's inertia "
                               "model) or \"none\", got {}", describe(x->node)));
      }
    }
    if (auto x = m.get("coriolis")) p.compensation.coriolis = boolean(r, *x);
    if (auto x = m.get("gravity")) p.compensation.gravity = boolean(r, *x);
    if (auto x = m.get("friction")) p.compensation.friction = boolean(r, *x);
  }

  if (auto v = c.get("singularity")) {
    const Map m(r, *v, {"threshold", "damping", "escape"});
    if (auto x = m.get("threshold")) p.singularity.threshold = number(r, *x, Domain::positive);
    if (auto x = m.get("damping")) p.singularity.max_damping = number(r, *x, Domain::positive);
    if (auto x = m.get("escape")) p.singularity.escape = boolean(r, *x);
  }

  // Combinations that would silently do nothing: the PD baseline ignores repulsion and
  // navigation, and a trap is only detected inside an obstacle's range of repulsion.
  if (p.type == ControllerType::joint_pd) {
    for (std::string_view key : {"navigation", "repulsion"})
      if (auto v = c.get(key))
        r.fail(*v, fmt::format("the joint-space PD baseline (controller.type: joint_pd) has no "
                               "{}; remove this block or use type: impedance", key));
  }
  if (p.navigation.enabled && !p.repulsion.enabled)
    r.fail(*c.get("navigation"), "needs controller.repulsion: a trap is an equilibrium inside an "
                                 "obstacle's range of repulsion");
  return p;
}

bool safeName(const std::string& name) {
  if (name.empty() || name == "." || name == ".." || name.size() > kMaxNameLength) return false;
  if (!validUtf8(name)) return false;
  return std::none_of(name.begin(), name.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return c == '/' || c == '\\' || u < 32 || u == 127;
  });
}

// The start and every position the target takes must be reachable, within the joint limits and
// outside every obstacle.
template <int N>
void checkScene(const Reader& r, const Model<N>& model, const Scenario<N>& s, const Value& start,
                const Value& position, const std::optional<Value>& motion) {
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const Obstacle<N>& o = s.obstacles[i];
    if ((s.start_x - o.center).norm() <= o.radius)
      r.fail(start, fmt::format("the start point {} m is inside (or on) obstacles[{}] (center {}, "
                                "radius {:g})", pointText<N>(s.start_x), i,
                                pointText<N>(o.center), o.radius));
  }

  // Sample the target's path finely enough that it moves at most ~0.5 mm between two checks
  // (a circle repeats itself: one period is enough); bounded, for absurd inputs.
  double samples = 0.0;
  double horizon = s.duration;
  if (s.target.motion != TargetMotion::fixed) {
    double speed = s.target.velocity.norm();
    if (s.target.motion == TargetMotion::circle) {
      speed = std::abs(s.target.radius * s.target.omega);
      if (s.target.omega != 0.0) horizon = std::min(horizon, 2.0 * kPi / std::abs(s.target.omega));
    }
    samples = std::max(200.0, std::ceil(speed * horizon / kTargetSampleSpacing));
    samples = std::min(samples, kMaxTargetSamples);
  }
  const auto n = static_cast<long>(samples);
  for (long k = 0; k <= n; ++k) {
    const double t = n > 0 ? horizon * static_cast<double>(k) / static_cast<double>(n) : 0.0;
    const Vec<N> x = s.target.positionAt(t);
    // A moving target is reported at its motion (at t = 0 a circle is already `radius` away from
    // `position`), a static one at its position.
    const bool moving = n > 0;
    const Value& where = moving ? *motion : position;
    auto when = [&] {
      return moving ? fmt::format("the moving target {} the work volume at t = {:.4g} s: ",
                                  k == 0 ? "is outside" : "leaves", t)
                    : std::string();
    };
    if (!x.allFinite()) r.fail(where, when() + "its position is not finite");
    try {
      inverseKinematics(model, x);
    } catch (const Error& e) {
      r.fail(where, when() + e.what());
    }
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      const Obstacle<N>& o = s.obstacles[i];
      if ((x - o.center).norm() <= o.radius)
        r.fail(where,
               fmt::format("the target{} {} m is inside (or on) obstacles[{}] (center {}, radius "
                           "{:g})", moving ? fmt::format(" at t = {:.4g} s", t) : "",
                           pointText<N>(x), i, pointText<N>(o.center), o.radius));
    }
  }
}

template <int N>
Scenario<N> buildScenario(const Reader& r, const Map& top, const Map& robot,
                          const std::string& model_name, const std::string& origin) {
  Scenario<N> s;
  s.source = origin;

  if (auto v = top.get("name")) {
    s.name = text(r, *v);
    if (!safeName(s.name))
      r.fail(*v, fmt::format("\"{}\" is not a safe folder name: it must be 1 to {} characters, "
                             "without '/', '\\' or control characters, and not \".\" or \"..\"",
                             printableExcerpt(s.name), kMaxNameLength));
  } else {
    s.name = std::filesystem::path(origin).stem().string();
    if (!safeName(s.name))
      r.fail(top.self().mark, "name",
             fmt::format("the default (the file's stem, \"{}\") is not a safe folder name; set "
                         "name", printableExcerpt(s.name)));
  }
  if (auto v = top.get("description")) s.description = text(r, *v);

  s.arm = parseRobot<N>(r, robot, model_name);
  Model<N> model;
  try {
    model = buildModel(s.arm);
  } catch (const Error& e) {
    r.fail(robot.self(), e.what());
  }

  // Blocks whose values do not depend on the others first, then the scene.
  if (auto v = top.get("obstacles")) s.obstacles = parseObstacles<N>(r, *v, model_name);

  if (auto v = top.get("controller")) {
    const Map c(r, *v, {"type", "stiffness", "damping", "repulsion", "joint_limit_damping",
                        "saturation", "navigation", "compensation", "singularity"});
    s.controller = parseController(r, c);
  }

  std::optional<Value> dt_value;
  if (auto v = top.get("simulation")) {
    const Map m(r, *v, {"dt", "duration", "integrator", "record_every"});
    if (auto x = m.get("dt")) {
      s.dt = number(r, *x, Domain::positive);
      dt_value = x;
    }
    if (auto x = m.get("duration")) s.duration = number(r, *x, Domain::positive);
    if (auto x = m.get("integrator"))
      s.integrator = *parseIntegrator(choice(r, *x, {"euler", "semi_implicit", "rk4"}));
    if (auto x = m.get("record_every"))
      s.record_every = integer(r, *x, 1, kMaxRecordEvery);
    const Value where = dt_value ? *dt_value : m.self();
    const std::string path = dt_value ? where.path : "simulation.dt";
    if (s.dt > s.duration)
      r.fail(where.mark, path,
             fmt::format("dt = {:g} s is larger than the duration {:g} s", s.dt, s.duration));
    if (s.duration / s.dt > kMaxSteps)
      r.fail(where.mark, path,
             fmt::format("duration / dt = {:.3g} steps is more than the {:g} allowed (the run "
                         "would exhaust memory and time); raise dt or shorten the duration",
                         s.duration / s.dt, kMaxSteps));
  }

  if (auto v = top.get("success")) {
    const Map m(r, *v, {"tolerance"});
    if (auto x = m.get("tolerance")) s.tolerance = number(r, *x, Domain::positive);
  }

  const Value start = top.require("start", fmt::format("the tool point (a list of {} numbers) or "
                                                       "{{joints: [...]}}", N));
  parseStart<N>(r, start, model, s);
  const Value target = top.require("target", fmt::format("the target point (a list of {} "
                                                         "numbers) or {{position, motion}}", N));
  const auto [position, motion] = parseTarget<N>(r, target, model_name, s.target);

  checkScene<N>(r, model, s, start, position, motion);
  return s;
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

YAML::Node loadOneDocument(const Reader& r, const std::string& yaml_text) {
  try {
    std::istringstream stream(yaml_text);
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
      if (stuck || (at < yaml_text.size() && yaml_text[at] == ','))
        r.fail(bad, "",
               fmt::format("malformed YAML: unexpected '{}'",
                           at < yaml_text.size() ? printableExcerpt(yaml_text.substr(at, 1)) : ""),
               true);
      const std::size_t n = counter.starts.size();
      r.fail(second, "",
             fmt::format("the file holds {}{} YAML documents (separated by ---); a scenario is one",
                         n >= kMaxDocuments ? "at least " : "", n));
    }
    YAML::Node root = YAML::Load(yaml_text);
    if (counter.starts.empty() || root.IsNull())
      r.fail(YAML::Mark::null_mark(), "",
             "the scenario is empty; it needs at least robot, start and target");
    return root;
  } catch (const YAML::ParserException& e) {
    r.fail(e.mark, "", fmt::format("malformed YAML: {}", e.msg), true);
  }
}

AnyScenario parse(const std::string& yaml_text, const std::string& origin) {
  const Reader r(origin);
  const YAML::Node root = loadOneDocument(r, yaml_text);
  const Map top(r, Value{root, "", root.Mark()},
                {"name", "description", "robot", "start", "target", "obstacles", "controller",
                 "simulation", "success"});
  const Value robot_value = top.require("robot", "a mapping with model: elbow3 | planar2");
  const Map robot(r, robot_value,
                  {"model", "base_height", "links", "gravity", "payload", "friction",
                   "joint_limits", "torque_limits"});
  const std::string model =
      choice(r, robot.require("model", "elbow3 | planar2"), {"elbow3", "planar2"});
  if (model == "elbow3") return buildScenario<3>(r, top, robot, model, origin);
  return buildScenario<2>(r, top, robot, model, origin);
}

}  // namespace

AnyScenario parseScenario(const std::string& yaml_text, const std::string& origin) {
  try {
    return parse(yaml_text, origin);
  } catch (const YAML::Exception& e) {
    // Not expected (values are read through the checks above); still a message, never a crash.
    throw Error(fmt::format("{}: cannot read the YAML: {}", origin, e.what()));
  }
}

AnyScenario loadScenario(const std::filesystem::path& file) {
  const std::string origin = file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status))
    throw Error(fmt::format("{}: cannot read the scenario file: {}", origin,
                            ec ? ec.message() : "no such file"));
  if (std::filesystem::is_directory(status))
    throw Error(fmt::format("{}: is a directory, not a scenario file", origin));
  if (!std::filesystem::is_regular_file(status))
    throw Error(fmt::format("{}: is not a regular file", origin));
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw Error(fmt::format("{}: cannot read the scenario file: {}", origin, ec.message()));
  if (size > kMaxFileBytes)
    throw Error(fmt::format("{}: the file is {} bytes; a scenario file may be at most {} bytes",
                            origin, size, kMaxFileBytes));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(fmt::format("{}: cannot open the scenario file", origin));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw Error(fmt::format("{}: error while reading the scenario file", origin));
  return parseScenario(text, origin);
}

}  // namespace impnav
