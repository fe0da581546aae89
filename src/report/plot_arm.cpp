// The arm of a run of an arm from a file, drawn as a stick figure at a few instants: the base,
// the joint origins and the tool point joined by lines, from the recorded joints by the chain's
// own kinematics; for a pose run, the tool frame's axes at those instants (plot_parts.hpp).
#include <fstream>
#include <sstream>

#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "plot_parts.hpp"

namespace impnav::plot {

namespace {

// The rows of trajectory.csv nearest the instants `times` (one row each), as their fields.
std::vector<std::vector<std::string>> rowsAt(const fs::path& csv, const std::vector<double>& times) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> best(times.size(), kInf);
  std::vector<std::string> chosen(times.size());
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    double t = kNaN;
    try {
      t = std::stod(line.substr(0, comma));
    } catch (const std::exception&) {
      continue;  // scanTrajectory has checked the file; a torn last line is skipped
    }
    for (std::size_t k = 0; k < times.size(); ++k)
      if (std::abs(t - times[k]) < best[k]) {
        best[k] = std::abs(t - times[k]);
        chosen[k] = line;
      }
  }
  std::vector<std::vector<std::string>> out;
  for (const std::string& l : chosen) {
    std::vector<std::string> fields;
    std::stringstream ss(l);
    std::string f;
    while (std::getline(ss, f, ',')) fields.push_back(f);
    out.push_back(std::move(fields));
  }
  return out;
}

}  // namespace

std::optional<ArmFigure> armFigure(const RunMeta& meta, const TrajectoryScan& scan, int instants) {
  if (meta.robot_file.empty() || scan.task_dims != 3 || scan.rows == 0 || instants < 1)
    return std::nullopt;
  Chain chain;
  try {
    ChainOptions options;
    options.tool = meta.tool;
    chain = loadChainFile(meta.robot_file, options);
  } catch (const std::exception&) {
    return std::nullopt;  // the arm's file is gone or changed: the path pictures without it
  }
  if (chain.dof != scan.joints) return std::nullopt;
  const double t0 = scan.first[scan.column("t")], t1 = scan.last[scan.column("t")];
  std::vector<double> times;
  for (int k = 0; k < instants; ++k)
    times.push_back(instants == 1 ? t1 : t0 + (t1 - t0) * k / (instants - 1));
  const std::vector<std::vector<std::string>> rows = rowsAt(scan.file, times);
  std::vector<int> qcol;
  for (int i = 0; i < chain.dof; ++i) qcol.push_back(scan.column(fmt::format("q{}", i + 1)));
  ArmFigure fig;
  fig.frames = scan.column("quat_w") >= 0;
  ChainData d = makeChainData(chain);
  ChainVec q(chain.dof);
  for (const std::vector<std::string>& row : rows) {
    try {
      fig.times.push_back(std::stod(row.at(0)));
      for (int i = 0; i < chain.dof; ++i)
        q[i] = std::stod(row.at(static_cast<std::size_t>(qcol[static_cast<std::size_t>(i)])));
    } catch (const std::exception&) {
      return std::nullopt;
    }
    chainKinematics(chain, d, q);
    std::vector<std::array<double, 3>> pts{{0.0, 0.0, 0.0}};  // the base frame's origin
    for (int i = 0; i < chain.dof; ++i) pts.push_back({d.p[i].x(), d.p[i].y(), d.p[i].z()});
    pts.push_back({d.tool_p.x(), d.tool_p.y(), d.tool_p.z()});
    fig.points.push_back(std::move(pts));
    std::array<std::array<double, 3>, 3> axes{};
    for (int a = 0; a < 3; ++a)
      for (int c = 0; c < 3; ++c) axes[a][c] = d.tool_R(c, a);
    fig.axes.push_back(axes);
  }
  // Instants that fell on the same row (a short run) are drawn once.
  for (std::size_t k = fig.times.size(); k-- > 1;)
    if (fig.times[k] == fig.times[k - 1]) {
      fig.times.erase(fig.times.begin() + static_cast<long>(k));
      fig.points.erase(fig.points.begin() + static_cast<long>(k));
      fig.axes.erase(fig.axes.begin() + static_cast<long>(k));
    }
  return fig;
}

