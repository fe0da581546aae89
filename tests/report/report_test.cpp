// The thesis-figures report (src/report/report.cpp) over synthesized runs: the summary table,
// one section per figure, the pictures by relative paths that exist, overlays, pass/fail marks,
// and a page that needs nothing from the network.
#include "impnav/report/report.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "impnav/core/error.hpp"
#include "report/synth.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kManifest = R"yaml(
title: "Report test"
figures:
  - id: straight
    figures: "3.1.1–3.1.2"
    title: "A straight line"
    caption: "K = 4, B = 4"
    claim: "straight, ~3.5 s"
    runs: [line]
    checks:
      - {metric: reached, op: "==", value: true}
      - {metric: time_to_reach, op: "<=", value: 6.0, note: "about 3.5 s"}
      - {metric: max_path_deviation, op: "<", value: 0.001}
  - id: compare
    figures: "3.4.1–3.4.2"
    title: "Two runs & <one> plot"
    claim: "(a) bends, (b) straight"
    runs: [{run: around, label: "(a) around"}, {run: line, label: "(b) straight"}]
    overlay: true
    checks:
      - {run: around, metric: max_path_deviation, op: ">", value: 0.002}
      - {run: around, metric: max_path_deviation, op: ">", value: {run: line, metric: max_path_deviation}}
      - {run: around, metric: time_to_reach, op: "<", value: 1.0, note: "fails on purpose"}
  - id: spatial
    figures: "4.2.4–4.2.5"
    title: "3-D"
    claim: "avoids"
    runs: [sphere]
    checks:
      - {metric: min_clearance, op: ">", value: 0}
  - id: stopped
    figures: "5.0.7"
    title: "stopped"
    claim: "never reaches"
    runs: [boom]
    checks:
      - {metric: reached, op: "==", value: false}
  - id: absent
    figures: "9.9.9"
    title: "never ran"
    claim: "nothing"
    runs: [ghost]
    checks:
      - {metric: reached, op: "==", value: true}
)yaml";

fs::path makeRuns(const fs::path& root) {
  fs::remove_all(root);
  const fs::path runs = root / "runs";
  testing::SynthRun line;
  line.name = "line";
  testing::writeSynthRun(runs / "line", line);
  testing::writeSynthRun(runs / "around", testing::planarAroundCircle("around"));
  testing::writeSynthRun(runs / "sphere", testing::spatialAroundSphere("sphere"));
  testing::SynthRun boom = line;
  boom.name = "boom";
  boom.stop_at = 1.0;
  testing::writeSynthRun(runs / "boom", boom);
  return runs;
}

