// Pictures of runs: generated gnuplot scripts that read trajectory.csv directly.
#include "impnav/report/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "impnav/io/summary_reader.hpp"
#include "impnav/report/trajectory.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxPointsPerCurve = 20000;  // longer runs are drawn every k-th row
constexpr std::size_t kSensedMarks = 60;           // about this many triangles per picture

const char* const kAxis[] = {"x", "y", "z"};
// One colour per coordinate / joint (x, q1, tau1 blue; y, q2, tau2 orange; z, q3, tau3 green).
const char* const kColour[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
// One colour per run of an overlay.
const char* const kRunColour[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                  "#8c564b", "#17becf", "#7f7f7f"};
const char* const kObstacleFill = "#9e9e9e";

// ---------------------------------------------------------------------------------------------
// What the pictures need from summary.json (docs/outputs.md); every field is optional so that a
// contract-only or partial summary still gives pictures.

struct ObstacleShape {
  std::array<double, 3> center{0.0, 0.0, 0.0};
  double radius = 0.0;
  bool operator==(const ObstacleShape& o) const {
    return center == o.center && radius == o.radius;
  }
};

struct RunMeta {
  fs::path dir;
  std::string name;                               // summary "scenario", else the folder name
  bool has_summary = false;
  std::vector<ObstacleShape> obstacles;
  std::vector<std::array<double, 2>> joint_limits;  // [rad]
  std::vector<double> torque_limits;                // [N m], inf for an unlimited joint
  double sense_range = kInf;                        // controller.repulsion.range [m]
  std::optional<bool> reached;
  std::optional<double> time_to_reach;
  std::optional<double> final_error;
  std::optional<std::vector<double>> start;
  std::string error_reason;                         // summary "error" (status 3)
  double error_time = kNaN;
};

double number(const json& v, const std::string& where, const std::string& field) {
  if (!v.is_number())
    throw Error(fmt::format("{}: field '{}': expected a number, got {}", where, field,
                            v.dump().substr(0, 60)));
  const double d = v.get<double>();
  if (!std::isfinite(d))
    throw Error(fmt::format("{}: field '{}': not a finite number", where, field));
  return d;
}

std::vector<double> numbers(const json& v, const std::string& where, const std::string& field,
                            bool null_is_inf = false) {
  if (!v.is_array())
    throw Error(fmt::format("{}: field '{}': expected an array of numbers, got {}", where, field,
                            v.dump().substr(0, 60)));
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (null_is_inf && v[i].is_null()) {
      out.push_back(kInf);
      continue;
    }
    out.push_back(number(v[i], where, fmt::format("{}[{}]", field, i)));
  }
  return out;
}

RunMeta readMeta(const fs::path& run_dir) {
  RunMeta m;
  m.dir = run_dir;
  m.name = run_dir.filename().string();
  if (m.name.empty() || m.name == ".") m.name = fs::absolute(run_dir).lexically_normal()
                                                    .parent_path().filename().string();
  const std::string where = (run_dir / "summary.json").string();
  const std::optional<json> summary = readSummary(run_dir);
  if (!summary) return m;  // pictures from the CSV alone
  const json& s = *summary;
  m.has_summary = true;
  if (auto it = s.find("scenario"); it != s.end() && it->is_string()) m.name = it->get<std::string>();
  if (auto it = s.find("obstacles"); it != s.end() && !it->is_null()) {
    if (!it->is_array())
      throw Error(fmt::format("{}: field 'obstacles': expected an array", where));
    for (std::size_t i = 0; i < it->size(); ++i) {
      const json& o = (*it)[i];
      const std::string f = fmt::format("obstacles[{}]", i);
      if (!o.is_object() || !o.contains("center") || !o.contains("radius"))
        throw Error(fmt::format("{}: field '{}': expected {{\"center\": [...], \"radius\": r}}",
                                where, f));
      const std::vector<double> c = numbers(o["center"], where, f + ".center");
      if (c.size() < 2 || c.size() > 3)
        throw Error(fmt::format("{}: field '{}.center': expected 2 or 3 coordinates", where, f));
      ObstacleShape shape;
      for (std::size_t d = 0; d < c.size(); ++d) shape.center[d] = c[d];
      shape.radius = number(o["radius"], where, f + ".radius");
      m.obstacles.push_back(shape);
    }
  }
  if (auto it = s.find("joint_limits"); it != s.end() && !it->is_null()) {
    if (!it->is_array()) throw Error(fmt::format("{}: field 'joint_limits': expected an array", where));
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::vector<double> l = numbers((*it)[i], where, fmt::format("joint_limits[{}]", i));
      if (l.size() != 2)
        throw Error(fmt::format("{}: field 'joint_limits[{}]': expected [min, max]", where, i));
      m.joint_limits.push_back({l[0], l[1]});
    }
  }
  if (auto it = s.find("torque_limits"); it != s.end() && !it->is_null())
    m.torque_limits = numbers(*it, where, "torque_limits", true);
  if (auto c = s.find("controller"); c != s.end() && c->is_object()) {
    if (auto r = c->find("repulsion"); r != c->end() && r->is_object()) {
      if (auto range = r->find("range"); range != r->end() && !range->is_null())
        m.sense_range = number(*range, where, "controller.repulsion.range");
    }
  }
  if (auto it = s.find("reached"); it != s.end() && it->is_boolean()) m.reached = it->get<bool>();
  if (auto it = s.find("time_to_reach"); it != s.end() && !it->is_null())
    m.time_to_reach = number(*it, where, "time_to_reach");
  if (auto it = s.find("final_error"); it != s.end() && !it->is_null())
    m.final_error = number(*it, where, "final_error");
  if (auto it = s.find("start"); it != s.end() && !it->is_null())
    m.start = numbers(*it, where, "start");
  if (auto it = s.find("error"); it != s.end() && !it->is_null()) {
    if (it->is_object()) {
      if (auto r = it->find("reason"); r != it->end() && r->is_string())
        m.error_reason = r->get<std::string>();
      if (auto t = it->find("time"); t != it->end() && t->is_number())
        m.error_time = t->get<double>();
    } else if (it->is_string()) {
      m.error_reason = it->get<std::string>();
    }
    if (m.error_reason.empty()) m.error_reason = "error";
  }
  return m;
}

