// Pictures against time: the thesis' three panels of a run, and overlays of several runs.
#include "plot_parts.hpp"

namespace impnav::plot {

// The y range of a time panel: the data, and those limit lines near enough to be worth showing
// (within one data span of it); the others are named in the panel title as off-scale.
Range panelRange(const Range& data, const std::vector<double>& limits, double min_span,
                 std::vector<bool>& shown) {
  Range r = data;
  const double span = std::max(data.span(), min_span);
  shown.assign(limits.size(), false);
  for (std::size_t i = 0; i < limits.size(); ++i) {
    const double l = limits[i];
    if (!std::isfinite(l)) continue;
    if (data.empty() || (l >= data.lo - span && l <= data.hi + span)) {
      shown[i] = true;
      r.add(l);
    }
  }
  return r.padded(0.06, min_span);
}

// The limits (pairs min, max per joint) that panelRange left out, for the panel title:
// "q1 [-3.14, 3.14], q3 min -2.13" or "τ1 ±14".
std::string offScale(const std::vector<double>& limits, const std::vector<bool>& shown,
                     const std::string& symbol, bool symmetric) {
  std::vector<std::string> items;
  for (std::size_t j = 0; 2 * j + 1 < limits.size(); ++j) {
    const double lo = limits[2 * j], hi = limits[2 * j + 1];
    const bool lo_off = std::isfinite(lo) && !shown[2 * j];
    const bool hi_off = std::isfinite(hi) && !shown[2 * j + 1];
    const std::string name = fmt::format("{}{}", symbol, j + 1);
    if (lo_off && hi_off)
      items.push_back(symmetric ? fmt::format("{} ±{:.3g}", name, hi)
                                : fmt::format("{} [{:.3g}, {:.3g}]", name, lo, hi));
    else if (lo_off)
      items.push_back(fmt::format("{} min {:.3g}", name, lo));
    else if (hi_off)
      items.push_back(fmt::format("{} max {:.3g}", name, hi));
  }
  return fmt::format("{}", fmt::join(items, ", "));
}

// Dotted lines at the limits (pairs min, max per joint) that panelRange kept, in the joint's
// colour; a value several joints share is drawn once, in grey, naming them all.
void limitLines(std::vector<std::string>& parts, const std::vector<double>& limits,
                const std::vector<bool>& shown, const std::string& symbol) {
  std::vector<bool> done(limits.size(), false);
  std::vector<bool> titled(limits.size() / 2, false);
  for (std::size_t i = 0; i < limits.size(); ++i) {
    if (!shown[i] || done[i]) continue;
    std::vector<std::size_t> joints;
    for (std::size_t k = i; k < limits.size(); ++k)
      if (shown[k] && !done[k] && limits[k] == limits[i] && k % 2 == i % 2) {
        done[k] = true;
        joints.push_back(k / 2);
      }
    std::string title;
    if (joints.size() > 1 || !titled[joints[0]]) {
      std::vector<std::string> names;
      for (std::size_t j : joints) names.push_back(fmt::format("{}{}", symbol, j + 1));
      const bool any_new = std::any_of(joints.begin(), joints.end(),
                                       [&](std::size_t j) { return !titled[j]; });
      if (any_new) title = fmt::format("{} limits", fmt::join(names, ", "));
      for (std::size_t j : joints) titled[j] = true;
    }
    const std::string colour = joints.size() > 1 ? "#555555" : kColour[joints[0] % 6];
    parts.push_back(fmt::format("'+' using 1:({}) with lines dt 3 lw 1.5 lc rgb '{}' title {}",
                                num(limits[i]), colour, q(title)));
  }
}

void timeMargins(Script& s, double right) {
  s("  set lmargin at screen 0.09; set rmargin at screen {}", right);
  s("  set key at screen {}, graph 1.0 left top Left reverse spacing 1.1", right + 0.02);
  s("  set grid lc rgb '#e0e0e0'");
  s("  set xlabel 't [s]' offset 0,0.5");
}

// Shading of the steps in navigation mode, drawn first so that it lies behind the curves.
std::string navigationShade(const RunPlot& r, const Range& y, bool titled) {
  return fmt::format("{} skip 1 using {}:(strcol({}) eq 'navigation' ? {} : NaN):"
                     "(strcol({}) eq 'navigation' ? {} : NaN) with filledcurves "
                     "fc rgb '#fff0b3' fs solid 1.0 noborder title {}",
                     dataVar(r), colVar(r, "t"), colVar(r, "mode"), num(y.lo), colVar(r, "mode"),
                     num(y.hi), q(titled ? "navigation mode" : ""));
}

// Vertical lines at the time the target was reached and the time the run stopped; with
// `keyed`, legend entries that say what they are (drawn once, in panel (a)).
void eventMarks(Script& s, const RunPlot& r, bool keyed, std::vector<std::string>& parts) {
  if (!r.meta.error_reason.empty() && std::isfinite(r.meta.error_time)) {
    s("  set arrow 1 from {}, graph 0 to {}, graph 1 nohead lc rgb '#d62728' lw 1.5 dt 2 front",
      num(r.meta.error_time), num(r.meta.error_time));
    if (keyed)
      parts.push_back(fmt::format("keyentry with lines lc rgb '#d62728' lw 1.5 dt 2 title {}",
                                  q(fmt::format("stopped (t = {:.3g} s)", r.meta.error_time))));
  }
  if (r.meta.time_to_reach) {
    s("  set arrow 2 from {}, graph 0 to {}, graph 1 nohead lc rgb '#2ca02c' lw 1.2 dt 3 back",
      num(*r.meta.time_to_reach), num(*r.meta.time_to_reach));
    if (keyed)
      parts.push_back(fmt::format("keyentry with lines lc rgb '#2ca02c' lw 1.2 dt 3 title {}",
                                  q(fmt::format("reached (t = {:.3g} s)",
                                                *r.meta.time_to_reach))));
  }
}

// A panel of one curve per joint against time (columns <column>1..n) with dotted lines at the
// limits (pairs min, max per joint) that fit the scale; the others are named in the title.
struct JointPanel {
  const char* column;     // CSV column prefix: "q", "tau"
  const char* symbol;     // in the legend: "q", "τ"
  const char* title;      // "(b) joint angles"
  const char* ylabel;     // "angle [rad]"
  double min_span;        // smallest y span shown (panelRange) [rad or N m]
  bool symmetric_limits;  // ±l (torques) rather than [min, max]
};

void jointPanel(Script& s, const RunPlot& r, bool nav, const JointPanel& panel,
                const std::vector<double>& limits) {
  Range y;
  for (int j = 1; j <= r.scan.joints; ++j) {
    const Range a = r.range(fmt::format("{}{}", panel.column, j));
    y.add(a.lo), y.add(a.hi);
  }
  std::vector<bool> shown;
  const Range py = panelRange(y, limits, panel.min_span, shown);
  const std::string off = offScale(limits, shown, panel.symbol, panel.symmetric_limits);
  s("  set title {}", q(panel.title + (off.empty() ? std::string()
                                                  : " (limits off the scale: " + off + ")")));
  s("  set ylabel '{}'", panel.ylabel);
  s("  set yrange {}", py.gp());
  std::vector<std::string> parts;
  eventMarks(s, r, false, parts);
  if (nav) parts.push_back(navigationShade(r, py, false));
  for (int j = 1; j <= r.scan.joints; ++j)
    parts.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines lw 2 lc rgb '{}' "
                                "title '{}{}'",
                                dataVar(r), everyVar(r), colVar(r, "t"),
                                colVar(r, fmt::format("{}{}", panel.column, j)),
                                kColour[(j - 1) % 6], panel.symbol, j));
  limitLines(parts, limits, shown, panel.symbol);
  plotCommand(s, parts);
  s("  unset arrow; unset label");
}

