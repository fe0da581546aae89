#include "impnav/report/report.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "impnav/io/summary_reader.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string esc(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// A relative URL from the report's folder to `file`, percent-encoded.
std::string url(const fs::path& file, const fs::path& from_dir) {
  std::error_code ec;
  fs::path rel = fs::relative(fs::absolute(file), fs::absolute(from_dir), ec);
  if (ec || rel.empty()) rel = fs::absolute(file);
  const std::string s = rel.generic_string();
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~')
      out += static_cast<char>(c);
    else
      out += fmt::format("%{:02X}", c);
  }
  return out;
}

bool nonEmpty(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec) && fs::file_size(p, ec) > 0;
}

// A field of a summary, if it is there and a number / bool / string.
std::optional<double> num(const json& s, const char* key) {
  const auto it = s.find(key);
  if (it == s.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}
std::optional<bool> flag(const json& s, const char* key) {
  const auto it = s.find(key);
  if (it == s.end() || !it->is_boolean()) return std::nullopt;
  return it->get<bool>();
}

// Lengths in mm: three decimals below a millimetre (round-off shows as 0.000), else 3 digits.
std::string mm(std::optional<double> metres) {
  if (!metres) return "—";
  const double v = *metres * 1e3;
  return std::abs(v) < 1.0 ? fmt::format("{:.3f} mm", v) : fmt::format("{:.3g} mm", v);
}
// Angles in rad: three significant digits (a pose's rotation error).
std::string radians(std::optional<double> rad) {
  return rad ? fmt::format("{:.3g} rad", *rad) : std::string("—");
}
std::string seconds(std::optional<double> s) {
  return s ? fmt::format("{:.3g} s", *s) : std::string("—");
}

// summary.json's max_joint_speed_ratio and its joint: "2.06 x (panda_joint5)".
std::string jointSpeedPeak(const json& s) {
  const auto r = num(s, "max_joint_speed_ratio");
  if (!r) return "—";
  const auto it = s.find("max_joint_speed_joint");
  return it != s.end() && it->is_string()
             ? fmt::format("{:.3g} x ({})", *r, it->get<std::string>())
             : fmt::format("{:.3g} x", *r);
}

std::string numbers(const json& s, const char* key, const char* unit) {
  const auto it = s.find(key);
  if (it == s.end() || !it->is_array()) return "—";
  std::string out;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const json& v = (*it)[i];
    out += i ? ", " : "";
    out += v.is_number() ? fmt::format("{:.3g}", v.get<double>()) : std::string("none");
  }
  return fmt::format("[{}] {}", out, unit);
}

struct RunInfo {
  std::string name;
  fs::path dir;
  bool has_summary = false;
  json summary;
  int dims = 2;
  std::string error;  // summary "error" reason
};

RunInfo readRun(const std::string& name, const fs::path& runs_root) {
  RunInfo r;
  r.name = name;
  r.dir = runs_root / name;
  std::optional<json> summary = readSummary(r.dir);
  if (!summary) return r;
  r.summary = std::move(*summary);
  r.has_summary = true;
  if (auto d = num(r.summary, "dof")) r.dims = static_cast<int>(*d);
  else if (nonEmpty(r.dir / "path_xy.png")) r.dims = 3;
  if (auto it = r.summary.find("error"); it != r.summary.end() && !it->is_null()) {
    if (it->is_object() && it->contains("reason") && (*it)["reason"].is_string()) {
      r.error = (*it)["reason"].get<std::string>();
      if (it->contains("time") && (*it)["time"].is_number())
        r.error = fmt::format("at t = {:.3g} s: {}", (*it)["time"].get<double>(), r.error);
    } else {
      r.error = it->dump();
    }
  }
  return r;
}