// ---------------------------------------------------------------------------------------------
// Script text.

// A gnuplot double-quoted string: backslash escapes, so any text is safe inside it.
std::string q(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '"': out += "\\\""; break;
      case '\n': out += "\\n"; break;
      case '\r': break;
      case '\t': out += ' '; break;
      default: out += c;
    }
  }
  return out + "\"";
}

// A number as gnuplot reads it.
std::string num(double v) {
  if (!std::isfinite(v)) return "NaN";
  return fmt::format("{}", v);
}

std::string mm(double metres) { return fmt::format("{:.3g} mm", metres * 1e3); }

struct Range {
  double lo = kInf, hi = -kInf;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
  double span() const { return empty() ? 0.0 : hi - lo; }
  // Widened by `frac` of its span on each side, and to at least `min_span`.
  Range padded(double frac, double min_span) const {
    Range r = empty() ? Range{0.0, 0.0} : *this;
    const double s = std::max(r.hi - r.lo, min_span);
    const double mid = 0.5 * (r.lo + r.hi);
    if (r.hi - r.lo < min_span) {
      r.lo = mid - 0.5 * s;
      r.hi = mid + 0.5 * s;
    }
    r.lo -= frac * s;
    r.hi += frac * s;
    return r;
  }
  std::string gp() const { return fmt::format("[{}:{}]", num(lo), num(hi)); }
};

std::string csvName(const fs::path& file, const fs::path& from_dir) {
  std::error_code ec;
  fs::path rel = fs::relative(file, from_dir, ec);
  if (ec || rel.empty()) rel = fs::absolute(file);
  return rel.generic_string();
}

// Everything about one run a script needs: its data, its columns and its layout numbers.
struct RunPlot {
  RunMeta meta;
  TrajectoryScan scan;
  std::string data;   // the CSV as the script names it
  std::string var;    // the prefix of its gnuplot variables ("" for a single run, "r1_" ...)
  std::string label;  // legend name
  std::size_t every = 1;
  std::size_t sensed_every = 1;

  int col(const std::string& name) const { return scan.column(name) + 1; }  // 1-based, 0 = none
  bool hasSensed() const {
    for (int d = 0; d < scan.task_dims; ++d)
      if (col(fmt::format("sensed_{}", kAxis[d])) == 0) return false;
    return true;
  }
  bool targetMoves() const {
    for (int d = 0; d < scan.task_dims; ++d) {
      const int c = scan.column(fmt::format("target_{}", kAxis[d]));
      if (scan.max[c] - scan.min[c] > 1e-9) return true;
    }
    return false;
  }
  double first(const std::string& name) const { return scan.first[scan.column(name)]; }
  double last(const std::string& name) const { return scan.last[scan.column(name)]; }
  Range range(const std::string& name) const {
    Range r;
    const int c = scan.column(name);
    if (c >= 0) {
      r.add(scan.min[c]);
      r.add(scan.max[c]);
    }
    return r;
  }
  double t0() const { return first("t"); }
  double t1() const { return last("t"); }
  std::vector<double> startPoint() const {
    std::vector<double> p;
    for (int d = 0; d < scan.task_dims; ++d) p.push_back(first(kAxis[d]));
    if (meta.start && static_cast<int>(meta.start->size()) == scan.task_dims) p = *meta.start;
    return p;
  }
};

