// The properties the fuzz targets check, shared with their regression test
// (tests/io/fuzz_regression_test.cpp runs every input of fuzz/regressions/ through them).
// Each returns "" when the input is handled as documented, else what went wrong; an exception
// other than impnav::Error escapes (the fuzzer then crashes, the test fails).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "impnav/core/error.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav::fuzzcheck {

inline constexpr const char* kOrigin = "fuzz.yaml";

// --- fuzz_scenario -----------------------------------------------------------------------------

namespace detail {

template <class Sc>  // Scenario<N> or ChainScenario
std::string runFew(Sc sc) {
  // A loaded scenario "can always start": run at most 20 steps of it and write its outputs.
  sc.duration = std::min(sc.duration, 20.0 * sc.dt);
  const auto res = simulate(sc);
  for (const auto& r : res.records) {
    if (!r.q.allFinite() || !r.qd.allFinite() || !r.tau.allFinite() || !r.x.allFinite() ||
        !r.target.allFinite() || !std::isfinite(r.t))
      return "a recorded step is not finite";
    if (r.has_obstacles && (!std::isfinite(r.clearance) || !r.sensed.allFinite()))
      return "a recorded clearance or sensed point is not finite";
  }
  const std::string csv = trajectoryCsv(res);
  for (const char* bad : {"nan", "inf"})
    if (csv.find(bad) != std::string::npos) return std::string("trajectory.csv holds ") + bad;
  const RunMetrics& m = res.metrics;
  if (!std::isfinite(m.final_error) || !std::isfinite(m.path_length) ||
      !std::isfinite(m.max_joint_limit_excursion) || !std::isfinite(m.navigation_time))
    return "a summary metric is not finite";
  for (double v : m.max_abs_torque)
    if (!std::isfinite(v)) return "max_abs_torque is not finite";
  if (m.status != 0 && !m.error) return "status 3 without an error";
  // The summary must serialize (nlohmann throws on text that is not UTF-8).
  const std::string json = summaryJson(sc, res).dump(2);
  if (json.empty()) return "empty summary.json";
  return "";
}

}  // namespace detail

// parseScenario on arbitrary bytes: a Scenario (which then runs and writes), or impnav::Error
// with a one-line message that starts with the file.
inline std::string checkScenarioInput(std::string_view bytes) {
  AnyScenario sc;
  try {
    sc = parseScenario(std::string(bytes), kOrigin);
  } catch (const Error& e) {
    const std::string message = e.what();
    if (message.rfind(std::string(kOrigin) + ": ", 0) != 0)
      return "the message does not start with the file: " + message;
    for (char c : message)
      if (static_cast<unsigned char>(c) < 32 || c == 127)
        return "the message holds a control byte or is not one line: " + message;
    return "";
  }
  return std::visit([](const auto& s) { return detail::runFew(s); }, sc);
}

// --- fuzz_inspect_line -------------------------------------------------------------------------

namespace detail {

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// Tokens of `text` by the documented rule (any whitespace for ' '; else the separator, each token
// trimmed).
inline std::vector<std::string_view> tokens(std::string_view text, char separator) {
  std::vector<std::string_view> out;
  if (separator == ' ') {
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && isSpace(text[i])) ++i;
      if (i >= text.size()) break;
      std::size_t j = i;
      while (j < text.size() && !isSpace(text[j])) ++j;
      out.push_back(text.substr(i, j - i));
      i = j;
    }
    return out;
  }
  std::size_t start = 0;
  for (std::size_t k = 0; k <= text.size(); ++k) {
    if (k == text.size() || text[k] == separator) {
      std::string_view tok = text.substr(start, k - start);
      while (!tok.empty() && isSpace(tok.front())) tok.remove_prefix(1);
      while (!tok.empty() && isSpace(tok.back())) tok.remove_suffix(1);
      out.push_back(tok);
      start = k + 1;
    }
  }
  return out;
}

inline bool sameDouble(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (a == 0.0 && b == 0.0);
}

inline std::string checkToken(std::string_view token) {
  const auto v = parseFiniteDouble(token);
  if (!v) return "";
  if (!std::isfinite(*v)) return "parseFiniteDouble returned a non-finite value";
  const std::string s(token);
  char* end = nullptr;
  const double ref = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size())
    return "parseFiniteDouble accepted what strtod does not read whole";
  if (!sameDouble(ref, *v)) return "parseFiniteDouble and strtod disagree on the value";
  return "";
}

inline std::string checkList(std::string_view text, char separator) {
  const ParsedList list = parseNumberList(text, separator);
  for (double x : list.values)
    if (!std::isfinite(x)) return "parseNumberList returned a non-finite value";
  if (!list.error.empty()) {
    for (char c : list.error)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) >= 127)
        return "parseNumberList's error message has an unprintable byte";
    return "";
  }
  const std::vector<std::string_view> toks = tokens(text, separator);
  if (toks.size() != list.values.size()) return "parseNumberList lost or invented a value";
  for (std::size_t i = 0; i < toks.size(); ++i) {
    const auto v = parseFiniteDouble(toks[i]);
    if (!v || !sameDouble(*v, list.values[i]))
      return "parseNumberList's value differs from parseFiniteDouble of its token";
  }
  return "";
}

}  // namespace detail

// The `inspect --batch` line parser (' ') and the option parser (',') on arbitrary bytes.
inline std::string checkInspectLine(std::string_view text) {
  std::string e = detail::checkToken(text);
  if (e.empty()) e = detail::checkList(text, ' ');
  if (e.empty()) e = detail::checkList(text, ',');
  for (std::string_view tok : detail::tokens(text, ' '))
    if (e.empty()) e = detail::checkToken(tok);
  return e;
}

}  // namespace impnav::fuzzcheck
