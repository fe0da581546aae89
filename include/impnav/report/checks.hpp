// Evaluating a figure's checks on the runs' summary.json (docs/report.md, "Checks").
//
// A metric is a path into summary.json: a field (`reached`), a nested field
// (`flags_count.rescaled`, `controller.repulsion.range`), an element of an array (0-based:
// `max_abs_torque[2]` is joint 3), or a reduction of an array of numbers: `max(...)`, `min(...)`,
// `maxabs(...)`, `sum(...)`. Strict:
//   - a metric that names no field of the summary, an index out of range, an array compared
//     without an index or reduction, or a type that the operator cannot compare (a bool with <,
//     a number with a string) throw impnav::Error: the manifest is wrong, not the run;
//   - a null value (e.g. `time_to_reach` of a run that never reached) fails the check with a text
//     that says so, unless the check asks for null (`op: "==", value: null`);
//   - a run without a summary (it did not run, or could not start) fails its checks.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "impnav/report/manifest.hpp"

namespace impnav {

// The summaries of the runs, by run name.
class SummarySet {
 public:
  SummarySet();
  ~SummarySet();
  SummarySet(SummarySet&&) noexcept;
  SummarySet& operator=(SummarySet&&) noexcept;

  // Reads DIR/summary.json for `run`; throws impnav::Error naming the file if it is not JSON.
  // A missing file is not an error: the run simply has no summary.
  void load(const std::string& run, const std::filesystem::path& run_dir);
  // Adds a summary from JSON text; `origin` names it in messages.
  void add(const std::string& run, const std::string& json_text, const std::string& origin);
  bool contains(const std::string& run) const;
  // Where the run's summary came from ("" if none).
  std::string origin(const std::string& run) const;

  // The metric's value, formatted for a report ("0.00123", "true", "null", "[1.2, 3.4]").
  // Throws like evaluateChecks for a malformed or unknown metric.
  std::string show(const std::string& run, const std::string& metric) const;

  struct Impl;  // opaque: the parsed summaries
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

struct CheckResult {
  Check check;
  bool passed = false;
  std::string actual;       // the metric's value as text ("null", "true", "0.0042")
  std::string expected;     // "< 0.001", "== true", "> 0.8 (= 1.0 × fig3_1_1: max(...))"
  std::string message;      // one line for the report: why it passed or failed
};

// Evaluates one check / every check of a figure. Throws impnav::Error for a manifest error (see
// above), with the figure id, the check and the summary file in the message.
CheckResult evaluateCheck(const Check& check, const SummarySet& summaries,
                          const std::string& context = "");
std::vector<CheckResult> evaluateChecks(const FigureSpec& figure, const SummarySet& summaries);

// Throws impnav::Error if `metric` is not a well-formed metric expression.
void validateMetric(const std::string& metric);

}  // namespace impnav