RunPlot loadRun(const fs::path& dir, const fs::path& script_dir, const std::string& var,
                const std::string& label) {
  RunPlot r;
  r.meta = readMeta(dir);
  r.scan = scanTrajectory(dir / "trajectory.csv", r.meta.sense_range);
  r.data = csvName(dir / "trajectory.csv", script_dir);
  r.var = var;
  r.label = label.empty() ? r.meta.name : label;
  r.every = std::max<std::size_t>(1, (r.scan.rows + kMaxPointsPerCurve - 1) / kMaxPointsPerCurve);
  r.sensed_every = std::max<std::size_t>(1, r.scan.sensed_in_range / kSensedMarks);
  return r;
}

// `text` broken at spaces into lines of at most `width` characters, at most `lines` of them.
std::string wrap(const std::string& text, std::size_t width, std::size_t lines) {
  std::vector<std::string> out(1);
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find(' ', pos);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(pos, end - pos);
    if (!out.back().empty() && out.back().size() + 1 + word.size() > width) {
      if (out.size() == lines) {
        out.back() += " ...";
        break;
      }
      out.emplace_back();
    }
    if (!out.back().empty()) out.back() += ' ';
    out.back() += word;
    pos = end + 1;
  }
  return fmt::format("{}", fmt::join(out, "\n"));
}

// A short account of how the run ended, for titles (a long error reason is wrapped).
std::string outcome(const RunPlot& r) {
  if (!r.meta.error_reason.empty()) {
    const std::string s =
        std::isfinite(r.meta.error_time)
            ? fmt::format("STOPPED at t = {:.3g} s: {}", r.meta.error_time, r.meta.error_reason)
            : fmt::format("STOPPED: {}", r.meta.error_reason);
    return wrap(s, 64, 3);
  }
  if (r.meta.reached.has_value()) {
    if (*r.meta.reached && r.meta.time_to_reach)
      return fmt::format("reached the target at t = {:.3g} s", *r.meta.time_to_reach);
    if (*r.meta.reached) return "reached the target";
    return r.meta.final_error
               ? fmt::format("did not reach the target (final error {})", mm(*r.meta.final_error))
               : "did not reach the target";
  }
  return r.meta.has_summary ? "" : "no summary.json: drawn from trajectory.csv alone";
}

class Script {
 public:
  template <typename... Args>
  void operator()(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(text_), f, std::forward<Args>(args)...);
    text_ += '\n';
  }
  void raw(const std::string& s) { text_ += s; }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

void preamble(Script& s, const std::string& what, const std::string& formats) {
  s("# {}", what);
  s("# Generated by impnav (docs/report.md). Edit freely and re-run in this folder:");
  s("#   gnuplot {}", "<this file>");
  s("set encoding utf8");
  s("set datafile separator ','");
  s("formats = {}   # which pictures to write: 'png', 'svg' or both", q(formats));
  s("font = 'DejaVu Sans,13'");
  s("term(f, w, h) = (f eq 'png') ? \\");
  s("  sprintf(\"set terminal pngcairo size %d,%d font '%s' noenhanced linewidth 1.3\", w, h, "
    "font) : \\");
  s("  sprintf(\"set terminal svg size %d,%d dynamic font '%s' noenhanced linewidth 1.3\", w, h, "
    "font)");
  s("");
}

// Columns of one run as gnuplot variables (1-based), and its stride.
void columns(Script& s, const RunPlot& r) {
  s("# {}: {} rows from {}", r.label, r.scan.rows, r.data);
  s("{}data = {}", r.var, q(r.data));
  s("{}stride = {}   # draw every k-th row (k > 1 keeps very long runs quick)", r.var, r.every);
  std::string line;
  for (std::size_t i = 0; i < r.scan.columns.size(); ++i) {
    const std::string& c = r.scan.columns[i];
    if (c.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos) continue;
    line += fmt::format("{}c_{} = {}; ", r.var, c, i + 1);
    if (line.size() > 80) {
      s("{}", line);
      line.clear();
    }
  }
  if (!line.empty()) s("{}", line);
}

