// The one YAML reader of impnav: scenarios, sweep specs and the figures manifest read their files
// through it, so every input gives the same kind of message.
//
// A document is walked along its schema: a Map checks its keys when it is built (each a plain
// name, unique, one of the allowed ones, "did you mean" for a near miss) before any value is
// read; every scalar is read by a typed getter that parses strictly (no quoted numbers, no NaN
// or infinity, booleans only true / false) and checks the value's domain. The first problem
// throws impnav::Error with the text "FILE: KEY: reason (line L)" and the same facts as data
// (Error::site(): file, key path, reason, line).
//
// Key paths: "controller.repulsion.range", "obstacles[2].center". A Reader's separator is what
// messages put between keys (the manifest writes "figures[0] (f): checks[1]: op"); Value::path is
// always the dotted form, the one Error::key() carries. Needs yaml-cpp.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace impnav::yaml {

// A value of the file with its key path and the place in the file to point at.
struct Value {
  YAML::Node node;
  std::string path;   // dotted key path, e.g. "obstacles[2].center" ("" for the document)
  std::string shown;  // the path as messages show it (the reader's separator, labels)
  YAML::Mark mark;
};

enum class Domain { any, positive, nonnegative };

// "a finite number", "a number > 0", "a number >= 0".
std::string domainText(Domain d);

class Reader {
 public:
  // `origin` names the input in every message; `separator` goes between keys in messages.
  explicit Reader(std::string origin, std::string separator = ".");

  const std::string& origin() const { return origin_; }

  // Throws impnav::Error("ORIGIN: SHOWN: reason (line L[, column C])"). Control bytes in the
  // key or reason are shown as '?': a message stays one line and never drives the terminal.
  [[noreturn]] void fail(const YAML::Mark& mark, std::string_view path, std::string_view shown,
                         std::string_view reason, bool with_column = false) const;
  [[noreturn]] void fail(const Value& v, std::string_view reason) const;
  // A key below `v` that is not in the file (a missing key, a default).
  [[noreturn]] void failAt(const Value& v, std::string_view key, std::string_view reason) const;

  Value root(const YAML::Node& node) const;
  // The value at `key` below `parent` (the key need not exist; for messages).
  Value child(const Value& parent, std::string_view key, const YAML::Node& node,
              const YAML::Mark& mark) const;
  // The items of a list, as Values ("obstacles[0]", ...).
  std::vector<Value> items(const Value& list) const;
  // `v` shown with a label after it in messages: "figures[0] (fig3_1)".
  static Value labelled(Value v, std::string_view label);

  // Typed getters: each checks the node and the domain, or fails naming `v`.
  double number(const Value& v, Domain d = Domain::any) const;
  int integer(const Value& v, int min, double max) const;  // message "from MIN to MAX(%g)"
  bool boolean(const Value& v) const;
  std::string text(const Value& v) const;  // any scalar, well-formed UTF-8
  std::string choice(const Value& v, const std::vector<std::string_view>& options) const;
  // Exactly n numbers; `what` and `owner` fill the message ("expected 3 numbers for elbow3").
  std::vector<double> numbers(const Value& v, std::size_t n, std::string_view owner,
                              std::string_view what, Domain d = Domain::any) const;

 private:
  std::string origin_;
  std::string separator_;
};

// A mapping whose keys are checked at construction: each a plain name, unique, and one of
// `allowed`. Unknown keys are reported before any value is read, so a typo in a required key
// is named as the typo it is.
class Map {
 public:
  Map(const Reader& r, Value v, std::vector<std::string_view> allowed);

  std::optional<Value> get(std::string_view key) const;
  bool has(std::string_view key) const { return get(key).has_value(); }
  // The value, or fails "KEY: missing; expected EXPECTED".
  Value require(std::string_view key, std::string_view expected) const;
  const Value& self() const { return self_; }
  const std::vector<std::string>& keys() const { return keys_; }  // in file order

 private:
  const Reader& r_;
  Value self_;
  std::vector<std::string_view> allowed_;
  std::vector<std::string> keys_;
  std::vector<Value> entries_;
};

// What a node holds, for "got ..." in messages: "a mapping", "a list of 2 items", "3.5",
// "\"x\" (a quoted string, not a number)".
std::string describe(const YAML::Node& n);

// " (did you mean 'x'?)" when one candidate is close to what was written, else "".
std::string suggestion(std::string_view written, const std::vector<std::string_view>& candidates);

// A plain (unquoted) finite number, or nullopt.
std::optional<double> plainNumber(const YAML::Node& n);

// Well-formed UTF-8 (RFC 3629).
bool validUtf8(std::string_view s);

// Parses `text` as exactly one YAML document ("malformed YAML: ... (line L, column C)", "the file
// holds 2 YAML documents", or `empty_reason` when there is none). Guards yaml-cpp 0.7's endless
// loop on a stray ',' at the top level.
YAML::Node loadOneDocument(const Reader& r, const std::string& text, std::string_view what,
                           std::string_view empty_reason);

// Reads an input file of at most `max_bytes`: a regular file (not a folder, FIFO or device),
// else Error("FILE: <reason>"); `what` names it ("scenario file").
std::string readInputFile(const std::filesystem::path& file, std::string_view what,
                          std::uintmax_t max_bytes);

}  // namespace impnav::yaml
