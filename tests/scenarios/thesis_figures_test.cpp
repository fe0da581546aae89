// Every thesis figure, reproduced: the bundled scenarios of scenarios/thesis/ and the checks of
// its manifest, figures.yaml (docs/report.md; the outcomes are shared/spec/thesis-figures.md's).
//
// One test per bundled scenario (ThesisFigures/ThesisScenario.ManifestChecks/<run>): it runs the
// scenario in memory (impnav::simulate, then summaryJson and trajectoryCsv, the same writers as
// `impnav run`), together with every run its checks compare with, and evaluates each manifest
// check on that run with the report's own evaluator. A second test per scenario checks that its
// trajectory.csv is complete and finite. Then a few claims that summary.json cannot express,
// measured on the trajectories (oscillation about the trap, the curved joint-PD path, the
// saturating joint, the closed-form responses).
//
// Runs are cached per process, so each test runs only what it needs (ctest runs every test in
// its own process). docs/thesis-results.md tabulates the outcomes and explains the few that do
// not reproduce: those checks are listed in kNotReproduced below and are required to FAIL, so
// that a change that makes them reproduce (or breaks something else) is noticed.
#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "impnav/core/error.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/scenario.hpp"
#include "impnav/report/checks.hpp"
#include "impnav/report/manifest.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

fs::path thesisDir() { return fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "thesis"; }
fs::path manifestFile() { return fs::path(IMPNAV_SOURCE_DIR) / "scenarios" / "figures.yaml"; }

// Checks of the manifest whose thesis claim our runs do not reproduce (docs/thesis-results.md).
// Each is required to fail; the reason is printed with it.
struct NotReproduced {
  const char* figure;
  const char* run;
  const char* metric;
  const char* why;
};
constexpr NotReproduced kNotReproduced[] = {
    {"fig5_0_11", "fig5_0_11", "reached",
     "uncompensated Coulomb friction c = 0.05 N m sticks the base joint about 1.6 cm from the "
     "target (a dead band that no proportional law without an integrator closes); the thesis "
     "says the target is reached"},
};

const NotReproduced* notReproduced(const std::string& figure, const Check& c) {
  for (const NotReproduced& n : kNotReproduced)
    if (figure == n.figure && c.run == n.run && c.metric == n.metric) return &n;
  return nullptr;
}

// ------------------------------------------------------------------------------ the trajectory

// trajectory.csv as text columns.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
  // The numbers of a column (every row must hold one).
  std::vector<double> numbers(const std::string& name) const {
    const int c = column(name);
    EXPECT_GE(c, 0) << "no column " << name;
    std::vector<double> out;
    if (c < 0) return out;
    out.reserve(rows.size());
    for (const auto& r : rows) out.push_back(std::stod(r[static_cast<std::size_t>(c)]));
    return out;
  }
};

std::vector<std::string> splitCommas(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

Csv parseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  if (std::getline(in, line)) csv.header = splitCommas(line);
  while (std::getline(in, line))
    if (!line.empty()) csv.rows.push_back(splitCommas(line));
  return csv;
}

// ------------------------------------------------------------------------------------ the runs

struct RunData {
  std::string name;
  std::string summary;  // summary.json text
  Csv csv;              // trajectory.csv
  std::string csv_text;
  int dof = 0;
};

// Runs a bundled scenario once per process.
const RunData& run(const std::string& name) {
  static std::map<std::string, RunData> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const AnyScenario any = loadScenario(thesisDir() / (name + ".yaml"));
  RunData r;
  r.name = name;
  std::visit(
      [&](const auto& scenario) {
        const auto result = simulate(scenario);
        r.summary = summaryJson(scenario, result).dump(2);
        r.csv_text = trajectoryCsv(result);
        r.dof = static_cast<int>(scenario.start_x.size());
      },
      any);
  r.csv = parseCsv(r.csv_text);
  return cache.emplace(name, std::move(r)).first->second;
}

const Manifest& manifest() {
  static const Manifest m = loadManifest(manifestFile());
  return m;
}

// The scenarios the manifest runs; at registration time (a broken manifest yields none, and
// ManifestNamesEveryBundledScenario fails with the reason).
std::vector<std::string> manifestRuns() {
  try {
    return loadManifest(manifestFile()).allRuns();
  } catch (const std::exception&) {
    return {};
  }
}

