// The figures manifest (src/report/manifest.cpp): the bundled scenarios/figures.yaml
// loads and names only documented summary fields, and every malformed entry is rejected with
// the file, the entry and the key in the message.
#include "impnav/report/manifest.hpp"

#include <gtest/gtest.h>

#include <set>

#include "impnav/core/error.hpp"

namespace impnav {
namespace {

const std::filesystem::path kBundled =
    std::filesystem::path(IMPNAV_SOURCE_DIR) / "scenarios" / "figures.yaml";

// The summary.json fields of docs/outputs.md (the contract's and impnav's additions).
const std::set<std::string> kSummaryFields = {
    "scenario", "robot", "reached", "time_to_reach", "final_error", "min_clearance",
    "max_abs_torque", "torque_limit_exceeded", "max_path_deviation", "path_length",
    "max_joint_limit_excursion", "trap_detected", "navigation_time", "steps", "wall_time_s",
    "status", "error", "description", "dof", "start", "start_joints", "target", "obstacles",
    "joint_limits", "torque_limits", "controller", "simulation", "tolerance", "overshoot",
    "max_commanded_torque", "max_tracking_error_last_period", "flags_count"};

std::string topField(const std::string& metric) {
  std::string m = metric;
  if (const auto p = m.find('('); p != std::string::npos) m = m.substr(p + 1);
  const auto end = m.find_first_of(".[)");
  return end == std::string::npos ? m : m.substr(0, end);
}

TEST(Manifest, TheBundledManifestLoadsAndNamesDocumentedFields) {
  const Manifest m = loadManifest(kBundled);
  ASSERT_GE(m.figures.size(), 20u);
  std::set<std::string> ids;
  for (const FigureSpec& f : m.figures) {
    EXPECT_TRUE(ids.insert(f.id).second) << f.id;
    EXPECT_FALSE(f.checks.empty()) << f.id << " has no checks";
    EXPECT_FALSE(f.claim.empty()) << f.id;
    for (const Check& c : f.checks) {
      EXPECT_TRUE(kSummaryFields.count(topField(c.metric))) << f.id << ": " << c.metric;
      if (c.value.kind == CheckValue::Kind::metric) {
        EXPECT_TRUE(kSummaryFields.count(topField(c.value.text))) << f.id << ": " << c.value.text;
      }
    }
  }
  // The comparisons shared/spec/thesis-figures.md asks to draw together are overlays.
  for (const char* id : {"fig3_4_1", "fig4_3_2", "fig4_6_1", "fig5_0_1"}) {
    bool found = false;
    for (const FigureSpec& f : m.figures)
      if (f.id == id) found = f.overlay && f.runs.size() >= 2;
    EXPECT_TRUE(found) << id;
  }
  const std::vector<std::string> runs = m.allRuns();
  EXPECT_EQ(std::set<std::string>(runs.begin(), runs.end()).size(), runs.size());
}

const char* kGood = R"yaml(
title: test report
figures:
  - id: one
    figures: "3.1.1"
    title: first
    claim: straight
    runs: [r1]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: time_to_reach, op: "<", value: 5, note: about 3.5 s}
  - id: two
    figures: "3.4.1"
    title: second
    claim: compared
    runs: [{run: r2, label: "(a)"}, r1]
    overlay: true
    checks:
      - {run: r2, metric: "max(max_abs_torque)", op: ">", value: {run: r1, metric: "max(max_abs_torque)", scale: 1.5}}
      - {run: r1, metric: robot, op: "==", value: planar2}
      - {run: r1, metric: min_clearance, op: "==", value: null}
)yaml";

TEST(Manifest, ParsesEveryKindOfEntry) {
  const Manifest m = parseManifest(kGood, "test.yaml");
  EXPECT_EQ(m.title, "test report");
  ASSERT_EQ(m.figures.size(), 2u);
  const FigureSpec& a = m.figures[0];
  EXPECT_EQ(a.checks[0].run, "r1");  // defaults to the figure's only run
  EXPECT_EQ(a.checks[0].value.kind, CheckValue::Kind::boolean);
  EXPECT_EQ(a.checks[1].value.kind, CheckValue::Kind::number);
  EXPECT_EQ(a.checks[1].note, "about 3.5 s");
  const FigureSpec& b = m.figures[1];
  EXPECT_TRUE(b.overlay);
  EXPECT_EQ(b.runs[0].label, "(a)");
  EXPECT_EQ(b.checks[0].value.kind, CheckValue::Kind::metric);
  EXPECT_EQ(b.checks[0].value.run, "r1");
  EXPECT_DOUBLE_EQ(b.checks[0].value.scale, 1.5);
  EXPECT_EQ(b.checks[1].value.kind, CheckValue::Kind::string);
  EXPECT_EQ(b.checks[2].value.kind, CheckValue::Kind::null);
  EXPECT_EQ(m.allRuns(), (std::vector<std::string>{"r1", "r2"}));
}

