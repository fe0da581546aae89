// impnav_clutter_bench: the cluttered-workspace benchmark (docs/benchmark.md, issue 15). Makes the
// seeded problems of every scene family for the Panda and the UR5e (bench/scene_families.hpp),
// runs impnav's whole-arm controller, its tool-only (thesis) variant, a plain potential field
// (bench/reactive_run.hpp) and OMPL's RRT-Connect (rrt_connect.hpp) on each, judges every
// recorded trajectory / path with FCL (the judge below: the one FCL checker of the project,
// fcl_check/impnav_fcl/arm_checker.hpp), and writes OUT/results.csv,
// OUT/summary.json and the pictures (results.hpp).
//
// A separate program, not part of libimpnav or of the `impnav` CLI: it links OMPL and FCL, which
// the library and the CLI do not need. Built only when OMPL is found.
//
//   impnav_clutter_bench --problems 100 --threads 2 --out bench_out
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "impnav/bench/arm_collision.hpp"
#include "impnav/bench/reactive_run.hpp"
#include "impnav/core/error.hpp"
#include "impnav/io/run.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/report/plot.hpp"
#include "impnav_fcl/arm_checker.hpp"
#include "results.hpp"
#include "rrt_connect.hpp"

using namespace impnav;
using namespace impnav::clutter;