std::string colVar(const RunPlot& r, const std::string& name) { return r.var + "c_" + name; }
std::string dataVar(const RunPlot& r) { return r.var + "data"; }
std::string everyVar(const RunPlot& r) { return r.var + "stride"; }

// `using` expression: the distance from the tool point to the sensed point is within R.
std::string sensedNear(const RunPlot& r) {
  std::string d;
  for (int k = 0; k < r.scan.task_dims; ++k) {
    if (k) d += " + ";
    d += fmt::format("(column({}) - column({}))**2", colVar(r, kAxis[k]),
                     colVar(r, std::string("sensed_") + kAxis[k]));
  }
  return fmt::format("(valid({}) && sqrt({}) <= {}R)", colVar(r, "sensed_x"), d, r.var);
}

std::string pictureLoop(const std::string& file_stem, int w, int h) {
  // `reset` also resets the data-file separator: set it again in every picture.
  return fmt::format("do for [f in formats] {{\n  reset\n  set datafile separator ','\n"
                     "  eval term(f, {}, {})\n  set output {}.'.'.f\n",
                     w, h, q(file_stem));
}

// One gnuplot `plot` (or `splot`) command of the given parts, one per line.
void plotCommand(Script& s, const std::vector<std::string>& parts, const char* command = "plot") {
  s("  {} \\", command);
  for (std::size_t i = 0; i < parts.size(); ++i)
    s("    {}{}", parts[i], i + 1 < parts.size() ? ", \\" : "");
}

// The start / target / end marks of a run, as datablocks $<var>marks index 0, 1, 2.
void marks(Script& s, const RunPlot& r) {
  const int dims = r.scan.task_dims;
  auto row = [&](auto value) {
    std::vector<std::string> v;
    for (int d = 0; d < dims; ++d) v.push_back(num(value(d)));
    return fmt::format("{}", fmt::join(v, ","));
  };
  const std::vector<double> start = r.startPoint();
  s("${}marks << EOD", r.var);
  s("{}\n\n", row([&](int d) { return start[d]; }));
  s("{}\n\n", row([&](int d) { return r.first(std::string("target_") + kAxis[d]); }));
  s("{}", row([&](int d) { return r.last(kAxis[d]); }));
  s("EOD");
}