TEST(Report, WritesTheSummaryTableSectionsPicturesAndMarks) {
  const fs::path root = fs::path(IMPNAV_TEST_TMP) / "report_html";
  const fs::path runs = makeRuns(root);
  const Manifest m = parseManifest(kManifest, "test-figures.yaml");
  const fs::path out = root / "report";
  ReportOptions options;
  options.command = "report_test";
  const ReportSummary s = writeReport(m, runs, out, options);
  EXPECT_EQ(s.index, out / "index.html");
  EXPECT_TRUE(s.manifest_errors.empty());
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  ASSERT_EQ(s.figures.size(), 5u);
  EXPECT_TRUE(s.figures[0].passed);
  EXPECT_EQ(s.figures[0].checks_passed, 3);
  EXPECT_FALSE(s.figures[1].passed);
  EXPECT_EQ(s.figures[1].checks_passed, 2);
  EXPECT_EQ(s.figures[1].checks_failed, 1);
  EXPECT_TRUE(s.figures[2].passed);
  EXPECT_TRUE(s.figures[3].passed) << "a check may expect a run that never reaches";
  ASSERT_FALSE(s.figures[3].problems.empty());
  EXPECT_NE(s.figures[3].problems[0].find("boom stopped at t = 1 s"), std::string::npos);
  EXPECT_FALSE(s.figures[4].passed);
  EXPECT_EQ(s.figures_passed, 3);
  EXPECT_EQ(s.figures_failed, 2);

  const std::string html = slurp(s.index);
  // Summary table first, then one section per figure, with escaped text.
  const auto table = html.find("<table class=\"summary\">");
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(table, html.find("<section class=\"figure\" id=\"straight\">"));
  for (const char* id : {"straight", "compare", "spatial", "stopped", "absent"}) {
    EXPECT_NE(html.find(fmt::format("<a href=\"#{}\">", id)), std::string::npos) << id;
    EXPECT_NE(html.find(fmt::format("<section class=\"figure\" id=\"{}\">", id)),
              std::string::npos) << id;
  }
  EXPECT_NE(html.find("Two runs &amp; &lt;one&gt; plot"), std::string::npos);
  EXPECT_NE(html.find("<b>Caption's parameters:</b> K = 4, B = 4"), std::string::npos);
  EXPECT_NE(html.find("<b>The thesis:</b> straight, ~3.5 s"), std::string::npos);
  EXPECT_NE(html.find("PASS 3/3"), std::string::npos);
  EXPECT_NE(html.find("FAIL 2/3"), std::string::npos);
  EXPECT_NE(html.find("fails on purpose"), std::string::npos);
  EXPECT_NE(html.find("ghost did not run"), std::string::npos);
  EXPECT_NE(html.find("STOPPED at t = 1 s: state not finite"), std::string::npos);
  EXPECT_NE(html.find("Made by <code>report_test</code>"), std::string::npos);

  // Every picture is referenced relatively and exists; SVG links too.
  const std::regex src("(src|href)=\"([^\"#][^\"]*)\"");
  int images = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), src); it != std::sregex_iterator();
       ++it) {
    const std::string ref = (*it)[2];
    EXPECT_EQ(ref.find(':'), std::string::npos) << "not relative: " << ref;
    EXPECT_NE(ref.front(), '/') << ref;
    EXPECT_TRUE(fs::exists(out / ref)) << ref;
    if ((*it)[1] == "src") ++images;
  }
  // line: 2, around: 2, sphere: 4, boom: 2, the overlay: 3 (shown twice: line is in two figures)
  EXPECT_EQ(images, 2 + 3 + 2 + 2 + 4 + 2);
  EXPECT_NE(html.find("overlays/compare_path.png"), std::string::npos);
  EXPECT_NE(html.find("../runs/sphere/path_xz.png"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "overlays" / "compare.gp"));

  // Offline: nothing from the network, no script.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
}

TEST(Report, AnUnknownMetricIsAManifestErrorShownOnThePage) {
  const fs::path root = fs::path(IMPNAV_TEST_TMP) / "report_bad_metric";
  const fs::path runs = makeRuns(root);
  const Manifest m = parseManifest(R"(
figures:
  - {id: f, figures: "1", title: t, claim: c, runs: [line],
     checks: [{metric: time_to_rech, op: "<", value: 1}]}
)", "bad.yaml");
  const ReportSummary s = writeReport(m, runs, root / "report");
  ASSERT_EQ(s.manifest_errors.size(), 1u);
  EXPECT_NE(s.manifest_errors[0].find("'time_to_rech' is not a field"), std::string::npos);
  EXPECT_FALSE(s.figures[0].passed);
  EXPECT_NE(slurp(s.index).find("checks not evaluated"), std::string::npos);
  // The library's evaluateChecks itself throws.
  SummarySet set;
  set.load("line", runs / "line");
  EXPECT_THROW(evaluateChecks(m.figures[0], set), Error);
}

TEST(Report, MissingPicturesAreDrawnFromTheCsv) {
  const fs::path root = fs::path(IMPNAV_TEST_TMP) / "report_draw_missing";
  const fs::path runs = makeRuns(root);
  ASSERT_FALSE(fs::exists(runs / "line" / "path.png"));
  const Manifest m = parseManifest(kManifest, "test-figures.yaml");
  ReportOptions o;
  o.draw_overlays = false;
  writeReport(m, runs, root / "report", o);
  EXPECT_TRUE(fs::exists(runs / "line" / "path.png"));
  EXPECT_FALSE(fs::exists(root / "report" / "overlays"));
}