// Panel (d) of a pose run (a target with an orientation, docs/poses.md): the position error
// |x_d − x| on the left axis and the rotation error (column rot_error) on the right one.
void poseErrorPanel(Script& s, const RunPlot& r) {
  const int dims = r.scan.task_dims;
  std::string dist;
  for (int d = 0; d < dims; ++d)
    dist += fmt::format("{}(column({}) - column({}))**2", d ? " + " : "", colVar(r, kAxis[d]),
                        colVar(r, std::string("target_") + kAxis[d]));
  Range rot = r.range("rot_error");
  rot.add(0.0);
  s("  set title '(d) position error and rotation error'");
  s("  set ylabel 'position error [m]'");
  s("  set yrange [0:*]");
  s("  set y2label 'rotation error [rad]'");
  s("  set y2range {}", Range{0.0, rot.padded(0.06, 0.01).hi}.gp());
  s("  set ytics nomirror; set y2tics");
  std::vector<std::string> parts;
  eventMarks(s, r, false, parts);
  parts.push_back(fmt::format("{} skip 1 every {} using {}:(sqrt({})) with lines lw 2 "
                              "lc rgb '{}' title 'position error'",
                              dataVar(r), everyVar(r), colVar(r, "t"), dist, kColour[0]));
  parts.push_back(fmt::format("{} skip 1 every {} using {}:{} axes x1y2 with lines lw 2 "
                              "lc rgb '#d62728' title 'rotation error (right axis)'",
                              dataVar(r), everyVar(r), colVar(r, "t"), colVar(r, "rot_error")));
  plotCommand(s, parts);
  s("  unset arrow; unset label; unset y2tics; unset y2label; set ytics mirror");
}