// The summaries of `runs` and of every run their checks refer to.
SummarySet summariesFor(const std::vector<Check>& checks) {
  SummarySet set;
  for (const Check& c : checks)
    for (const std::string& r : {c.run, c.value.run}) {
      if (r.empty() || set.contains(r)) continue;
      set.add(r, run(r).summary, "in-memory run of scenarios/thesis/" + r + ".yaml");
    }
  return set;
}

// Direction reversals of a signal, ignoring wiggles smaller than `h`.
int reversals(const std::vector<double>& v, double h) {
  if (v.empty()) return 0;
  int n = 0, dir = 0;
  double ext = v.front();
  for (double a : v) {
    const bool up = a > ext + h, down = a < ext - h;
    if (dir > 0 && a > ext) ext = a;  // a new high while rising
    if (dir < 0 && a < ext) ext = a;  // a new low while falling
    if (dir != 1 && up) {
      n += dir == -1;
      dir = 1;
      ext = a;
    } else if (dir != -1 && down) {
      n += dir == 1;
      dir = -1;
      ext = a;
    }
  }
  return n;
}

std::vector<std::string> taskAxes(int dof) {
  return dof == 3 ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"x", "y"};
}

// The tool's distance from the target at every row.
std::vector<double> errors(const RunData& r) {
  std::vector<double> e(r.csv.rows.size(), 0.0);
  for (const std::string& a : taskAxes(r.dof)) {
    const std::vector<double> x = r.csv.numbers(a), xd = r.csv.numbers("target_" + a);
    for (std::size_t i = 0; i < e.size(); ++i) e[i] += (x[i] - xd[i]) * (x[i] - xd[i]);
  }
  for (double& v : e) v = std::sqrt(v);
  return e;
}

// The largest distance of the path from the infinite line through start and target (not the
// segment, so an overshoot past the target does not count), and the distance at mid-path.
std::pair<double, double> lateralDeviation(const RunData& r) {
  const std::vector<std::string> axes = taskAxes(r.dof);
  std::vector<std::vector<double>> x, xd;
  for (const std::string& a : axes) {
    x.push_back(r.csv.numbers(a));
    xd.push_back(r.csv.numbers("target_" + a));
  }
  const std::size_t n = r.csv.rows.size(), d = axes.size();
  std::vector<double> u(d);
  double len = 0.0;
  for (std::size_t k = 0; k < d; ++k) {
    u[k] = xd[k][0] - x[k][0];
    len += u[k] * u[k];
  }
  len = std::sqrt(len);
  for (double& v : u) v /= len;
  double worst = 0.0, mid = 0.0, best_mid = 1e9;
  for (std::size_t i = 0; i < n; ++i) {
    double along = 0.0, all = 0.0;
    for (std::size_t k = 0; k < d; ++k) {
      const double w = x[k][i] - x[k][0];
      along += w * u[k];
      all += w * w;
    }
    const double perp = std::sqrt(std::max(0.0, all - along * along));
    worst = std::max(worst, perp);
    if (std::abs(along - len / 2) < best_mid) {
      best_mid = std::abs(along - len / 2);
      mid = perp;
    }
  }
  return {worst, mid};
}

// ----------------------------------------------------------------------- one test per scenario

// `impnav run scenarios/thesis/*.yaml` runs them all: every file there is a scenario (the manifest
// lives in scenarios/, and its `scenarios: thesis` points here).
TEST(ThesisFigures, EveryFileOfTheThesisFolderIsAScenario) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(thesisDir())) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(loadScenario(e.path())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 20);
  EXPECT_EQ(manifest().scenario_dir, thesisDir());
}

TEST(ThesisFigures, ManifestNamesEveryBundledScenario) {
  const Manifest& m = manifest();
  std::set<std::string> files, runs;
  for (const auto& e : fs::directory_iterator(thesisDir()))
    if (e.path().extension() == ".yaml") files.insert(e.path().stem().string());
  for (const std::string& r : m.allRuns()) runs.insert(r);
  for (const std::string& f : files)
    EXPECT_TRUE(runs.count(f)) << "scenarios/thesis/" << f << ".yaml is not run by figures.yaml";
  for (const std::string& r : runs)
    EXPECT_TRUE(files.count(r)) << "figures.yaml runs " << r << ", which has no scenario file";
  // Every row of shared/spec/thesis-figures.md has its scenario (issue 3's names).
  for (const char* name :
       {"fig3_1_1", "fig3_1_3", "fig3_1_5", "fig3_4_1a", "fig3_4_1b", "fig3_5_1", "fig3_5_2",
        "fig3_5_3", "fig4_2_2", "fig4_2_4", "fig4_3_1", "fig4_3_2", "fig4_3_4", "fig4_4_1",
        "fig4_5_2", "fig4_5_5", "fig4_5_7", "fig4_6_1", "fig4_6_1a", "fig5_0_1", "fig5_0_3",
        "fig5_0_5", "fig5_0_7", "fig5_0_9", "fig5_0_11"})
    EXPECT_TRUE(files.count(name)) << "missing scenarios/thesis/" << name << ".yaml";
}

class ThesisScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ThesisScenario, ManifestChecks) {
  const std::string name = GetParam();
  int evaluated = 0;
  for (const FigureSpec& fig : manifest().figures) {
    std::vector<Check> mine;
    for (const Check& c : fig.checks)
      if (c.run == name) mine.push_back(c);
    if (mine.empty()) continue;
    const SummarySet summaries = summariesFor(mine);
    for (const Check& c : mine) {
      const CheckResult r = evaluateCheck(c, summaries, fig.id);
      ++evaluated;
      if (const NotReproduced* n = notReproduced(fig.id, c)) {
        EXPECT_FALSE(r.passed) << fig.id << ": " << c.metric << " " << r.expected
                               << " now holds (" << r.actual << "): the thesis outcome "
                               << "reproduces; take it off kNotReproduced and "
                               << "docs/thesis-results.md's list";
        std::cout << "[ not reproduced ] " << fig.id << ": " << r.message << " (" << n->why
                  << ")\n";
      } else {
        EXPECT_TRUE(r.passed) << fig.id << " (" << fig.figures << "): " << r.message
                              << (c.note.empty() ? "" : "  [" + c.note + "]");
      }
    }
  }
  EXPECT_GT(evaluated, 0) << name << " is run but no check of figures.yaml is about it";
}