namespace {

constexpr double kPathStep = 0.005;  // the planner's path is judged every 5 mrad of joint motion

// The judge: FCL on every link–obstacle pair and on the self pairs the controller and the planner
// use (ArmCollision::selfPairs: shapes of non-adjacent bodies that do not touch at the zero or the
// home posture); pairs whose FCL boxes are farther apart than kJudgeRange are not computed, and
// the clearances are capped there.
constexpr double kJudgeRange = 0.05;  // [m]
using FclJudge = fclcheck::FclArmChecker;

struct JudgedPosture {
  bool collision = false;
  double clearance = kJudgeRange;       // min link–obstacle distance, capped [m] (< 0: depth)
  double self_clearance = kJudgeRange;  // min self-pair distance, capped [m]
};

JudgedPosture judgePosture(FclJudge& judge, const ChainVec& q) {
  const fclcheck::ArmStepClearance c = judge.check(q);
  return {c.collision, std::min(c.obstacles, kJudgeRange), std::min(c.self, kJudgeRange)};
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string w;
  while (std::getline(in, w, ','))
    if (!w.empty()) out.push_back(w);
  return out;
}

double jointLength(const std::vector<ChainVec>& qs) {
  double len = 0.0;
  for (std::size_t i = 1; i < qs.size(); ++i) len += (qs[i] - qs[i - 1]).norm();
  return len;
}

MethodResult judgeReactive(const bench::BenchArm& arm, const bench::BenchProblem& pb,
                           bench::ReactiveMethod method, const bench::ReactiveSettings& rs,
                           FclJudge& judge) {
  const bench::ReactiveOutcome o = bench::runReactive(arm, pb, method, rs);
  MethodResult m;
  m.method = bench::toString(method);
  m.clearance = m.self_clearance = kJudgeRange;
  for (const ChainVec& q : o.q) {
    const JudgedPosture j = judgePosture(judge, q);
    m.collided = m.collided || j.collision;
    m.clearance = std::min(m.clearance, j.clearance);
    m.self_clearance = std::min(m.self_clearance, j.self_clearance);
  }
  m.reached = o.reached;
  m.joint_limit = o.limit_excursion > 1e-6;
  m.final_error = std::isfinite(o.final_error) ? o.final_error : -1.0;
  m.time_to_reach = o.time_to_reach;
  m.end_time = o.end_time;
  m.work = o.steps;
  m.path_length = jointLength(o.q);
  m.compute_seconds = o.compute_seconds;
  m.trap_detected = o.trap_detected;
  m.navigation_s = o.navigation_time;
  m.per_step_us = o.steps > 0 ? 1e6 * o.compute_seconds / static_cast<double>(o.steps) : 0.0;
  m.failure = !o.finite ? "blew_up" : m.collided ? "collision" : m.joint_limit ? "joint_limit"
            : !o.reached ? (o.stalled ? "stalled" : "not_reached") : "";
  m.success = m.failure.empty();
  return m;
}

MethodResult judgePlanner(const bench::BenchArm& arm, const bench::BenchProblem& pb,
                          const RrtSettings& settings, FclJudge& judge, double tolerance) {
  const RrtOutcome o = planRrtConnect(arm, pb, settings);
  const Chain& chain = *arm.chain;
  MethodResult m;
  m.method = "rrt_connect";
  m.work = o.checks;
  m.compute_seconds = o.plan_seconds;
  m.clearance = m.self_clearance = kJudgeRange;
  if (!o.solved) {
    m.failure = o.wall_limit ? "wall_limit" : "no_plan";
    m.final_error = -1.0;
    return m;
  }
  // judged at fine resolution; the time of the path at the joints' speed limits
  for (std::size_t s = 0; s + 1 < o.path.size(); ++s) {
    const ChainVec d = o.path[s + 1] - o.path[s];
    const int pieces = std::max(1, static_cast<int>(std::ceil(d.cwiseAbs().maxCoeff() / kPathStep)));
    for (int k = 0; k <= pieces; ++k) {
      if (k == 0 && s > 0) continue;
      const JudgedPosture j = judgePosture(judge, o.path[s] + (static_cast<double>(k) / pieces) * d);
      m.collided = m.collided || j.collision;
      m.clearance = std::min(m.clearance, j.clearance);
      m.self_clearance = std::min(m.self_clearance, j.self_clearance);
    }
    double t = 0.0;
    for (int i = 0; i < chain.dof; ++i) t = std::max(t, std::abs(d[i]) / chain.joints[i].velocity_limit);
    m.end_time += t;
  }
  for (const ChainVec& q : o.path)
    for (int i = 0; i < chain.dof; ++i)
      m.joint_limit = m.joint_limit || q[i] > chain.joints[i].q_max + 1e-9 || q[i] < chain.joints[i].q_min - 1e-9;
  ChainData kin = makeChainData(chain);
  chainKinematics(chain, kin, o.path.back());
  m.final_error = (kin.tool_p - pb.target).norm();
  m.reached = m.final_error <= tolerance;
  m.time_to_reach = m.reached ? m.end_time : -1.0;
  m.path_length = jointLength(o.path);
  m.failure = m.collided ? "collision" : m.joint_limit ? "joint_limit" : !m.reached ? "not_reached" : "";
  m.success = m.failure.empty();
  return m;
}

struct Job {
  std::size_t arm;
  bench::SceneFamily family;
  int index;
};

// The impnav methods' runs of the problems as impnav run folders (the chain simulation's own
// outputs and path pictures: the arm as a stick figure, the obstacles' outlines), each the
// problem's ChainScenario (bench::benchScenario) run for the whole duration.
void writeRuns(const std::vector<bench::BenchArm>& arms, const std::vector<Job>& jobs,
               const std::vector<ProblemResult>& results, const std::vector<std::string>& methods,
               const bench::ReactiveSettings& rs, const std::string& dir, bool pictures) {
  RunOptions ro;
  ro.force = true;
  if (pictures)
    ro.plot = [](const std::filesystem::path& run, const std::filesystem::path&) {
      PlotOptions po;
      po.svg = false;
      plotRun(run, po);
    };
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (!results[j].problem.valid) continue;
    for (const std::string& m : methods) {
      bench::ReactiveMethod method;
      if (m == "impnav_whole_arm") method = bench::ReactiveMethod::whole_arm;
      else if (m == "impnav_tool_only") method = bench::ReactiveMethod::tool_only;
      else if (m == "impnav_navigation") method = bench::ReactiveMethod::navigation;
      else continue;
      const ChainScenario sc = bench::benchScenario(arms[jobs[j].arm], results[j].problem, method, rs);
      const RunOutcome o = runScenario(AnyScenario(sc), dir, ro);
      std::fprintf(stderr, "  run %s: %s\n", o.dir.c_str(), o.reached ? "reached" : "not reached");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"impnav_clutter_bench: the cluttered-workspace benchmark (docs/benchmark.md)"};
  std::string arms_s = "panda,ur5e", families_s = "shelf,cage,boxes,bars,under";
  std::string methods_s = "impnav_whole_arm,impnav_tool_only,potential_field,rrt_connect";
  std::string out_dir = "clutter_bench";
  int problems = 100, first = 0, threads = 1;
  bench::ReactiveSettings rs;
  RrtSettings rrt;
  bool pictures = true;
  std::string runs_dir;
  app.add_option("--arms", arms_s, "comma-separated: panda, ur5e");
  app.add_option("--families", families_s, "comma-separated: shelf, cage, boxes, bars, under");
  app.add_option("--methods", methods_s, "comma-separated: impnav_whole_arm, impnav_tool_only, impnav_navigation, potential_field, rrt_connect");
  app.add_option("--problems", problems, "problems per family and arm")->check(CLI::Range(1, 100000));
  app.add_option("--first", first, "index of the first problem")->check(CLI::NonNegativeNumber);
  app.add_option("--threads", threads, "worker threads (the results do not depend on it)")->check(CLI::Range(1, 64));
  app.add_option("--duration", rs.duration, "controllers' run length [s]")->check(CLI::PositiveNumber);
  app.add_option("--tolerance", rs.tolerance, "reached: tool within this of the target [m]")->check(CLI::PositiveNumber);
  app.add_option("--rrt-checks", rrt.check_budget, "RRT-Connect's budget of state-validity checks")->check(CLI::PositiveNumber);
  app.add_option("--rrt-max-seconds", rrt.max_seconds, "RRT-Connect's wall-clock guard [s]")->check(CLI::PositiveNumber);
  app.add_option("--out", out_dir, "output folder");
  app.add_flag("!--no-pictures", pictures, "skip the gnuplot pictures");
  app.add_option("--runs", runs_dir,
                 "also write each impnav method's run of each problem as an impnav run folder "
                 "(trajectory.csv, summary.json, path pictures) under this folder, run to the end");
  CLI11_PARSE(app, argc, argv);

  try {
    std::vector<bench::BenchArm> arms;
    for (const std::string& a : split(arms_s)) arms.push_back(bench::makeBenchArm(a));
    std::vector<bench::SceneFamily> families;
    for (const std::string& f : split(families_s)) families.push_back(bench::sceneFamilyFrom(f));
    const std::vector<std::string> methods = split(methods_s);
    for (const std::string& m : methods)
      if (m != "impnav_whole_arm" && m != "impnav_tool_only" && m != "impnav_navigation" &&
          m != "potential_field" && m != "rrt_connect")
        throw Error("--methods: unknown method '" + m + "'");

    std::vector<Job> jobs;
    for (std::size_t a = 0; a < arms.size(); ++a)
      for (bench::SceneFamily f : families)
        for (int i = first; i < first + problems; ++i) jobs.push_back({a, f, i});
    std::vector<ProblemResult> results(jobs.size());
    std::atomic<std::size_t> next{0}, done{0};
    const auto wall0 = std::chrono::steady_clock::now();
    auto work = [&] {
      for (std::size_t j = next++; j < jobs.size(); j = next++) {
        const bench::BenchArm& arm = arms[jobs[j].arm];
        ProblemResult& r = results[j];
        r.problem = bench::makeProblem(arm, jobs[j].family, jobs[j].index);
        if (r.problem.valid) {
          bench::ArmCollision pairs(*arm.chain, {}, std::vector<ChainVec>{arm.home});
          FclJudge judge(*arm.chain, std::span<const geometry::Shape>(r.problem.obstacles), kJudgeRange);
          judge.setSelfPairs(std::span<const ShapePair>(pairs.selfPairs()));
          for (const std::string& m : methods) {
            if (m == "rrt_connect") r.methods.push_back(judgePlanner(arm, r.problem, rrt, judge, rs.tolerance));
            else if (m == "impnav_whole_arm") r.methods.push_back(judgeReactive(arm, r.problem, bench::ReactiveMethod::whole_arm, rs, judge));
            else if (m == "impnav_tool_only") r.methods.push_back(judgeReactive(arm, r.problem, bench::ReactiveMethod::tool_only, rs, judge));
            else if (m == "impnav_navigation") r.methods.push_back(judgeReactive(arm, r.problem, bench::ReactiveMethod::navigation, rs, judge));
            else r.methods.push_back(judgeReactive(arm, r.problem, bench::ReactiveMethod::potential_field, rs, judge));
          }
        }
        const std::size_t d = ++done;
        if (d % 50 == 0) std::fprintf(stderr, "  %zu / %zu problems\n", d, jobs.size());
      }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();

    RunInfo info;
    for (int i = 0; i < argc; ++i) info.command += (i ? " " : "") + std::string(argv[i]);
    info.threads = threads;
    info.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    info.methods = methods;
    nlohmann::ordered_json s;
    s["controllers"] = {{"dt_s", rs.dt}, {"duration_s", rs.duration}, {"tolerance_m", rs.tolerance},
                        {"rest_speed_rad_s", rs.rest_speed}, {"record_every", rs.record_every},
                        {"impedance_K", rs.impedance.stiffness}, {"impedance_B", rs.impedance.damping},
                        {"repulsion_Ko", rs.repulsion.obstacles.gain}, {"repulsion_R_m", rs.repulsion.obstacles.range},
                        {"repulsion_Bo", rs.repulsion.obstacles.damping}, {"self_Ko", rs.repulsion.self.gain},
                        {"self_R_m", rs.repulsion.self.range}, {"self_Bo", rs.repulsion.self.damping},
                        {"field_Kp_N_m", rs.field.kp}, {"field_Kd_N_s_m", rs.field.kd},
                        {"field_Kr_N_m2", rs.field.obstacles.gain}, {"field_Br_N_s_m", rs.field.obstacles.damping}};
    s["rrt_connect"] = {{"check_budget", rrt.check_budget}, {"max_seconds", rrt.max_seconds},
                        {"margin_m", rrt.margin}, {"self_margin_m", rrt.self_margin},
                        {"resolution", rrt.resolution}, {"judged_every_rad", kPathStep}};
    info.settings_json = s.dump();
    std::filesystem::create_directories(out_dir);
    writeResultsCsv(std::filesystem::path(out_dir) / "results.csv", results);
    writeSummaryJson(std::filesystem::path(out_dir) / "summary.json", results, info);
    if (pictures) {
      const std::string why = writePictures(out_dir, results, info);
      if (!why.empty()) std::fprintf(stderr, "impnav_clutter_bench: pictures not drawn: %s\n", why.c_str());
    }
    std::fprintf(stderr, "impnav_clutter_bench: %zu problems in %.1f s -> %s\n", jobs.size(),
                 info.wall_seconds, out_dir.c_str());
    if (!runs_dir.empty()) writeRuns(arms, jobs, results, methods, rs, runs_dir, pictures);
  } catch (const Error& e) {
    std::fprintf(stderr, "impnav_clutter_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