// The tool path and the target, start, end and obstacles of several runs in the plane of task
// coordinates (a, b). One run: coloured by role; several: coloured by run.
void planePicture(Script& s, const std::vector<RunPlot>& runs, int a, int b,
                  const std::string& file_stem, const std::string& title) {
  const bool overlay = runs.size() > 1;
  const std::string A = kAxis[a], B = kAxis[b];
  // Ranges: the paths, targets and obstacles, then equal units on both axes.
  Range ra, rb;
  std::vector<ObstacleShape> obstacles;
  for (const RunPlot& r : runs) {
    ra.add(r.range(A).lo), ra.add(r.range(A).hi), rb.add(r.range(B).lo), rb.add(r.range(B).hi);
    // The target's path (sensed points lie on the obstacles, which are added below).
    const Range ta = r.range("target_" + A), tb = r.range("target_" + B);
    ra.add(ta.lo), ra.add(ta.hi), rb.add(tb.lo), rb.add(tb.hi);
    const std::vector<double> st = r.startPoint();
    ra.add(st[a]), rb.add(st[b]);
    for (const ObstacleShape& o : r.meta.obstacles)
      if (std::find(obstacles.begin(), obstacles.end(), o) == obstacles.end())
        obstacles.push_back(o);
  }
  for (const ObstacleShape& o : obstacles) {
    ra.add(o.center[a] - o.radius), ra.add(o.center[a] + o.radius);
    rb.add(o.center[b] - o.radius), rb.add(o.center[b] + o.radius);
  }
  // Equal units on both axes, a margin of 8 % of the larger span, and an aspect kept between
  // 1:2 and 2:1 (a nearly straight path must not become a sliver).
  const double span = std::max({ra.span(), rb.span(), 0.02});
  Range pa = ra.padded(0.0, std::max(0.02, span / 2.0));
  Range pb = rb.padded(0.0, std::max(0.02, span / 2.0));
  pa.lo -= 0.08 * span, pa.hi += 0.08 * span, pb.lo -= 0.08 * span, pb.hi += 0.08 * span;
  // The canvas follows the aspect: a plot area of about 640 px on its longer side, the key to
  // the right of it.
  const double aspect = pb.span() / pa.span();
  const int plot_w = static_cast<int>(aspect >= 1.0 ? 620.0 / aspect : 680.0);
  const int plot_h = static_cast<int>(aspect >= 1.0 ? 620.0 : 680.0 * aspect);
  const int key_w = 460, left = 100, top = 100, bottom = 80;
  const int canvas_w = left + plot_w + 30 + key_w, canvas_h = top + plot_h + bottom;

  s.raw(pictureLoop(file_stem, canvas_w, canvas_h));
  s("  set title {}", q(title));
  s("  set xlabel '{} [m]'; set ylabel '{} [m]'", A, B);
  s("  set size ratio -1");
  s("  set lmargin at screen {:.4f}; set rmargin at screen {:.4f}", double(left) / canvas_w,
    double(left + plot_w) / canvas_w);
  s("  set bmargin at screen {:.4f}; set tmargin at screen {:.4f}", double(bottom) / canvas_h,
    double(bottom + plot_h) / canvas_h);
  s("  set xrange {}; set yrange {}", pa.gp(), pb.gp());
  s("  set grid lc rgb '#e0e0e0'");
  s("  set key at screen {:.4f}, screen {:.4f} left top Left reverse spacing 1.2",
    double(left + plot_w + 30) / canvas_w, double(bottom + plot_h) / canvas_h);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleShape& o = obstacles[i];
    s("  set object {} circle at {},{} size first {} fc rgb '{}' fs transparent solid 0.35 "
      "border lc rgb '#555555' behind",
      i + 1, num(o.center[a]), num(o.center[b]), num(o.radius), kObstacleFill);
    s("  set label {} {} at {},{} center front textcolor rgb '#333333'", i + 1,
      q(obstacles.size() > 1 ? fmt::format("O{}", i + 1) : "O"), num(o.center[a]),
      num(o.center[b]));
  }
  std::vector<std::string> parts;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunPlot& r = runs[k];
    const std::string colour = overlay ? kRunColour[k % 8] : kColour[0];
    const std::string who = overlay ? r.label + ": " : "";
    parts.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines lw 2 lc rgb '{}' "
                                "title {}",
                                dataVar(r), everyVar(r), colVar(r, A), colVar(r, B), colour,
                                q(overlay ? r.label : "tool path")));
    if (r.targetMoves())
      parts.push_back(fmt::format("{} skip 1 every {} using {}:{} with lines dt 2 lw 1.5 "
                                  "lc rgb '{}' title {}",
                                  dataVar(r), everyVar(r), colVar(r, "target_" + A),
                                  colVar(r, "target_" + B), overlay ? colour : "#d62728",
                                  q(who + "target path")));
    if (!overlay && r.hasSensed() && r.scan.sensed_in_range > 0)
      parts.push_back(fmt::format(
          "{} skip 1 every {}sensed_every using ({} ? column({}) : NaN):{} with points pt 9 "
          "ps 0.7 lc rgb '#404040' title {}",
          dataVar(r), r.var, sensedNear(r), colVar(r, "sensed_" + A), colVar(r, "sensed_" + B),
          q(std::isfinite(r.meta.sense_range)
                ? fmt::format("sensed closest points (within R = {} m)", num(r.meta.sense_range))
                : std::string("sensed closest points"))));
    const std::string mcol = overlay ? colour : "#2ca02c";
    parts.push_back(fmt::format("${}marks index 0 using {}:{} with points pt 7 ps 1.6 "
                                "lc rgb '{}' title {}",
                                r.var, a + 1, b + 1, mcol, q(overlay ? "" : "start (I)")));
    parts.push_back(fmt::format("${}marks index 1 using {}:{} with points pt 3 ps 2.2 lw 2 "
                                "lc rgb '{}' title {}",
                                r.var, a + 1, b + 1, overlay ? colour : "#d62728",
                                q(overlay ? "" : (r.targetMoves() ? "target at t = 0 (D)"
                                                                  : "target (D)"))));
    parts.push_back(fmt::format("${}marks index 2 using {}:{} with points pt 6 ps 1.6 lw 1.5 "
                                "lc rgb '{}' title {}",
                                r.var, a + 1, b + 1, overlay ? colour : "#000000",
                                q(overlay ? "" : fmt::format("end (t = {:.3g} s)", r.t1()))));
  }
  if (overlay) {
    parts.push_back("keyentry with points pt 7 ps 1.4 lc rgb '#555555' title 'start'");
    parts.push_back("keyentry with points pt 3 ps 2 lw 2 lc rgb '#555555' title 'target'");
    parts.push_back("keyentry with points pt 6 ps 1.4 lw 1.5 lc rgb '#555555' title 'end'");
  }
  if (!obstacles.empty())
    parts.push_back(fmt::format("keyentry with boxes fc rgb '{}' fs transparent solid 0.35 "
                                "border lc rgb '#555555' title 'obstacle'",
                                kObstacleFill));
  plotCommand(s, parts);
  s("  unset output");
  s("}}");
  s("");
}