void expectRejected(const std::string& yaml, const std::string& fragment) {
  try {
    parseManifest(yaml, "bad.yaml");
    FAIL() << "accepted:\n" << yaml;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

std::string figure(const std::string& extra_keys, const std::string& checks = "") {
  return "figures:\n  - id: f\n    figures: '1'\n    title: t\n    claim: c\n    runs: [r1, r2]\n" +
         extra_keys + (checks.empty() ? "" : "    checks:\n" + checks);
}

TEST(Manifest, RejectsMalformedEntriesWithFileEntryAndKey) {
  expectRejected("figures: [", "bad.yaml: malformed YAML");
  expectRejected("[1, 2]", "bad.yaml: expected a mapping with 'figures'");
  expectRejected("figure: []", "bad.yaml: figure: unknown key");
  expectRejected(figure("    colour: red\n"), "bad.yaml: figures[0] (f): colour: unknown key");
  expectRejected("figures:\n  - {id: f, title: t, claim: c, runs: [r]}\n",
                 "figures[0] (f): figures: missing");
  expectRejected("figures:\n  - {id: 'a b', figures: '1', title: t, claim: c, runs: [r]}\n",
                 "figures[0]: id: 'a b' is not a valid id");
  expectRejected("figures:\n  - {id: f, figures: '1', title: t, claim: c, runs: [r]}\n"
                 "  - {id: f, figures: '1', title: t, claim: c, runs: [r]}\n",
                 "figures[1]: id: 'f' appears twice");
  expectRejected("figures:\n  - {id: f, figures: '1', title: t, claim: c, runs: []}\n",
                 "runs: expected a non-empty list");
  expectRejected("figures:\n  - {id: f, figures: '1', title: t, claim: c, runs: [../x]}\n",
                 "runs[0]: '../x' is not a scenario name");
  expectRejected("figures:\n  - {id: f, figures: '1', title: t, claim: c, runs: [r], "
                 "overlay: true}\n", "overlay: an overlay needs at least two runs");
  expectRejected(figure("    overlay: yes please\n"), "overlay: must be true or false");
  expectRejected(figure("", "      - {metric: reached, op: '==', value: true}\n"),
                 "checks[0]: run: missing (the figure has several runs");
  expectRejected(figure("", "      - {run: r3, metric: reached, op: '==', value: true}\n"),
                 "checks[0]: run: 'r3' is not one of this figure's runs");
  expectRejected(figure("", "      - {run: r1, metric: 'max(', op: '==', value: 1}\n"),
                 "checks[0]: metric: metric 'max(': ");
  expectRejected(figure("", "      - {run: r1, metric: reached, op: '=', value: true}\n"),
                 "checks[0]: op: '=' is not an operator");
  expectRejected(figure("", "      - {run: r1, metric: reached, op: '<', value: true}\n"),
                 "checks[0]: op: '<' compares numbers, but the value is not a number");
  expectRejected(figure("", "      - {run: r1, metric: reached, op: '=='}\n"),
                 "checks[0]: value: missing");
  expectRejected(figure("", "      - {run: r1, metric: reached, op: '==', value: [1]}\n"),
                 "checks[0]: value: expected a number");
  expectRejected(figure("", "      - {run: r1, metric: x, op: '<', value: {run: r9, metric: x}}\n"),
                 "checks[0]: value: run: 'r9' is not a run of any figure");
  expectRejected(figure("", "      - {run: r1, metric: x, op: '<', value: {metric: x, "
                            "scale: big}}\n"),
                 "value: scale: 'big' is not a number");
}

TEST(Manifest, ScenariosFolderIsBelowTheManifest) {
  const Manifest m = parseManifest("scenarios: thesis\n" + figure(""), "/x/figures.yaml");
  EXPECT_EQ(m.scenario_dir, std::filesystem::path("/x/thesis"));
  EXPECT_EQ(parseManifest(figure(""), "/x/figures.yaml").scenario_dir,
            std::filesystem::path("/x/"));
  expectRejected("scenarios: ../elsewhere\n" + figure(""), "bad.yaml: scenarios: '../elsewhere'");
  expectRejected("scenarios: /abs\n" + figure(""), "must be a folder below the manifest's own");
}

TEST(Manifest, AMissingFileIsNamed) {
  try {
    loadManifest("/nonexistent/figures.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/figures.yaml: cannot be read"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace impnav