// One line of what a run did, for the summary table.
std::string measured(const RunInfo& r) {
  if (!r.has_summary) return "did not run (no summary.json)";
  const json& s = r.summary;
  std::vector<std::string> parts;
  if (!r.error.empty()) parts.push_back("STOPPED " + r.error);
  const auto reached = flag(s, "reached");
  if (reached && *reached)
    parts.push_back(fmt::format("reached at {}", seconds(num(s, "time_to_reach"))));
  else if (reached)
    parts.push_back(fmt::format("not reached (final error {})", mm(num(s, "final_error"))));
  if (auto e = num(s, "final_rotation_error"))  // a pose target (arms from files)
    parts.push_back(fmt::format("final rotation error {}", radians(e)));
  if (auto c = num(s, "min_clearance")) parts.push_back(fmt::format("min clearance {}", mm(c)));
  if (auto d = num(s, "max_path_deviation"))
    parts.push_back(fmt::format("path deviation {}", mm(d)));
  if (auto o = num(s, "overshoot"); o && *o > 0) parts.push_back(fmt::format("overshoot {}", mm(o)));
  if (auto t = flag(s, "trap_detected"); t && *t) {
    const auto nav = num(s, "navigation_time");
    parts.push_back(nav && *nav > 0 ? fmt::format("trap, navigated {}", seconds(nav))
                                    : std::string("trapped"));
  }
  if (auto e = num(s, "max_tracking_error_last_period"))
    parts.push_back(fmt::format("tracking error {}", mm(e)));
  if (auto x = flag(s, "torque_limit_exceeded"); x && *x) parts.push_back("a torque limit was hit");
  if (auto x = flag(s, "joint_speed_limit_exceeded"); x && *x)
    parts.push_back(fmt::format("joint speeds over their limits (peak {})", jointSpeedPeak(s)));
  return fmt::format("{}", fmt::join(parts, "; "));
}

// The measured outcome of one run, as a grid of labelled values.
void runTable(std::string& h, const RunInfo& r) {
  const json& s = r.summary;
  auto cell = [&](const std::string& k, const std::string& v, bool wide = false) {
    h += fmt::format("<div{}><span>{}</span><b>{}</b></div>\n", wide ? " class=\"wide\"" : "",
                     esc(k), esc(v));
  };
  auto yesNo = [](std::optional<bool> b) { return b ? (*b ? "yes" : "no") : "—"; };
  h += "<div class=\"kv\">\n";
  cell("status", r.error.empty() ? "ran to its end" : "STOPPED " + r.error, !r.error.empty());
  cell("reached", yesNo(flag(s, "reached")));
  cell("time to reach", seconds(num(s, "time_to_reach")));
  cell("final error", mm(num(s, "final_error")));
  if (num(s, "final_rotation_error"))  // null or absent without a pose target
    cell("final rotation error", radians(num(s, "final_rotation_error")));
  cell("min clearance", mm(num(s, "min_clearance")));
  cell("max path deviation", mm(num(s, "max_path_deviation")));
  cell("overshoot", mm(num(s, "overshoot")));
  if (num(s, "max_tracking_error_last_period"))
    cell("tracking error (last period)", mm(num(s, "max_tracking_error_last_period")));
  cell("max |τ| applied", numbers(s, "max_abs_torque", "N m"));
  cell("max |τ| commanded", numbers(s, "max_commanded_torque", "N m"));
  cell("torque limits", numbers(s, "torque_limits", "N m"));
  cell("a limit commanded past", yesNo(flag(s, "torque_limit_exceeded")));
  if (auto x = num(s, "max_joint_limit_excursion"))
    cell("joint-limit excursion", fmt::format("{:.3g} rad", *x));
  if (num(s, "max_joint_speed_ratio")) {  // arms from files with joint velocity limits
    cell("peak joint speed / its limit", jointSpeedPeak(s));
    if (auto st = num(s, "joint_speed_limit_steps"))
      cell("steps over a velocity limit", fmt::format("{:.0f}", *st));
  }
  cell("trap detected", yesNo(flag(s, "trap_detected")));
  cell("navigation time", seconds(num(s, "navigation_time")));
  if (auto st = num(s, "steps")) cell("steps", fmt::format("{:.0f}", *st));
  if (auto w = num(s, "wall_time_s")) cell("wall time", fmt::format("{:.3g} s", *w));
  h += "</div>\n";
}

// <figure> for one picture stem in `dir`: the PNG, a link to the SVG and to the script.
void picture(std::string& h, const fs::path& dir, const std::string& stem,
             const std::string& caption, const fs::path& script, const fs::path& out_dir) {
  const fs::path png = dir / (stem + ".png"), svg = dir / (stem + ".svg");
  h += "<figure>";
  h += fmt::format("<a href=\"{}\"><img src=\"{}\" alt=\"{}\"></a>",
                   url(nonEmpty(svg) ? svg : png, out_dir), url(png, out_dir), esc(caption));
  h += fmt::format("<figcaption>{}", esc(caption));
  if (nonEmpty(svg)) h += fmt::format(" · <a href=\"{}\">SVG</a>", url(svg, out_dir));
  if (nonEmpty(script)) h += fmt::format(" · <a href=\"{}\">gnuplot script</a>",
                                       url(script, out_dir));
  h += "</figcaption></figure>\n";
}

