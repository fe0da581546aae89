// Pictures of the tool path: in a plane of task coordinates, and the 3-D view.
#include "plot_parts.hpp"

namespace impnav::plot {

void obstacleBlock(Script& s, const std::string& name, const std::vector<ObstacleShape>& obstacles,
                   int dims) {
  s("${} << EOD", name);
  for (const ObstacleShape& o : obstacles) {
    std::string row;
    for (int d = 0; d < dims; ++d) row += num(o.center[d]) + ",";
    s("{}{}", row, num(o.radius));
  }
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
  // Boxes, capsules, cylinders, planes and moving spheres (arms from files), at the start and,
  // moving ones, at the end of the run (the longest of an overlay).
  std::vector<SolidObstacle> solids;
  double t_end = 0.0;
  for (const RunPlot& r : runs) {
    solids.insert(solids.end(), r.meta.solids.begin(), r.meta.solids.end());
    t_end = std::max(t_end, r.t1());
  }
  const int c = 3 - a - b;  // the coordinate the projection drops (3-D runs)
  Range rc = runs[0].scan.task_dims == 3 ? runs[0].range(kAxis[c]) : Range{0.0, 0.0};
  {
    Range three[3] = {ra, rb, rc};
    const int dims[3] = {a, b, c};
    if (!overlay) addArmRanges(runs[0], three, dims, 3);  // the arm's stick figure
    addSolidRanges(solids, t_end, three, dims, 3);
    ra = three[0], rb = three[1], rc = three[2];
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

  const bool one_by_one = obstacles.size() <= kMaxSingleObstacles;
  const std::string block = fmt::format("obstacles_{}{}", A, B);
  if (!one_by_one) obstacleBlock(s, block, obstacles, runs[0].scan.task_dims);
  bool moving_solids = false, start_solids = false;
  for (const SolidObstacle& o : solids) {
    moving_solids = moving_solids || o.moving();
    start_solids = start_solids || !o.start_drawn;
  }
  if (!solids.empty()) {  // the box a plane is cut to: the picture's, the dropped axis padded
    const Range pc = rc.padded(0.08, 0.04);
    Vec3 lo, hi;
    lo[a] = pa.lo, hi[a] = pa.hi, lo[b] = pb.lo, hi[b] = pb.hi, lo[c] = pc.lo, hi[c] = pc.hi;
    if (start_solids) solidsBlock(s, "solids_" + A + B, solids, {a, b}, false, t_end, lo, hi);
    if (moving_solids) solidsBlock(s, "solids_" + A + B + "_end", solids, {a, b}, true, t_end, lo, hi);
  }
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
  for (std::size_t i = 0; one_by_one && i < obstacles.size(); ++i) {
    const ObstacleShape& o = obstacles[i];
    s("  set object {} circle at {},{} size first {} fc rgb '{}' fs transparent solid 0.35 "
      "border lc rgb '#555555' behind",
      i + 1, num(o.center[a]), num(o.center[b]), num(o.radius), kObstacleFill);
    s("  set label {} {} at {},{} center front textcolor rgb '#333333'", i + 1,
      q(obstacles.size() > 1 ? fmt::format("O{}", i + 1) : "O"), num(o.center[a]),
      num(o.center[b]));
  }
  std::vector<std::string> parts;
  if (!overlay) parts = armParts(runs[0], {a, b});  // behind the paths
  if (start_solids)
    parts.push_back(fmt::format("$solids_{}{} using {}:{} with lines lw 1.3 lc rgb '#555555' "
                                "title {}", A, B, a + 1, b + 1,
                                q(obstacles.empty() ? "obstacle" : "")));
  if (moving_solids)
    parts.push_back(fmt::format("$solids_{}{}_end using {}:{} with lines lw 1.3 dt 2 "
                                "lc rgb '#555555' title {}", A, B, a + 1, b + 1,
                                q(fmt::format("moving obstacle at t = {:.3g} s", t_end))));
  if (!one_by_one)  // first, so that it lies behind the paths
    parts.push_back(fmt::format("${} using {}:{}:{} with circles fc rgb '{}' fs transparent solid "
                                "0.35 border lc rgb '#555555' notitle",
                                block, a + 1, b + 1, runs[0].scan.task_dims + 1, kObstacleFill));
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
  std::vector<SolidObstacle> solids;  // as in planePicture
  double t_end = 0.0;
  for (const RunPlot& r : runs) {
    solids.insert(solids.end(), r.meta.solids.begin(), r.meta.solids.end());
    t_end = std::max(t_end, r.t1());
  }
  {
    const int dims[3] = {0, 1, 2};
    if (!overlay) addArmRanges(runs[0], r3, dims, 3);  // the arm's stick figure
    addSolidRanges(solids, t_end, r3, dims, 3);
  }
  Range p3[3];
  for (int d = 0; d < 3; ++d) p3[d] = r3[d].padded(0.06, 0.04);
  bool moving_solids = false, start_solids = false;
  for (const SolidObstacle& o : solids) {
    moving_solids = moving_solids || o.moving();
    start_solids = start_solids || !o.start_drawn;
  }
  if (!solids.empty()) {
    const Vec3 lo(p3[0].lo, p3[1].lo, p3[2].lo), hi(p3[0].hi, p3[1].hi, p3[2].hi);
    if (start_solids) solidsBlock(s, "solids_xyz", solids, {0, 1, 2}, false, t_end, lo, hi);
    if (moving_solids) solidsBlock(s, "solids_xyz_end", solids, {0, 1, 2}, true, t_end, lo, hi);
  }

  const bool one_by_one = obstacles.size() <= kMaxSingleObstacles;
  if (!one_by_one) obstacleBlock(s, "obstacles_xyz", obstacles, 3);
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
  // Many obstacles: one dataset of circles facing the viewer (radius in x units), not a wire
  // sphere each (1000 of those took a minute and a 40 MB SVG).
  if (!one_by_one) {
    s("  set style fill transparent solid 0.35 border lc rgb '#555555'");
    parts.push_back(fmt::format("$obstacles_xyz using 1:2:3:4 with circles fc rgb '{}' "
                                "title 'obstacle'", kObstacleFill));
  }
  for (std::size_t i = 0; one_by_one && i < obstacles.size(); ++i) {
    const ObstacleShape& o = obstacles[i];
    parts.push_back(fmt::format(
        "{} + {}*cos(u)*cos(v), {} + {}*sin(u)*cos(v), {} + {}*sin(v) with lines lw 0.6 "
        "lc rgb '#8a8a8a' title {}",
        num(o.center[0]), num(o.radius), num(o.center[1]), num(o.radius), num(o.center[2]),
        num(o.radius), q(i == 0 ? "obstacle" : "")));
  }
  if (start_solids)
    parts.push_back(fmt::format("$solids_xyz using 1:2:3 with lines lw 0.8 lc rgb '#555555' "
                                "title {}", q(obstacles.empty() ? "obstacle" : "")));
  if (moving_solids)
    parts.push_back(fmt::format("$solids_xyz_end using 1:2:3 with lines lw 0.8 dt 2 "
                                "lc rgb '#555555' title {}",
                                q(fmt::format("moving obstacle at t = {:.3g} s", t_end))));
  if (!overlay)
    for (std::string& part : armParts(runs[0], {0, 1, 2})) parts.push_back(std::move(part));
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

}  // namespace impnav::plot