// A run with a 3-D view (report/view.hpp) is linked to it; one without is not.
TEST(Report, LinksTheViewOfARunThatHasOne) {
  const fs::path root = fs::path(IMPNAV_TEST_TMP) / "report_view_link";
  const fs::path runs = makeRuns(root);
  std::ofstream(runs / "sphere" / "view.html") << "<!DOCTYPE html><title>view</title>";
  const Manifest m = parseManifest(kManifest, "test-figures.yaml");
  ReportOptions o;
  o.draw_overlays = false;
  writeReport(m, runs, root / "report", o);
  const std::string html = slurp(root / "report" / "index.html");
  EXPECT_NE(html.find("<a href=\"../runs/sphere/view.html\">3-D view of the run</a>"),
            std::string::npos);
  EXPECT_EQ(html.find("runs/line/view.html"), std::string::npos);
}

// A pose run (an arm from a file with target.orientation) shows its final rotation error in the
// summary line and the run's table; a run whose summary has null there (no orientation) does not.
TEST(Report, ShowsTheFinalRotationErrorOfAPoseRun) {
  const fs::path root = fs::path(IMPNAV_TEST_TMP) / "report_rotation";
  const fs::path runs = makeRuns(root);
  auto setField = [&](const std::string& run, const nlohmann::json& value) {
    nlohmann::json j = nlohmann::json::parse(slurp(runs / run / "summary.json"));
    j["final_rotation_error"] = value;
    std::ofstream(runs / run / "summary.json") << j.dump(2);
  };
  setField("sphere", 0.0123);
  setField("line", nullptr);
  const Manifest m = parseManifest(kManifest, "test-figures.yaml");
  ReportOptions o;
  o.draw_overlays = false;
  writeReport(m, runs, root / "report", o);
  const std::string html = slurp(root / "report" / "index.html");
  EXPECT_NE(html.find("final rotation error 0.0123 rad"), std::string::npos);
  const std::string cell = "<span>final rotation error</span><b>0.0123 rad</b>";
  const auto at = html.find(cell);
  EXPECT_NE(at, std::string::npos);
  EXPECT_EQ(html.find("<span>final rotation error</span>", at + 1), std::string::npos);
  EXPECT_EQ(html.find("<span>final rotation error</span>"), at);
}

// A run over its joint velocity limits (summary.json max_joint_speed_ratio ..): its one-line
// summary and its table say so; a run without the fields (a thesis arm) shows neither.
TEST(Report, ShowsTheJointSpeedsOfARunOverItsVelocityLimits) {
  const fs::path root = fs::path(IMPNAV_TEST_TMP) / "report_joint_speeds";
  const fs::path runs = makeRuns(root);
  nlohmann::json j = nlohmann::json::parse(slurp(runs / "sphere" / "summary.json"));
  j["max_joint_speed_ratio"] = 2.0617;
  j["max_joint_speed_joint"] = "panda_joint5";
  j["joint_speed_limit_exceeded"] = true;
  j["joint_speed_limit_steps"] = 288;
  std::ofstream(runs / "sphere" / "summary.json") << j.dump(2);
  const Manifest m = parseManifest(kManifest, "test-figures.yaml");
  ReportOptions o;
  o.draw_overlays = false;
  writeReport(m, runs, root / "report", o);
  const std::string html = slurp(root / "report" / "index.html");
  EXPECT_NE(html.find("joint speeds over their limits (peak 2.06 x (panda_joint5))"),
            std::string::npos);
  const std::string cell = "<span>peak joint speed / its limit</span><b>2.06 x (panda_joint5)</b>";
  const auto at = html.find(cell);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(html.find("<span>peak joint speed / its limit</span>", at + 1), std::string::npos);
  EXPECT_NE(html.find("<span>steps over a velocity limit</span><b>288</b>"), std::string::npos);
}

}  // namespace
}  // namespace impnav