// A round tic step (1, 2 or 5 × 10^k) giving about `count` tics over `span`.
double niceStep(double span, double count) {
  const double raw = span / std::max(count, 1.0);
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * p;
}

// The 3-D view: path, its shadow on the floor, obstacles as wire spheres, sensed points, marks.
void spacePicture(Script& s, const std::vector<RunPlot>& runs, const std::string& file_stem,
                  const std::string& title) {
  const bool overlay = runs.size() > 1;
  Range r3[3];
  std::vector<ObstacleShape> obstacles;
  for (const RunPlot& r : runs) {
    for (int d = 0; d < 3; ++d) {
      for (const std::string& c : {std::string(kAxis[d]), std::string("target_") + kAxis[d]}) {
        r3[d].add(r.range(c).lo), r3[d].add(r.range(c).hi);
      }
      r3[d].add(r.startPoint()[d]);
    }
    for (const ObstacleShape& o : r.meta.obstacles)
      if (std::find(obstacles.begin(), obstacles.end(), o) == obstacles.end())
        obstacles.push_back(o);
  }
  for (const ObstacleShape& o : obstacles)
    for (int d = 0; d < 3; ++d) r3[d].add(o.center[d] - o.radius), r3[d].add(o.center[d] + o.radius);
  Range p3[3];
  for (int d = 0; d < 3; ++d) p3[d] = r3[d].padded(0.06, 0.04);

  s.raw(pictureLoop(file_stem, 1300, 860));
  s("  set title {}", q(title));
  s("  set xlabel 'x [m]'; set ylabel 'y [m]'; set zlabel 'z [m]' rotate parallel");
  s("  set xrange {}; set yrange {}; set zrange {}", p3[0].gp(), p3[1].gp(), p3[2].gp());
  s("  set view 62, 28, 1.4, 1.0; set view equal xyz; set xyplane at {}", num(p3[2].lo));
  s("  set border 4095 lc rgb '#aaaaaa'; set tics textcolor rgb '#000000'");
  s("  set grid x y z vertical lc rgb '#e8e8e8'");
  // About 6 tics on the longest axis and proportionally fewer on the others, so that the labels
  // of a short axis (equal units on all three) do not run into each other.
  const double longest = std::max({p3[0].span(), p3[1].span(), p3[2].span()});
  for (int d = 0; d < 3; ++d)
    s("  set {}tics {}", kAxis[d], num(niceStep(p3[d].span(), std::max(
                                        2.0, 6.0 * p3[d].span() / longest))));
  s("  set xtics offset 0,-0.5; set ytics offset 0.5,-0.5");
  s("  set xlabel offset 0,-1; set ylabel offset 2,-1");
  // The view takes the left 72 % of the canvas, the key the rest.
  s("  set origin 0.0, 0.02; set size 0.68, 1");
  s("  set key at screen 0.66, screen 0.88 left top Left reverse spacing 1.2");
  s("  set parametric; set urange [0:2*pi]; set vrange [-pi/2:pi/2]; set isosamples 19,11");
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const ObstacleShape& o = obstacles[i];
    parts.push_back(fmt::format(
        "{} + {}*cos(u)*cos(v), {} + {}*sin(u)*cos(v), {} + {}*sin(v) with lines lw 0.6 "
        "lc rgb '#8a8a8a' title {}",
        num(o.center[0]), num(o.radius), num(o.center[1]), num(o.radius), num(o.center[2]),
        num(o.radius), q(i == 0 ? "obstacle" : "")));
  }
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const RunPlot& r = runs[k];
    const std::string colour = overlay ? kRunColour[k % 8] : kColour[0];
    const std::string d = dataVar(r), e = everyVar(r);
    parts.push_back(fmt::format("{} skip 1 every {} using {}:{}:{} with lines lw 2.2 lc rgb '{}' "
                                "title {}",
                                d, e, colVar(r, "x"), colVar(r, "y"), colVar(r, "z"), colour,
                                q(overlay ? r.label : "tool path")));
    parts.push_back(fmt::format("{} skip 1 every {} using {}:{}:({}) with lines lw 1 {}"
                                "lc rgb '{}' title {}",
                                d, e, colVar(r, "x"), colVar(r, "y"), num(p3[2].lo),
                                overlay ? "dt 3 " : "", overlay ? colour : "#a6c8e6",
                                q(overlay ? "" : "projection on the floor")));
    if (r.targetMoves())
      parts.push_back(fmt::format("{} skip 1 every {} using {}:{}:{} with lines dt 2 lw 1.5 "
                                  "lc rgb '{}' title {}",
                                  d, e, colVar(r, "target_x"), colVar(r, "target_y"),
                                  colVar(r, "target_z"), overlay ? colour : "#d62728",
                                  q(overlay ? r.label + ": target path" : "target path")));
    if (!overlay && r.hasSensed() && r.scan.sensed_in_range > 0)
      parts.push_back(fmt::format(
          "{} skip 1 every {}sensed_every using ({} ? column({}) : NaN):{}:{} with points pt 9 "
          "ps 0.7 lc rgb '#404040' title {}",
          d, r.var, sensedNear(r), colVar(r, "sensed_x"), colVar(r, "sensed_y"),
          colVar(r, "sensed_z"),
          q(std::isfinite(r.meta.sense_range)
                ? fmt::format("sensed closest points (within R = {} m)", num(r.meta.sense_range))
                : std::string("sensed closest points"))));
    parts.push_back(fmt::format("${}marks index 0 using 1:2:3 with points pt 7 ps 1.6 lc rgb '{}' "
                                "title {}",
                                r.var, overlay ? colour : "#2ca02c", q(overlay ? "" : "start (I)")));
    parts.push_back(fmt::format("${}marks index 1 using 1:2:3 with points pt 3 ps 2.2 lw 2 "
                                "lc rgb '{}' title {}",
                                r.var, overlay ? colour : "#d62728",
                                q(overlay ? "" : (r.targetMoves() ? "target at t = 0 (D)"
                                                                  : "target (D)"))));
    parts.push_back(fmt::format("${}marks index 2 using 1:2:3 with points pt 6 ps 1.6 lw 1.5 "
                                "lc rgb '{}' title {}",
                                r.var, overlay ? colour : "#000000",
                                q(overlay ? "" : fmt::format("end (t = {:.3g} s)", r.t1()))));
  }
  if (overlay) {
    parts.push_back("keyentry with lines lw 1 dt 3 lc rgb '#555555' title 'projections on the "
                    "floor'");
    parts.push_back("keyentry with points pt 7 ps 1.4 lc rgb '#555555' title 'start'");
    parts.push_back("keyentry with points pt 3 ps 2 lw 2 lc rgb '#555555' title 'target'");
    parts.push_back("keyentry with points pt 6 ps 1.4 lw 1.5 lc rgb '#555555' title 'end'");
  }
  plotCommand(s, parts, "splot");
  s("  unset output");
  s("}}");
  s("");
}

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