// The thesis' three panels of one run, and a fourth of the pose error when the run has one.
void timePicture(Script& s, const RunPlot& r, const std::string& file_stem,
                 const std::string& title) {
  const int dims = r.scan.task_dims, n = r.scan.joints;
  Range t{r.t0(), r.t1()};
  t.add(r.meta.error_time);  // the stop line lies after the last row written
  t = t.padded(0.0, 1e-3);
  const bool nav = r.scan.modes.count("navigation") > 0 && r.col("mode") > 0;
  const bool pose = r.col("rot_error") > 0;
  s.raw(pictureLoop(file_stem, 1200, pose ? 1550 : 1200));
  s("  set multiplot layout {},1 title {} font ',14'", pose ? 4 : 3, q(title));
  timeMargins(s, 0.72);
  s("  set xrange {}", t.gp());

  // (a) tool position and target
  {
    Range y;
    for (int d = 0; d < dims; ++d) {
      const Range a = r.range(kAxis[d]), b = r.range(std::string("target_") + kAxis[d]);
      y.add(a.lo), y.add(a.hi), y.add(b.lo), y.add(b.hi);
    }
    std::vector<bool> unused;
    const Range py = panelRange(y, {}, 0.01, unused);
    s("  set title '(a) tool position'");
    s("  set ylabel 'position [m]'");
    s("  set yrange {}", py.gp());
    std::vector<std::string> parts, events;
    eventMarks(s, r, true, events);
    if (nav) parts.push_back(navigationShade(r, py, true));
    for (int d = 0; d < dims; ++d)
      parts.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines lw 2 lc rgb '{}' "
                                  "title '{}'",
                                  dataVar(r), everyVar(r), colVar(r, "t"), colVar(r, kAxis[d]),
                                  kColour[d], kAxis[d]));
    for (int d = 0; d < dims; ++d)
      parts.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines dt 2 lw 1.3 "
                                  "lc rgb '{}' title 'target {}'",
                                  dataVar(r), everyVar(r), colVar(r, "t"),
                                  colVar(r, std::string("target_") + kAxis[d]), kColour[d],
                                  kAxis[d]));
    parts.insert(parts.end(), events.begin(), events.end());
    plotCommand(s, parts);
    s("  unset arrow; unset label");
  }
  // (b) joint angles and (c) actuator torques, each with its limits
  std::vector<double> q_limits, tau_limits;
  for (int j = 1; j <= n; ++j) {
    const bool has_q = static_cast<int>(r.meta.joint_limits.size()) >= j;
    q_limits.push_back(has_q ? r.meta.joint_limits[j - 1][0] : kNaN);
    q_limits.push_back(has_q ? r.meta.joint_limits[j - 1][1] : kNaN);
    const double l =
        static_cast<int>(r.meta.torque_limits.size()) >= j ? r.meta.torque_limits[j - 1] : kInf;
    tau_limits.push_back(-l), tau_limits.push_back(l);
  }
  jointPanel(s, r, nav, {"q", "q", "(b) joint angles", "angle [rad]", 0.2, false}, q_limits);
  jointPanel(s, r, nav, {"tau", "τ", "(c) actuator torques", "torque [N m]", 0.1, true},
             tau_limits);
  if (pose) poseErrorPanel(s, r);
  s("  unset multiplot");
  s("  unset output");
  s("}}");
  s("");
}