std::string stemCaption(const std::string& stem) {
  if (stem.ends_with("time")) return "(a) position, (b) joint angles, (c) torques vs time";
  if (stem.ends_with("_xy")) return "x–y projection";
  if (stem.ends_with("_xz")) return "x–z projection";
  if (stem.ends_with("_position")) return "tool position vs time";
  if (stem.ends_with("_torques")) return "actuator torques vs time";
  return "tool-point path";
}

const char* kCss = R"css(
:root { --ok: #1a7f37; --bad: #c62828; --warn: #9a6700; --line: #d0d7de; --soft: #f6f8fa; }
* { box-sizing: border-box; }
body { font-family: system-ui, -apple-system, "Segoe UI", "DejaVu Sans", sans-serif; margin: 0;
  color: #1f2328; line-height: 1.45; }
header, main, footer { max-width: 1280px; margin: 0 auto; padding: 0 20px; }
header { padding-top: 18px; }
h1 { font-size: 1.6em; margin: 0.3em 0; }
h2 { font-size: 1.3em; margin: 0; }
h3 { font-size: 1.05em; margin: 1.2em 0 0.4em; }
section.figure { border: 1px solid var(--line); border-radius: 8px; padding: 14px 18px;
  margin: 22px 0; }
section.figure > header { padding: 0; display: flex; gap: 12px; align-items: baseline;
  flex-wrap: wrap; }
table { border-collapse: collapse; margin: 8px 0; }
th, td { border: 1px solid var(--line); padding: 4px 8px; text-align: left; vertical-align: top; }
thead th { background: var(--soft); }
table.summary { width: 100%; }
.kv { display: grid; grid-template-columns: repeat(auto-fill, minmax(190px, 1fr)); gap: 6px;
  margin: 8px 0 12px; }
.kv > div { background: var(--soft); border-radius: 6px; padding: 4px 8px; }
.kv span { display: block; font-size: 0.78em; color: #57606a; }
.kv > div.wide { grid-column: 1 / -1; color: var(--bad); }
.badge { display: inline-block; padding: 1px 8px; border-radius: 10px; font-weight: 700;
  font-size: 0.85em; color: #fff; white-space: nowrap; }
.pass { background: var(--ok); } .fail { background: var(--bad); }
.none { background: #6e7781; } .warn { background: var(--warn); }
.claim { background: #eef6ff; border-left: 4px solid #0969da; padding: 6px 10px; margin: 8px 0; }
.caption { color: #444; margin: 6px 0; }
.problems { color: var(--bad); }
.pics { display: grid; grid-template-columns: repeat(auto-fill, minmax(520px, 1fr)); gap: 14px;
  align-items: start; }
figure { margin: 0; }
figure img { width: 100%; height: auto; border: 1px solid var(--line); background: #fff; }
figcaption { font-size: 0.85em; color: #555; }
code { background: var(--soft); padding: 0 3px; border-radius: 3px; }
footer { color: #555; font-size: 0.85em; padding-bottom: 30px; }
)css";

std::string badge(const FigureOutcome& f, std::size_t checks) {
  if (checks == 0) return "<span class=\"badge none\">NO CHECKS</span>";
  if (f.passed) return fmt::format("<span class=\"badge pass\">PASS {}/{}</span>",
                                   f.checks_passed, checks);
  return fmt::format("<span class=\"badge fail\">FAIL {}/{}</span>", f.checks_passed, checks);
}

}  // namespace

ReportSummary writeReport(const Manifest& manifest, const fs::path& runs_root,
                          const fs::path& out_dir, const ReportOptions& options) {
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the report folder: {}", out_dir.string(),
                                  ec.message()));
  ReportSummary summary;
  summary.index = out_dir / "index.html";

  // Every run once: its summary, its pictures (drawn if missing and asked for).
  std::map<std::string, RunInfo> runs;
  SummarySet summaries;
  for (const std::string& name : manifest.allRuns()) {
    RunInfo r = readRun(name, runs_root);
    if (r.has_summary) summaries.load(name, r.dir);
    if (options.draw_missing && nonEmpty(r.dir / "trajectory.csv") &&
        !nonEmpty(r.dir / "path.png")) {
      try {
        plotRun(r.dir, options.plot);
      } catch (const Error& e) {
        summary.warnings.push_back(e.what());
      }
    }
    runs.emplace(name, std::move(r));
  }

  std::string body;
  std::vector<std::string> summary_rows;
  for (const FigureSpec& fig : manifest.figures) {
    FigureOutcome outcome;
    outcome.id = fig.id;
    std::vector<CheckResult> results;
    std::string check_error;
    try {
      results = evaluateChecks(fig, summaries);
    } catch (const Error& e) {
      check_error = e.what();
      summary.manifest_errors.push_back(check_error);
    }
    for (const CheckResult& c : results) (c.passed ? outcome.checks_passed : outcome.checks_failed)++;
    bool all_ran = true;
    for (const FigureRun& fr : fig.runs) {
      const RunInfo& r = runs.at(fr.run);
      if (!r.has_summary) {
        all_ran = false;
        outcome.problems.push_back(fmt::format("{} did not run (no {})", fr.run,
                                               (r.dir / "summary.json").string()));
      } else if (!r.error.empty()) {
        outcome.problems.push_back(fmt::format("{} stopped {}", fr.run, r.error));
      }
    }
    if (!check_error.empty()) outcome.problems.push_back("checks not evaluated: " + check_error);
    outcome.passed = all_ran && check_error.empty() && !fig.checks.empty() &&
                     outcome.checks_failed == 0;

    // The overlay, if asked for and every run has a trajectory.
    std::string overlay_html;
    if (fig.overlay && options.draw_overlays) {
      std::vector<OverlayRun> ov;
      for (const FigureRun& fr : fig.runs)
        if (nonEmpty(runs.at(fr.run).dir / "trajectory.csv"))
          ov.push_back({runs.at(fr.run).dir, fr.label.empty() ? fr.run : fr.label});
      const fs::path stem = out_dir / "overlays" / fig.id;
      if (ov.size() >= 2) {
        try {
          const PlotResult pr = plotOverlay(ov, stem, "Fig. " + fig.figures, options.plot);
          overlay_html += "<h3>The runs together</h3>\n<div class=\"pics\">\n";
          for (const std::string& suffix : overlayPictureSuffixes(
                   runs.at(fig.runs[0].run).dims))
            if (nonEmpty(stem.parent_path() / (fig.id + suffix + ".png")))
              picture(overlay_html, stem.parent_path(), fig.id + suffix, stemCaption(suffix),
                      pr.script, out_dir);
          overlay_html += "</div>\n";
        } catch (const Error& e) {
          summary.warnings.push_back(e.what());
          outcome.problems.push_back(fmt::format("overlay not drawn: {}", e.what()));
        }
      } else {
        outcome.problems.push_back("overlay not drawn: fewer than two runs have a trajectory");
      }
    }
    (outcome.passed ? summary.figures_passed : summary.figures_failed)++;

    // Summary row.
    std::string measured_html;
    for (const FigureRun& fr : fig.runs)
      measured_html += fmt::format("<div><b>{}</b>: {}</div>", esc(fr.label.empty() ? fr.run
                                                                                  : fr.label),
                                   esc(measured(runs.at(fr.run))));
    summary_rows.push_back(fmt::format(
        "<tr><td><a href=\"#{}\">{}</a></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
        esc(fig.id), esc(fig.figures), esc(fig.title), esc(fig.claim), measured_html,
        badge(outcome, fig.checks.size())));

    // Section.
    std::string& h = body;
    h += fmt::format("<section class=\"figure\" id=\"{}\">\n<header><h2>Fig. {} — {}</h2>{}"
                     "</header>\n",
                     esc(fig.id), esc(fig.figures), esc(fig.title),
                     badge(outcome, fig.checks.size()));
    if (!fig.caption.empty())
      h += fmt::format("<p class=\"caption\"><b>Caption's parameters:</b> {}</p>\n",
                       esc(fig.caption));
    h += fmt::format("<p class=\"claim\"><b>The thesis:</b> {}</p>\n", esc(fig.claim));
    if (!fig.notes.empty()) h += fmt::format("<p>{}</p>\n", esc(fig.notes));
    if (!outcome.problems.empty()) {
      h += "<ul class=\"problems\">\n";
      for (const std::string& p : outcome.problems) h += fmt::format("<li>{}</li>\n", esc(p));
      h += "</ul>\n";
    }
    if (!results.empty()) {
      h += "<table class=\"checks\"><thead><tr><th>run</th><th>check</th><th>expected</th>"
           "<th>measured</th><th>result</th></tr></thead><tbody>\n";
      for (const CheckResult& c : results)
        h += fmt::format("<tr><td>{}</td><td><code>{}</code>{}</td><td><code>{}</code></td>"
                         "<td><code>{}</code></td><td><span class=\"badge {}\">{}</span> {}</td>"
                         "</tr>\n",
                         esc(c.check.run), esc(c.check.metric),
                         c.check.note.empty() ? "" : "<br>" + esc(c.check.note), esc(c.expected),
                         esc(c.actual), c.passed ? "pass" : "fail", c.passed ? "PASS" : "FAIL",
                         esc(c.message));
      h += "</tbody></table>\n";
    }
    h += overlay_html;
    for (const FigureRun& fr : fig.runs) {
      const RunInfo& r = runs.at(fr.run);
      h += fmt::format("<h3>Run <code>{}</code>{}</h3>\n", esc(fr.run),
                       fr.label.empty() ? "" : " — " + esc(fr.label));
      if (!r.has_summary) {
        h += fmt::format("<p class=\"problems\">No summary.json in {}: the run did not run or "
                         "could not start.</p>\n", esc(r.dir.string()));
        continue;
      }
      if (auto d = r.summary.find("description"); d != r.summary.end() && d->is_string() &&
                                                  !d->get<std::string>().empty())
        h += fmt::format("<p>{}</p>\n", esc(d->get<std::string>()));
      runTable(h, r);
      if (nonEmpty(r.dir / "view.html"))  // the run's 3-D view (report/view.hpp)
        h += fmt::format("<p><a href=\"{}\">3-D view of the run</a> (play it, turn it)</p>\n",
                         url(r.dir / "view.html", out_dir));
      h += "<div class=\"pics\">\n";
      int shown = 0;
      for (const std::string& stem : runPictureStems(r.dims)) {
        if (!nonEmpty(r.dir / (stem + ".png"))) continue;
        picture(h, r.dir, stem, stemCaption(stem), r.dir / "plot.gp", out_dir);
        ++shown;
      }
      if (shown == 0) h += "<p class=\"problems\">No pictures (gnuplot did not draw them).</p>\n";
      h += "</div>\n";
    }
    h += "</section>\n";
    summary.figures.push_back(outcome);
  }

  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  // Nothing may come from elsewhere; inline styles and local images only.
  page += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
          "img-src 'self' file: data:; style-src 'unsafe-inline'\">\n";
  page += fmt::format("<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n",
                      esc(manifest.title), kCss);
  page += fmt::format("<header><h1>{}</h1>\n", esc(manifest.title));
  page += fmt::format("<p>{} of {} figures reproduced as the thesis describes them. Each section "
                      "shows the caption's parameters, the thesis' claim, the pictures of our "
                      "runs and the checks on their measured outcome (summary.json).</p>\n",
                      summary.figures_passed, manifest.figures.size());
  if (!summary.warnings.empty()) {
    page += "<ul class=\"problems\">\n";
    for (const std::string& w : summary.warnings) page += fmt::format("<li>{}</li>\n", esc(w));
    page += "</ul>\n";
  }
  page += "</header>\n<main>\n<table class=\"summary\"><thead><tr><th>figure</th><th>title"
          "</th><th>the thesis' claim</th><th>measured</th><th>result</th></tr></thead><tbody>\n";
  for (const std::string& row : summary_rows) page += row;
  page += "</tbody></table>\n";
  page += body;
  page += "</main>\n<footer>\n";
  page += fmt::format("<p>Manifest: <code>{}</code>. Runs: <code>{}</code>.{}</p>\n",
                      esc(manifest.file.string()), esc(runs_root.string()),
                      options.command.empty() ? ""
                                              : " Made by <code>" + esc(options.command) +
                                                    "</code>.");
  page += "<p>Every picture is drawn by gnuplot from the run's trajectory.csv and summary.json; "
          "re-draw one with <code>impnav plot RUN_DIR</code> or edit the gnuplot script next to "
          "it.</p>\n</footer>\n</body>\n</html>\n";

  writeFileAtomically(summary.index, page);
  return summary;
}

}  // namespace impnav