// The thesis' three panels of one run.
void timePicture(Script& s, const RunPlot& r, const std::string& file_stem,
                 const std::string& title) {
  const int dims = r.scan.task_dims, n = r.scan.joints;
  Range t{r.t0(), r.t1()};
  t.add(r.meta.error_time);  // the stop line lies after the last row written
  t = t.padded(0.0, 1e-3);
  const bool nav = r.scan.modes.count("navigation") > 0 && r.col("mode") > 0;
  s.raw(pictureLoop(file_stem, 1200, 1200));
  s("  set multiplot layout 3,1 title {} font ',14'", q(title));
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

std::string formatsOf(const PlotOptions& o) {
  if (o.png && o.svg) return "png svg";
  if (o.png) return "png";
  if (o.svg) return "svg";
  throw Error("plot options: neither png nor svg pictures asked for");
}

PlotResult finish(const fs::path& script, const fs::path& dir, const std::string& script_text,
                  const std::vector<std::string>& stems, const PlotOptions& options) {
  writeFileAtomically(script, script_text);
  PlotResult result;
  result.script = script;
  result.warnings = runGnuplot(script.filename(), dir, options);
  for (const std::string& stem : stems) {
    for (const char* ext : {"png", "svg"}) {
      if ((std::string(ext) == "png" && !options.png) || (std::string(ext) == "svg" && !options.svg))
        continue;
      const fs::path p = dir / (stem + "." + ext);
      std::error_code ec;
      if (!fs::exists(p, ec) || fs::file_size(p, ec) == 0)
        throw Error(fmt::format("{}: gnuplot did not write {}: {}", script.string(), p.string(),
                                result.warnings));
      result.pictures.push_back(p);
    }
  }
  return result;
}

}  // namespace

