// Check evaluation on summary.json (src/report/checks.cpp): every operator and type, nulls,
// references to other runs, and the errors a wrong manifest must raise.
#include "impnav/report/checks.hpp"

#include <gtest/gtest.h>

#include "impnav/core/error.hpp"

namespace impnav {
namespace {

const char* kSummary = R"({
  "scenario": "a", "robot": "elbow3", "reached": true, "time_to_reach": 3.52,
  "final_error": 0.0004, "min_clearance": null, "max_abs_torque": [1.5, -7.25, 3.0],
  "torque_limits": [14, null, 14], "max_path_deviation": 0.0003, "trap_detected": false,
  "flags_count": {"rescaled": 12, "saturated": 0}, "controller": {"repulsion": null},
  "error": null, "robot_name": "elbow3"
})";

SummarySet summaries() {
  SummarySet s;
  s.add("a", kSummary, "runs/a/summary.json");
  s.add("b", R"({"reached": false, "time_to_reach": null, "max_abs_torque": [2.0, 9.0, 1.0],
                 "path_length": 0.5})", "runs/b/summary.json");
  return s;
}

Check check(const std::string& metric, const std::string& op, CheckValue value,
            const std::string& run = "a") {
  Check c;
  c.run = run;
  c.metric = metric;
  c.op = op;
  c.value = value;
  return c;
}

CheckValue number(double d) {
  CheckValue v;
  v.kind = CheckValue::Kind::number;
  v.number = d;
  return v;
}
CheckValue boolean(bool b) {
  CheckValue v;
  v.kind = CheckValue::Kind::boolean;
  v.boolean = b;
  return v;
}
CheckValue null() { return CheckValue{}; }
CheckValue metric(const std::string& run, const std::string& m, double scale = 1.0) {
  CheckValue v;
  v.kind = CheckValue::Kind::metric;
  v.run = run;
  v.text = m;
  v.scale = scale;
  return v;
}

