// Numerical faults through the real command line (docs/robustness.md): an unstable integration
// is detected and reported (status 3, summary.json "error" with step, time and reason), nothing
// non-finite is ever written, and trajectory.csv's `flags` column says why the controller did
// what it did (singular, rescaled, saturated).
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "apps/hardening_support.hpp"

namespace impnav {
namespace {

using test::CliResult;
using test::fs::path;

struct RunResult {
  CliResult cli;
  std::string summary_text;
  nlohmann::json summary;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  long rowsWithFlag(const std::string& flag) const {
    const int c = col("flags");
    long n = 0;
    for (const auto& r : rows) {
      const std::string f = ";" + r[c] + ";";
      if (f.find(";" + flag + ";") != std::string::npos) ++n;
    }
    return n;
  }
};

RunResult run(const std::string& name, const std::string& yaml) {
  const path dir = test::scratchDir();
  const path file = dir / (name + ".yaml"), out = dir / "out";
  test::writeText(file, yaml);
  RunResult r;
  r.cli = test::runCli({"run", file.string(), "--out", out.string(), "--no-plots", "--quiet"}, dir);
  r.summary_text = test::readText(out / name / "summary.json");
  if (!r.summary_text.empty()) r.summary = nlohmann::json::parse(r.summary_text);
  const std::vector<std::string> csv = test::lines(test::readText(out / name / "trajectory.csv"));
  if (!csv.empty()) r.header = test::csvFields(csv[0]);
  for (std::size_t i = 1; i < csv.size(); ++i) r.rows.push_back(test::csvFields(csv[i]));
  return r;
}

// No "nan", "inf" or empty number in a numeric column (clearance and sensed_* are empty without
// obstacles, by the contract).
void expectFiniteCsv(const RunResult& r, bool obstacles) {
  ASSERT_FALSE(r.header.empty());
  for (const auto& row : r.rows) {
    ASSERT_EQ(row.size(), r.header.size());
    for (std::size_t i = 0; i < row.size(); ++i) {
      const std::string& h = r.header[i];
      if (h == "mode" || h == "flags") continue;
      if (!obstacles && (h == "clearance" || h.rfind("sensed_", 0) == 0)) continue;
      ASSERT_FALSE(row[i].empty()) << "empty " << h;
      char* end = nullptr;
      const double v = std::strtod(row[i].c_str(), &end);
      EXPECT_EQ(*end, '\0') << h << " = " << row[i];
      EXPECT_TRUE(std::isfinite(v)) << h << " = " << row[i];
    }
  }
}

// Every number in the JSON is finite and none of the metrics that always exist is null (nlohmann
// would write a non-finite double as null).
void expectFiniteSummary(const RunResult& r) {
  for (const char* key : {"final_error", "path_length", "max_joint_limit_excursion",
                          "navigation_time", "wall_time_s"})
    EXPECT_TRUE(r.summary[key].is_number()) << key << " = " << r.summary[key];
  for (const auto& v : r.summary["max_abs_torque"]) EXPECT_TRUE(v.is_number());
  for (const auto& v : r.summary["max_commanded_torque"]) EXPECT_TRUE(v.is_number());
  for (const char* bad : {"nan", "NaN", "inf", "Infinity"})
    EXPECT_EQ(r.summary_text.find(bad), std::string::npos) << bad;
}

struct Unstable {
  const char* name;
  std::string yaml;
};

std::ostream& operator<<(std::ostream& os, const Unstable& u) { return os << u.name; }

const std::string kElbow = "robot: {model: elbow3}\nstart: [0.25, 0.25, 0.30]\n"
                           "target: [0.50, -0.10, 0.25]\n";

class UnstableRun : public ::testing::TestWithParam<Unstable> {};

// Gains far beyond what dt can integrate: the run stops at the step whose state fails the check,
// with status 3, the error in summary.json, a one-line reason on stderr, and a trajectory that
// holds only the finite steps before it.
TEST_P(UnstableRun, ExitsThreeWithErrorAndOnlyFiniteNumbers) {
  const Unstable& u = GetParam();
  const RunResult r = run(u.name, u.yaml);
  EXPECT_EQ(r.cli.status, 3) << r.cli.err;
  const std::vector<std::string> err = test::lines(r.cli.err);
  ASSERT_EQ(err.size(), 1u) << r.cli.err;
  EXPECT_NE(err[0].find(std::string("impnav: ") + u.name + ": the run stopped: step "),
            std::string::npos) << err[0];

  ASSERT_TRUE(r.summary.is_object()) << "no summary.json";
  EXPECT_EQ(r.summary["status"], 3);
  EXPECT_FALSE(r.summary["reached"].get<bool>());
  const nlohmann::json& e = r.summary["error"];
  ASSERT_TRUE(e.is_object()) << r.summary_text;
  ASSERT_TRUE(e["step"].is_number_integer());
  ASSERT_TRUE(e["time"].is_number());
  ASSERT_TRUE(e["reason"].is_string());
  EXPECT_FALSE(e["reason"].get<std::string>().empty());
  const long step = e["step"].get<long>();
  const double dt = r.summary["simulation"]["dt"].get<double>();
  EXPECT_GE(step, 0);
  EXPECT_NEAR(e["time"].get<double>(), static_cast<double>(step) * dt, 1e-12);
  EXPECT_NE(err[0].find(e["reason"].get<std::string>()), std::string::npos);

  // Rows are the steps before the failing one (every step recorded here), all finite. When the
  // controller's torque was what failed, the state of the failing step was still fine: its row
  // is written too, with the clamped torque 0 and the `clamped` flag, and the summary's metrics
  // describe it (final_error is that state's distance from the target, not a default 0).
  expectFiniteCsv(r, false);
  const bool clamped = e["reason"].get<std::string>().find("torque is not finite") !=
                       std::string::npos;
  EXPECT_EQ(static_cast<long>(r.rows.size()), clamped ? step + 1 : step);
  if (!r.rows.empty()) {
    const double t_last = std::strtod(r.rows.back()[r.col("t")].c_str(), nullptr);
    if (clamped) {
      EXPECT_EQ(t_last, e["time"].get<double>());
      EXPECT_EQ(r.rowsWithFlag("clamped"), 1);
      const int dof = r.summary["dof"].get<int>();
      for (int j = 1; j <= dof; ++j) {
        const std::string tau = "tau" + std::to_string(j);
        EXPECT_EQ(std::strtod(r.rows.back()[r.col(tau)].c_str(), nullptr), 0.0) << tau;
      }
      double err2 = 0.0;
      for (const std::string a : {"x", "y", "z"}) {
        if (a == "z" && dof == 2) break;
        const double d = std::strtod(r.rows.back()[r.col(a)].c_str(), nullptr) -
                         std::strtod(r.rows.back()[r.col(std::string("target_") + a)].c_str(),
                                     nullptr);
        err2 += d * d;
      }
      EXPECT_NEAR(r.summary["final_error"].get<double>(), std::sqrt(err2), 1e-12);
    } else {
      EXPECT_LT(t_last, e["time"].get<double>());
    }
  }
  expectFiniteSummary(r);
}

INSTANTIATE_TEST_SUITE_P(
    NumericalFaults, UnstableRun,
    ::testing::Values(
        Unstable{"stiffness_1e7_euler",
                 kElbow + "controller: {stiffness: 1e7}\nsimulation: {dt: 0.004}\n"},
        Unstable{"stiffness_1e4_euler",
                 kElbow + "controller: {stiffness: 1e4}\nsimulation: {dt: 0.004}\n"},
        Unstable{"stiffness_1e7_rk4",
                 kElbow + "controller: {stiffness: 1e7}\nsimulation: {dt: 0.004, integrator: "
                          "rk4}\n"},
        Unstable{"stiffness_1e7_semi_implicit",
                 kElbow + "controller: {stiffness: 1e7}\nsimulation: {dt: 0.004, integrator: "
                          "semi_implicit}\n"},
        Unstable{"gains_1e308", kElbow + "controller: {stiffness: 1e308, damping: 1e308}\n"},
        Unstable{"joint_pd_1e308",
                 kElbow + "controller: {type: joint_pd, stiffness: 1e308, damping: 1e308}\n"},
        Unstable{"repulsion_1e300",
                 "robot: {model: elbow3}\nstart: [0.42, 0.20, 0.30]\ntarget: [0.40, -0.20, 0.27]\n"
                 "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]\n"
                 "controller: {repulsion: {gain: 1e300, range: 0.05, damping: 1e300}}\n"},
        // Ko (1/d − 1/R) with R = 1e300 overflows the decoupling torque at step 0: clamped.
        Unstable{"repulsion_range_1e300",
                 kElbow + "obstacles: [{center: [0.4, 0.0, 0.25], radius: 0.05}]\n"
                          "controller: {repulsion: {gain: 5000, range: 1e300}}\n"},
        Unstable{"planar2_gains_1e308",
                 "robot: {model: planar2}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n"
                 "controller: {stiffness: 1e308, damping: 1e308}\n"},
        Unstable{"planar2_stiffness_1e7",
                 "robot: {model: planar2}\nstart: [0.45, 0.10]\ntarget: [0.20, 0.35]\n"
                 "controller: {stiffness: 1e7}\n"}),
    [](const auto& p) { return std::string(p.param.name); });

// The `flags` column: a run through the elbow singularity reports `singular` on the steps where
// the damped inverse acts, and summary.json's flags_count agrees with the rows.
TEST(NumericalFaults, SingularFlagThroughTheSingularity) {
  const RunResult r = run("through_singularity", "robot: {model: elbow3}\n"
                                           "start: {joints: [0.2, 0.3, 0.0]}\n"
                                           "target: [0.50, -0.10, 0.25]\n");
  EXPECT_EQ(r.cli.status, 0) << r.cli.err;
  const long n = r.rowsWithFlag("singular");
  EXPECT_GT(n, 0);
  EXPECT_EQ(r.summary["flags_count"]["singular"].get<long>(), n);
  EXPECT_EQ(r.rowsWithFlag("clamped"), 0);
  expectFiniteCsv(r, false);
  expectFiniteSummary(r);
}

// Torque limits beyond what the gains command: `saturated` (the actuators clip) without
// rescaling, `rescaled` (and never saturated) with Cartesian Rescaling.
TEST(NumericalFaults, SaturatedAndRescaledFlags) {
  const std::string base = "robot: {model: planar2, torque_limits: [3.0, 1.4]}\n"
                           "start: [0.50, 0.10]\ntarget: [0.10, 0.40]\n";
  const RunResult clip = run("clip", base + "controller: {stiffness: 100, damping: 20, "
                                      "saturation: none}\n");
  EXPECT_EQ(clip.cli.status, 0) << clip.cli.err;
  EXPECT_GT(clip.rowsWithFlag("saturated"), 0);
  EXPECT_EQ(clip.rowsWithFlag("rescaled"), 0);
  EXPECT_TRUE(clip.summary["torque_limit_exceeded"].get<bool>());
  EXPECT_EQ(clip.summary["flags_count"]["saturated"].get<long>(), clip.rowsWithFlag("saturated"));
  // The applied torques never exceed the limits; the commanded ones did.
  for (const auto& row : clip.rows) {
    EXPECT_LE(std::abs(std::strtod(row[clip.col("tau1")].c_str(), nullptr)), 3.0);
    EXPECT_LE(std::abs(std::strtod(row[clip.col("tau2")].c_str(), nullptr)), 1.4);
  }
  EXPECT_GT(clip.summary["max_commanded_torque"][0].get<double>(), 3.0);
  expectFiniteCsv(clip, false);

  const RunResult rescale = run("rescale", base + "controller: {stiffness: 100, damping: 20, "
                                            "saturation: rescale}\n");
  EXPECT_EQ(rescale.cli.status, 0) << rescale.cli.err;
  EXPECT_GT(rescale.rowsWithFlag("rescaled"), 0);
  EXPECT_EQ(rescale.rowsWithFlag("saturated"), 0);
  EXPECT_FALSE(rescale.summary["torque_limit_exceeded"].get<bool>());
  EXPECT_EQ(rescale.summary["flags_count"]["rescaled"].get<long>(),
            rescale.rowsWithFlag("rescaled"));
  expectFiniteCsv(rescale, false);
}

}  // namespace
}  // namespace impnav