std::vector<std::string> runPictureStems(int task_dims) {
  if (task_dims == 3) return {"path", "path_xy", "path_xz", "time"};
  return {"path", "time"};
}

std::vector<std::string> overlayPictureSuffixes(int task_dims) {
  if (task_dims == 3) return {"_path", "_xy", "_xz", "_position", "_torques"};
  return {"_path", "_position", "_torques"};
}

PlotResult plotRun(const fs::path& run_dir, const PlotOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw Error(fmt::format("{}: not a run directory (no such folder)", run_dir.string()));
  const std::string formats = formatsOf(options);
  const RunPlot r = loadRun(run_dir, run_dir, "", "");
  const std::string end = outcome(r);
  const std::string sub = end.empty() ? "" : "\n" + end;

  Script s;
  preamble(s, fmt::format("impnav: the pictures of run '{}'", r.meta.name), formats);
  columns(s, r);
  s("R = {}   # repulsion range: sensed points farther than this are not drawn",
    num(std::isfinite(r.meta.sense_range) ? r.meta.sense_range : 1e300));
  s("sensed_every = {}", r.sensed_every);
  marks(s, r);
  s("");
  if (r.scan.task_dims == 3) {
    spacePicture(s, {r}, "path", r.meta.name + ": tool-point path" + sub);
    planePicture(s, {r}, 0, 1, "path_xy", r.meta.name + ": x–y projection" + sub);
    planePicture(s, {r}, 0, 2, "path_xz", r.meta.name + ": x–z projection" + sub);
  } else {
    planePicture(s, {r}, 0, 1, "path", r.meta.name + ": tool-point path (x–y)" + sub);
  }
  timePicture(s, r, "time", r.meta.name + ": against time" + sub);
  return finish(run_dir / "plot.gp", run_dir, s.text(), runPictureStems(r.scan.task_dims),
                options);
}

PlotResult plotOverlay(const std::vector<OverlayRun>& runs, const fs::path& out_stem,
                       const std::string& title, const PlotOptions& options) {
  if (runs.empty()) throw Error(fmt::format("{}: an overlay needs at least one run",
                                            out_stem.string()));
  const std::string formats = formatsOf(options);
  fs::path dir = out_stem.parent_path();
  if (dir.empty()) dir = ".";
  const std::string stem = out_stem.filename().string();
  if (stem.empty()) throw Error(fmt::format("{}: an overlay needs a file stem", out_stem.string()));
  fs::create_directories(dir);
  std::vector<RunPlot> plots;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    plots.push_back(loadRun(runs[i].dir, dir, fmt::format("r{}_", i + 1), runs[i].label));
    if (plots.back().scan.task_dims != plots.front().scan.task_dims ||
        plots.back().scan.joints != plots.front().scan.joints)
      throw Error(fmt::format("{}: cannot overlay {} ({} coordinates, {} joints) on {} ({}, {})",
                              out_stem.string(), runs[i].dir.string(),
                              plots.back().scan.task_dims, plots.back().scan.joints,
                              runs[0].dir.string(), plots.front().scan.task_dims,
                              plots.front().scan.joints));
  }
  Script s;
  preamble(s, fmt::format("impnav: overlay '{}'", title), formats);
  for (const RunPlot& r : plots) {
    columns(s, r);
    marks(s, r);
    s("");
  }
  const std::vector<std::string> suffixes = overlayPictureSuffixes(plots[0].scan.task_dims);
  if (plots[0].scan.task_dims == 3) {
    spacePicture(s, plots, stem + "_path", title + ": tool-point paths");
    planePicture(s, plots, 0, 1, stem + "_xy", title + ": x–y projection");
    planePicture(s, plots, 0, 2, stem + "_xz", title + ": x–z projection");
  } else {
    planePicture(s, plots, 0, 1, stem + "_path", title + ": tool-point paths (x–y)");
  }
  overlayTimePicture(s, plots, false, stem + "_position", title + ": tool position");
  overlayTimePicture(s, plots, true, stem + "_torques", title + ": actuator torques");
  std::vector<std::string> stems;
  for (const std::string& suffix : suffixes) stems.push_back(stem + suffix);
  return finish(dir / (stem + ".gp"), dir, s.text(), stems, options);
}

PlotResult plotOverlay(const std::vector<fs::path>& runs, const fs::path& out_stem,
                       const std::string& title, const PlotOptions& options) {
  std::vector<OverlayRun> labelled;
  for (const fs::path& p : runs) labelled.push_back({p, ""});
  return plotOverlay(labelled, out_stem, title, options);
}

}  // namespace impnav