TEST_P(ThesisScenario, TrajectoryIsCompleteAndFinite) {
  const RunData& r = run(GetParam());
  const Csv& csv = r.csv;
  ASSERT_GE(csv.rows.size(), 2u);
  const std::set<std::string> text_columns = {"mode", "flags"};
  const std::set<std::string> may_be_empty = {"clearance", "sensed_x", "sensed_y", "sensed_z"};
  for (const char* c : {"t", "x", "y", "target_x", "target_y", "q1", "qd1", "tau1", "mode"})
    EXPECT_GE(csv.column(c), 0) << "no column " << c;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const auto& row = csv.rows[i];
    ASSERT_EQ(row.size(), csv.header.size()) << "row " << i + 1;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const std::string& col = csv.header[k];
      if (text_columns.count(col)) continue;
      if (row[k].empty()) {
        EXPECT_TRUE(may_be_empty.count(col)) << "row " << i + 1 << ": " << col << " is empty";
        continue;
      }
      std::size_t used = 0;
      double v = 0.0;
      try {
        v = std::stod(row[k], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      ASSERT_EQ(used, row[k].size()) << "row " << i + 1 << ": " << col << " = '" << row[k]
                                     << "' is not a number";
      ASSERT_TRUE(std::isfinite(v)) << "row " << i + 1 << ": " << col << " = " << row[k];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(ThesisFigures, ThesisScenario, ::testing::ValuesIn(manifestRuns()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

// ----------------------------------------------------- what summary.json cannot say: the paths

// 3.1.1/3.1.3: full compensation, exact model, static target: the closed loop is ẍ = F, so the
// error follows the critically damped e0 (1 + 2t) e^(−2t) (K = B = 4) within 1 % of e0.
TEST(ThesisFigures, ImpedanceErrorIsCriticallyDamped) {
  for (const char* name : {"fig3_1_1", "fig3_1_3"}) {
    const RunData& r = run(name);
    const std::vector<double> e = errors(r), t = r.csv.numbers("t");
    const double e0 = e.front();
    double worst = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i)
      worst = std::max(worst, std::abs(e[i] - e0 * (1 + 2 * t[i]) * std::exp(-2 * t[i])));
    EXPECT_LT(worst, 0.01 * e0) << name;
  }
}

// 3.1.5: the joint-PD path bows away from the straight line in mid-move (centimetres), where the
// impedance path of 3.1.1 on the same points stays within a fraction of a millimetre.
TEST(ThesisFigures, JointPdPathIsVisiblyCurved) {
  const auto [pd_worst, pd_mid] = lateralDeviation(run("fig3_1_5"));
  const auto [imp_worst, imp_mid] = lateralDeviation(run("fig3_1_1"));
  EXPECT_GT(pd_mid, 0.01) << "joint PD at mid-path";
  EXPECT_GT(pd_worst, 0.02);
  EXPECT_LT(imp_worst, 0.0005);
  (void)imp_mid;
}

// 3.4.1: without a scheme the clipped torque bends the path (centimetres); with rescaling the
// force keeps its direction and the path stays within a millimetre of the line.
TEST(ThesisFigures, RescalingKeepsThePathStraight) {
  const double a = lateralDeviation(run("fig3_4_1a")).first;
  const double b = lateralDeviation(run("fig3_4_1b")).first;
  EXPECT_GT(a, 0.01);
  EXPECT_LT(b, 0.001);
  EXPECT_GT(a, 10 * b);
}

// 3.5.2 / 3.5.3: the steady tracking error on the circle is the linear system's amplitude
// r ω² / |K − ω² + i B ω| (the error obeys ë + B ė + K e = ẍd).
TEST(ThesisFigures, CircleTrackingErrorMatchesTheLinearSystem) {
  for (const auto& [name, omega] : {std::pair{"fig3_5_2", 0.3}, std::pair{"fig3_5_3", 3.0}}) {
    const RunData& r = run(name);
    const double K = 4, B = 4, radius = 0.04;
    const double amplitude =
        radius * omega * omega / std::abs(std::complex<double>(K - omega * omega, B * omega));
    const std::vector<double> e = errors(r), t = r.csv.numbers("t");
    const double period = 2 * std::numbers::pi / omega, t_end = t.back();
    double lo = 1e9, hi = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i)
      if (t[i] >= t_end - period) {
        lo = std::min(lo, e[i]);
        hi = std::max(hi, e[i]);
      }
    EXPECT_NEAR(hi, amplitude, 0.02 * amplitude) << name;
    EXPECT_NEAR(lo, amplitude, 0.02 * amplitude) << name << ": the error is steady";
  }
}

// 4.3.1 vs 4.3.2 (Fig. 4.3.3): without repulsive damping the tool overshoots the equilibrium E
// and oscillates about it (the approach coordinate, y here, reverses several times; x chatters
// across the seam of the two circles); with Bo = 20 it settles without overshoot.
TEST(ThesisFigures, TrapOscillatesWithoutDampingAndSettlesWithIt) {
  const RunData& a = run("fig4_3_1");
  const RunData& b = run("fig4_3_2");
  const std::vector<double> ya = a.csv.numbers("y"), yb = b.csv.numbers("y");
  const std::vector<double> xa = a.csv.numbers("x"), xb = b.csv.numbers("x");
  EXPECT_GE(reversals(ya, 0.0005), 3) << "4.3.1 oscillates about E";
  EXPECT_EQ(reversals(yb, 0.0005), 0) << "4.3.2 does not";
  EXPECT_GE(reversals(xa, 0.0005), 10) << "4.3.1 chatters across the seam";
  EXPECT_EQ(reversals(xb, 0.0005), 0);
  const double ea = ya.back(), eb = yb.back();  // E, approached from above
  EXPECT_LT(*std::min_element(ya.begin(), ya.end()), ea - 0.01) << "4.3.1 overshoots E";
  EXPECT_GE(*std::min_element(yb.begin(), yb.end()), eb - 0.0005) << "4.3.2 does not";
  EXPECT_NEAR(ea, eb, 0.001) << "the same equilibrium";
  // Both have settled (in y) over the last 5 s.
  for (const auto* y : {&ya, &yb}) {
    const auto tail = y->end() - 1250;
    EXPECT_LT(*std::max_element(tail, y->end()) - *std::min_element(tail, y->end()), 0.0005);
  }
}

// 4.4.1: one joint reaches its 14 N m limit and none exceeds it. The thesis' saturating joint is
// joint 3; on the arm of shared/spec/robots.md it is joint 2 (docs/thesis-results.md).
TEST(ThesisFigures, RescalingSaturatesOneJointAndNoneExceeds) {
  const RunData& r = run("fig4_4_1");
  int at_limit = 0;
  for (int j = 1; j <= 3; ++j) {
    const std::vector<double> tau = r.csv.numbers("tau" + std::to_string(j));
    double peak = 0.0;
    for (double v : tau) peak = std::max(peak, std::abs(v));
    EXPECT_LE(peak, 14.0 + 1e-9) << "joint " << j;
    if (peak >= 14.0 - 1e-9) ++at_limit;
  }
  EXPECT_GE(at_limit, 1) << "no joint reached its limit";
  const std::vector<double> tau2 = r.csv.numbers("tau2");
  EXPECT_GE(*std::max_element(tau2.begin(), tau2.end()), 14.0 - 1e-9) << "joint 2 saturates";
  const int flags = r.csv.column("flags");
  ASSERT_GE(flags, 0);
  int rescaled = 0;
  for (const auto& row : r.csv.rows)
    rescaled += row[static_cast<std::size_t>(flags)].find("rescaled") != std::string::npos;
  EXPECT_GT(rescaled, 0);
}

// 4.5.2, 4.5.5, 4.5.7: impedance until the trap, then navigation, then impedance to the target.
TEST(ThesisFigures, NavigationEscapesTheTrapThenReturnsToImpedance) {
  for (const char* name : {"fig4_5_2", "fig4_5_5", "fig4_5_7", "fig4_6_1"}) {
    const RunData& r = run(name);
    const int mode = r.csv.column("mode");
    ASSERT_GE(mode, 0);
    std::vector<std::string> phases;
    for (const auto& row : r.csv.rows)
      if (phases.empty() || phases.back() != row[static_cast<std::size_t>(mode)])
        phases.push_back(row[static_cast<std::size_t>(mode)]);
    EXPECT_EQ(phases, (std::vector<std::string>{"impedance", "navigation", "impedance"})) << name;
    const std::vector<double> e = errors(r);
    EXPECT_LT(e.back(), 0.002) << name;
    // The clearance never reaches zero.
    const std::vector<double> clearance = r.csv.numbers("clearance");
    EXPECT_GT(*std::min_element(clearance.begin(), clearance.end()), 0.0) << name;
  }
}

// 4.6.1: without dampers the elbow flips through the stretched pose (q2 < 0), far outside the
// work volume q2 >= 0.3; with Kq = 2 it stays bent, within a few hundredths of a radian of it.
TEST(ThesisFigures, DampersKeepTheElbowInTheWorkVolume) {
  const std::vector<double> undamped = run("fig4_6_1a").csv.numbers("q2");
  const std::vector<double> damped = run("fig4_6_1").csv.numbers("q2");
  EXPECT_LT(*std::min_element(undamped.begin(), undamped.end()), 0.0);
  EXPECT_GT(*std::min_element(damped.begin(), damped.end()), 0.3 - 0.1);
}

// Chapter 5: the uncompensated runs bend where the fully compensated one (3.1.3, same points) is
// straight, and the 50 % inertia overshoots while 150 % does not.
TEST(ThesisFigures, UncompensatedTermsBendThePath) {
  const double exact = lateralDeviation(run("fig3_1_3")).first;
  EXPECT_LT(exact, 0.0005);
  for (const char* name : {"fig5_0_1", "fig5_0_3", "fig5_0_5", "fig5_0_9"})
    EXPECT_GT(lateralDeviation(run(name)).first, 10 * exact) << name;
  const auto overshootAlong = [](const RunData& r) {
    // Largest progress past the target along start→target.
    const std::vector<std::string> axes = taskAxes(r.dof);
    std::vector<std::vector<double>> x, xd;
    for (const std::string& a : axes) {
      x.push_back(r.csv.numbers(a));
      xd.push_back(r.csv.numbers("target_" + a));
    }
    double len = 0.0;
    std::vector<double> u(axes.size());
    for (std::size_t k = 0; k < axes.size(); ++k) {
      u[k] = xd[k][0] - x[k][0];
      len += u[k] * u[k];
    }
    len = std::sqrt(len);
    double past = 0.0;
    for (std::size_t i = 0; i < x[0].size(); ++i) {
      double along = 0.0;
      for (std::size_t k = 0; k < axes.size(); ++k) along += (x[k][i] - x[k][0]) * u[k] / len;
      past = std::max(past, along - len);
    }
    return past;
  };
  EXPECT_GT(overshootAlong(run("fig5_0_1")), 0.005) << "50 %: a slight overshoot";
  EXPECT_LT(overshootAlong(run("fig5_0_3")), 0.0005) << "150 %: none";
}

}  // namespace
}  // namespace impnav