void armBlocks(Script& s, const RunPlot& r) {
  if (!r.arm) return;
  const ArmFigure& f = *r.arm;
  s("# the arm at t = {} s (base, joint origins, tool point)", fmt::join(f.times, ", "));
  s("${}arm << EOD", r.var);
  for (std::size_t k = 0; k < f.points.size(); ++k) {
    for (const auto& p : f.points[k]) s("{},{},{}", num(p[0]), num(p[1]), num(p[2]));
    if (k + 1 < f.points.size()) s("\n");  // two blank lines: the next index
  }
  s("EOD");
  if (!f.frames) return;
  // One index per axis (x, y, z of the tool frame), one row per instant: point and direction.
  s("${}frames << EOD", r.var);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t k = 0; k < f.points.size(); ++k) {
      const auto& p = f.points[k].back();
      const auto& v = f.axes[k][static_cast<std::size_t>(a)];
      s("{},{},{},{},{},{}", num(p[0]), num(p[1]), num(p[2]), num(kFrameAxis * v[0]),
        num(kFrameAxis * v[1]), num(kFrameAxis * v[2]));
    }
    if (a < 2) s("\n");
  }
  s("EOD");
}

void addArmRanges(const RunPlot& r, Range* ranges, const int* dims, int count) {
  if (!r.arm) return;
  for (const auto& pts : r.arm->points)
    for (const auto& p : pts)
      for (int k = 0; k < count; ++k) ranges[k].add(p[static_cast<std::size_t>(dims[k])]);
  if (r.arm->frames)
    for (std::size_t i = 0; i < r.arm->points.size(); ++i)
      for (const auto& v : r.arm->axes[i])
        for (int k = 0; k < count; ++k)
          ranges[k].add(r.arm->points[i].back()[static_cast<std::size_t>(dims[k])] +
                        kFrameAxis * v[static_cast<std::size_t>(dims[k])]);
}

// The figure's parts of a `plot` (dims a, b) or `splot` (dims 0, 1, 2) command: the arm at each
// instant, grey from light (the start) to dark (the end), and the tool frame's axes.
std::vector<std::string> armParts(const RunPlot& r, const std::vector<int>& dims) {
  std::vector<std::string> parts;
  if (!r.arm) return parts;
  const ArmFigure& f = *r.arm;
  std::string cols;
  for (int d : dims) cols += fmt::format("{}{}", cols.empty() ? "" : ":", d + 1);
  const std::size_t n = f.points.size();
  for (std::size_t k = 0; k < n; ++k) {
    const int grey = n > 1 ? static_cast<int>(190 - 150 * k / (n - 1)) : 60;
    std::string title;
    if (k == 0) title = fmt::format("arm at t = {:.3g} s", f.times[k]);
    if (k + 1 == n && n > 1)
      title = n > 2 ? fmt::format("arm at t = {:.3g} s (and {} between)", f.times[k], n - 2)
                    : fmt::format("arm at t = {:.3g} s", f.times[k]);
    parts.push_back(fmt::format("${}arm index {} using {} with linespoints lw 2.5 pt 7 ps 0.5 "
                                "lc rgb '#{:02x}{:02x}{:02x}' title {}",
                                r.var, k, cols, grey, grey, grey, q(title)));
  }
  if (f.frames) {
    static const char* const kAxisColour[3] = {"#d62728", "#2ca02c", "#1f77b4"};
    std::string vec;
    for (int d : dims) vec += fmt::format(":{}", d + 4);
    for (int a = 0; a < 3; ++a)
      parts.push_back(fmt::format("${}frames index {} using {}{} with vectors head size "
                                  "screen 0.008,20 lw 2 lc rgb '{}' title {}",
                                  r.var, a, cols, vec, kAxisColour[a],
                                  q(fmt::format("tool frame {}", kAxis[a]))));
  }
  return parts;
}

}  // namespace impnav::plot