TEST(Checks, NumbersWithEveryOperator) {
  const SummarySet s = summaries();
  EXPECT_TRUE(evaluateCheck(check("time_to_reach", "<", number(6)), s).passed);
  EXPECT_FALSE(evaluateCheck(check("time_to_reach", ">", number(6)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("time_to_reach", "<=", number(3.52)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("time_to_reach", ">=", number(3.52)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("time_to_reach", "==", number(3.52)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("time_to_reach", "!=", number(3.5)), s).passed);
  const CheckResult r = evaluateCheck(check("max_path_deviation", "<", number(0.0001)), s);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.actual, "0.0003");
  EXPECT_EQ(r.expected, "< 0.0001");
  EXPECT_EQ(r.message, "max_path_deviation = 0.0003, expected < 0.0001");
}

TEST(Checks, BoolsAndNestedFields) {
  const SummarySet s = summaries();
  EXPECT_TRUE(evaluateCheck(check("reached", "==", boolean(true)), s).passed);
  EXPECT_FALSE(evaluateCheck(check("reached", "==", boolean(false)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("trap_detected", "!=", boolean(true)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("flags_count.rescaled", ">", number(0)), s).passed);
  EXPECT_FALSE(evaluateCheck(check("flags_count.saturated", ">", number(0)), s).passed);
}

TEST(Checks, ArrayElementsAndReductions) {
  const SummarySet s = summaries();
  EXPECT_TRUE(evaluateCheck(check("max_abs_torque[2]", "==", number(3.0)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("max(max_abs_torque)", "==", number(3.0)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("min(max_abs_torque)", "==", number(-7.25)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("maxabs(max_abs_torque)", "==", number(7.25)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("sum(max_abs_torque)", "==", number(-2.75)), s).passed);
  EXPECT_EQ(s.show("a", "max_abs_torque"), "[1.5, -7.25, 3]");
}

TEST(Checks, NullFailsWithAClearTextUnlessNullIsAskedFor) {
  const SummarySet s = summaries();
  const CheckResult r = evaluateCheck(check("time_to_reach", "<", number(5), "b"), s);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.actual, "null");
  EXPECT_EQ(r.message, "time_to_reach is null (the run never reached the target), expected < 5");
  EXPECT_FALSE(evaluateCheck(check("min_clearance", "==", number(0)), s).passed);
  EXPECT_TRUE(evaluateCheck(check("min_clearance", "==", null()), s).passed);
  EXPECT_FALSE(evaluateCheck(check("min_clearance", "!=", null()), s).passed);
  EXPECT_TRUE(evaluateCheck(check("time_to_reach", "!=", null()), s).passed);
  // null inside a path, and an element that is null
  const CheckResult nested = evaluateCheck(check("controller.repulsion.range", ">", number(0)), s);
  EXPECT_FALSE(nested.passed);
  EXPECT_NE(nested.message.find("controller.repulsion is null"), std::string::npos);
  const CheckResult element = evaluateCheck(check("max(torque_limits)", "<=", number(14)), s);
  EXPECT_FALSE(element.passed);
  EXPECT_NE(element.message.find("torque_limits[1] is null"), std::string::npos);
}

TEST(Checks, ReferencesToAnotherRun) {
  const SummarySet s = summaries();
  const CheckResult r = evaluateCheck(
      check("max(max_abs_torque)", "<", metric("b", "max(max_abs_torque)")), s);
  EXPECT_TRUE(r.passed);
  EXPECT_EQ(r.expected, "< 9 (= b: max(max_abs_torque))");
  EXPECT_FALSE(evaluateCheck(
      check("max(max_abs_torque)", "<", metric("b", "max(max_abs_torque)", 0.25)), s).passed);
  // a reference that is null, or to a run without a summary, fails the check
  EXPECT_FALSE(evaluateCheck(check("time_to_reach", "<", metric("b", "time_to_reach")), s).passed);
  const CheckResult missing = evaluateCheck(check("time_to_reach", "<",
                                                  metric("nobody", "time_to_reach")), s);
  EXPECT_FALSE(missing.passed);
  EXPECT_NE(missing.message.find("nobody has no summary.json"), std::string::npos);
}

TEST(Checks, ARunWithoutASummaryFails) {
  const SummarySet s = summaries();
  const CheckResult r = evaluateCheck(check("reached", "==", boolean(true), "c"), s);
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.message, "c has no summary.json (it did not run)");
}

void expectError(const Check& c, const std::string& fragment) {
  const SummarySet s = summaries();
  try {
    evaluateCheck(c, s, "figure x: checks[0]");
    FAIL() << "no error for " << c.metric;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
    EXPECT_NE(what.find("figure x: checks[0]"), std::string::npos) << what;
  }
}

TEST(Checks, AWrongManifestIsAnErrorNotAFailure) {
  expectError(check("max_path_deviatio", "<", number(1)),
              "runs/a/summary.json: metric 'max_path_deviatio': 'max_path_deviatio' is not a "
              "field of the summary");
  expectError(check("max_abs_torque[3]", "<", number(1)), "index [3] is out of range");
  expectError(check("max_abs_torque", "<", number(1)), "pick an element");
  expectError(check("reached", "<", number(1)), "is true/false (true), but the check compares "
                                                "it with a number");
  expectError(check("reached", "==", number(1)), "compares it with a number");
  expectError(check("robot", "==", boolean(true)), "is a string");
  expectError(check("flags_count.nothing", ">", number(0)),
              "'nothing' is not a field of flags_count");
  expectError(check("reached.x", ">", number(0)), "not an object with field 'x'");
}

TEST(Checks, MalformedMetrics) {
  for (const char* bad : {"", "max(", "median(max_abs_torque)", "a[x]", "a..b", "a.", "[1]",
                          "a[-1]", "a b"}) {
    EXPECT_THROW(validateMetric(bad), Error) << bad;
  }
  for (const char* good : {"reached", "a.b.c", "a[0]", "a[1].b", "max(a)", "maxabs(a.b)"}) {
    EXPECT_NO_THROW(validateMetric(good)) << good;
  }
}

TEST(Checks, GarbledSummaryNamesTheFile) {
  SummarySet s;
  try {
    s.add("a", "{\"reached\": tru", "runs/a/summary.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("runs/a/summary.json: not valid JSON"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace impnav
