// The parts of the gnuplot pictures (report/plot.hpp), private to src/report/plot*.cpp:
// what a picture needs of a run (plot_data.cpp), the script text (plot_script.cpp), the pictures
// of the path (plot_path.cpp) and against time (plot_time.cpp); plot.cpp puts them together.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "impnav/geometry/shapes.hpp"
#include "impnav/report/plot.hpp"
#include "impnav/report/trajectory.hpp"

namespace impnav::plot {

namespace fs = std::filesystem;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr std::size_t kMaxPointsPerCurve = 20000;  // longer runs are drawn every k-th row
inline constexpr std::size_t kSensedMarks = 60;           // about this many triangles per picture

inline const char* const kAxis[] = {"x", "y", "z"};
// One colour per coordinate / joint (x, q1, tau1 blue; y, q2, tau2 orange; z, q3, tau3 green).
inline const char* const kColour[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2"};
// One colour per run of an overlay.
inline const char* const kRunColour[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                  "#8c564b", "#17becf", "#7f7f7f"};
inline const char* const kObstacleFill = "#9e9e9e";
// Up to this many obstacles are drawn one by one (a labelled circle, a wire sphere); more are
// drawn as one dataset of circles, so that a scene of 1000 obstacles (the most a scenario may
// have) still draws in seconds and gives pictures of a reasonable size.
inline constexpr std::size_t kMaxSingleObstacles = 20;

// A gnuplot double-quoted string; a number as gnuplot reads it; a length in millimetres.
std::string q(const std::string& s);
std::string num(double v);
std::string mm(double metres);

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

// An obstacle of an arm from a file drawn as an outline (plot_shapes.cpp): a box, capsule,
// cylinder or plane, or a moving sphere (its start is drawn with the spheres, its end here).
struct SolidObstacle {
  geometry::MovingShape shape;  // at t = 0 [m], velocity [m/s]
  bool start_drawn = false;     // a moving sphere: its start is one of RunMeta::obstacles
  bool moving() const { return shape.velocity != Vec3::Zero(); }
};

struct RunMeta {
  fs::path dir;
  std::string name;                               // summary "scenario", else the folder name
  bool has_summary = false;
  std::vector<ObstacleShape> obstacles;             // spheres (circles) at t = 0
  std::vector<SolidObstacle> solids;                // other shapes, moving spheres' ends
  std::vector<std::array<double, 2>> joint_limits;  // [rad]
  std::vector<double> torque_limits;                // [N m], inf for an unlimited joint
  double sense_range = kInf;                        // controller.repulsion.range [m]
  std::optional<bool> reached;
  std::optional<double> time_to_reach;
  std::optional<double> final_error;
  std::optional<std::vector<double>> start;
  std::string error_reason;                         // summary "error" (status 3)
  double error_time = kNaN;
  std::string robot_file, tool;                     // an arm from a file: summary's robot_file, tool
};

// An arm from a file at a few instants of its run (plot_arm.cpp): the base, the joint origins and
// the tool point per instant [m], and the tool frame's axes (unit columns of its rotation).
struct ArmFigure {
  std::vector<double> times;                                   // [s]
  std::vector<std::vector<std::array<double, 3>>> points;      // per instant: base .. tool point
  std::vector<std::array<std::array<double, 3>, 3>> axes;      // per instant: x, y, z axes
  bool frames = false;                                         // a pose run: draw the axes
};
inline constexpr int kArmInstants = 5;       // stick figures per path picture
inline constexpr double kFrameAxis = 0.08;   // drawn length of a tool frame axis [m]

// What the pictures need from RUN_DIR/summary.json (all of it optional).
RunMeta readMeta(const fs::path& run_dir);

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

// `file` as the script in `from_dir` names it (relative when possible).
std::string csvName(const fs::path& file, const fs::path& from_dir);

// Everything about one run a script needs: its data, its columns and its layout numbers.
struct RunPlot {
  RunMeta meta;
  TrajectoryScan scan;
  std::string data;   // the CSV as the script names it
  std::string var;    // the prefix of its gnuplot variables ("" for a single run, "r1_" ...)
  std::string label;  // legend name
  std::size_t every = 1;
  std::size_t sensed_every = 1;
  std::optional<ArmFigure> arm;  // single-run pictures of an arm from a file (armFigure)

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
                const std::string& label);

// `text` broken at spaces into lines of at most `width` characters, at most `lines` of them.
std::string wrap(const std::string& text, std::size_t width, std::size_t lines);
// A short account of how the run ended, for titles (a long error reason is wrapped).
std::string outcome(const RunPlot& r);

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

void preamble(Script& s, const std::string& what, const std::string& formats);
// Columns of one run as gnuplot variables (1-based), and its stride.
void columns(Script& s, const RunPlot& r);
std::string colVar(const RunPlot& r, const std::string& name);
std::string dataVar(const RunPlot& r);
std::string everyVar(const RunPlot& r);
// `using` expression: the distance from the tool point to the sensed point is within R.
std::string sensedNear(const RunPlot& r);
std::string pictureLoop(const std::string& file_stem, int w, int h);
// One gnuplot `plot` (or `splot`) command of the given parts, one per line.
void plotCommand(Script& s, const std::vector<std::string>& parts, const char* command = "plot");
// The start / target / end marks of a run, as datablocks $<var>marks index 0, 1, 2.
void marks(Script& s, const RunPlot& r);

// Many obstacles as one datablock $<name> of rows "x,y[,z],radius" (written before a picture's
// loop; gnuplot allows datablocks only at the top level).
void obstacleBlock(Script& s, const std::string& name, const std::vector<ObstacleShape>& obstacles,
                   int dims);

// The stick figure of a run of an arm from a file (plot_arm.cpp): nothing when the summary names
// no arm file, the file cannot be loaded, or its joints are not the CSV's.
std::optional<ArmFigure> armFigure(const RunMeta& meta, const TrajectoryScan& scan, int instants);
// Its datablocks $<var>arm (one index per instant) and $<var>frames (one index per axis).
void armBlocks(Script& s, const RunPlot& r);
// Widens ranges[k] (coordinate dims[k]) to hold the figure.
void addArmRanges(const RunPlot& r, Range* ranges, const int* dims, int count);
// Its parts of a plot command in the coordinates `dims` (2 for a projection, 3 for the view).
std::vector<std::string> armParts(const RunPlot& r, const std::vector<int>& dims);

// The outline of a shape as polylines (plot_shapes.cpp): in the 3-D view (dims {0, 1, 2}) its
// wire frame, in the projection onto (a, b) (dims {a, b}) its outline (a box's projected edges, a
// capsule's or cylinder's silhouette); a plane is its trace within the box lo..hi.
std::vector<std::vector<Vec3>> solidLines(const geometry::Shape& shape, const std::vector<int>& dims,
                                          const Vec3& lo, const Vec3& hi);
// Datablock $<name> of the solids' outlines at t = 0 (`end` false; moving spheres' starts left
// to the spheres) or at t_end (`end`; moving ones only), polylines one blank line apart.
void solidsBlock(Script& s, const std::string& name, const std::vector<SolidObstacle>& solids,
                 const std::vector<int>& dims, bool end, double t_end, const Vec3& lo,
                 const Vec3& hi);
// Widens ranges[k] (coordinate dims[k]) to hold the bounded solids at their start and end.
void addSolidRanges(const std::vector<SolidObstacle>& solids, double t_end, Range* ranges,
                    const int* dims, int count);

// The tool path in the plane of task coordinates (a, b) (plot_path.cpp).
void planePicture(Script& s, const std::vector<RunPlot>& runs, int a, int b,
                  const std::string& file_stem, const std::string& title);
// The 3-D view of the tool path (plot_path.cpp).
void spacePicture(Script& s, const std::vector<RunPlot>& runs, const std::string& file_stem,
                  const std::string& title);
// The thesis' three panels of one run (plot_time.cpp).
void timePicture(Script& s, const RunPlot& r, const std::string& file_stem,
                 const std::string& title);
// Overlays against time: tool coordinates or joint torques of every run (plot_time.cpp).
void overlayTimePicture(Script& s, const std::vector<RunPlot>& runs, bool torques,
                        const std::string& file_stem, const std::string& title);

}  // namespace impnav::plot