// Overlays against time: one panel per tool coordinate, or per joint torque, every run in it.
void overlayTimePicture(Script& s, const std::vector<RunPlot>& runs, bool torques,
                        const std::string& file_stem, const std::string& title) {
  const int rows = torques ? runs[0].scan.joints : runs[0].scan.task_dims;
  Range t;
  for (const RunPlot& r : runs) t.add(r.t0()), t.add(r.t1());
  t = t.padded(0.0, 1e-3);
  s.raw(pictureLoop(file_stem, 1200, std::max(700, 340 * rows + 90)));
  s("  set multiplot layout {},1 title {} font ',14'", rows, q(title));
  timeMargins(s, 0.66);
  s("  set xrange {}", t.gp());
  for (int k = 0; k < rows; ++k) {
    const std::string col = torques ? fmt::format("tau{}", k + 1) : std::string(kAxis[k]);
    Range y;
    std::vector<double> limits;
    for (const RunPlot& r : runs) {
      y.add(r.range(col).lo), y.add(r.range(col).hi);
      if (!torques) {
        const Range tr = r.range(std::string("target_") + kAxis[k]);
        y.add(tr.lo), y.add(tr.hi);
      } else if (static_cast<int>(r.meta.torque_limits.size()) > k) {
        limits.push_back(-r.meta.torque_limits[k]), limits.push_back(r.meta.torque_limits[k]);
      } else {
        limits.push_back(kNaN), limits.push_back(kNaN);
      }
    }
    std::vector<bool> shown;
    const Range py = panelRange(y, limits, torques ? 0.1 : 0.01, shown);
    s("  set title {}", q(torques ? fmt::format("τ{} (joint {} torque)", k + 1, k + 1)
                                  : fmt::format("{}(t) (tool position)", kAxis[k])));
    s("  set ylabel {}", q(torques ? fmt::format("τ{} [N m]", k + 1)
                                   : fmt::format("{} [m]", kAxis[k])));
    s("  set yrange {}", py.gp());
    std::vector<std::string> parts, targets;
    std::vector<double> drawn;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      const RunPlot& r = runs[i];
      const char* colour = kRunColour[i % 8];
      parts.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines lw 2 lc rgb '{}' "
                                  "title {}",
                                  dataVar(r), everyVar(r), colVar(r, "t"), colVar(r, col), colour,
                                  q(r.label)));
      if (!torques && (i == 0 || r.targetMoves()))
        targets.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines dt 2 lw 1.2 "
                                    "lc rgb '{}' title {}",
                                    dataVar(r), everyVar(r), colVar(r, "t"),
                                    colVar(r, std::string("target_") + kAxis[k]),
                                    r.targetMoves() ? colour : "#555555",
                                    q(r.targetMoves() ? r.label + ": target" : "target")));
    }
    parts.insert(parts.end(), targets.begin(), targets.end());
    for (std::size_t i = 0; i < limits.size(); ++i) {
      if (!shown[i] || std::find(drawn.begin(), drawn.end(), limits[i]) != drawn.end()) continue;
      drawn.push_back(limits[i]);
      parts.push_back(fmt::format("'+' using 1:({}) with lines dt 3 lw 1.5 lc rgb '#555555' "
                                  "title {}",
                                  num(limits[i]), q(drawn.size() == 1 ? "torque limit" : "")));
    }
    plotCommand(s, parts);
  }
  s("  unset multiplot");
  s("  unset output");
  s("}}");
  s("");
}

}  // namespace impnav::plot
