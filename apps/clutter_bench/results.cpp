#include "results.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "impnav/report/plot.hpp"

namespace impnav::clutter {
namespace {

double quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

struct Group {
  int problems = 0, success = 0, traps = 0;
  std::map<std::string, int> failures;
  std::vector<double> reach, compute, per_step;
};

}  // namespace

void writeResultsCsv(const std::filesystem::path& file, const std::vector<ProblemResult>& results) {
  std::string s =
      "arm,family,index,seed,method,success,failure,reached,collided,joint_limit,final_error_m,"
      "fcl_clearance_m,fcl_self_clearance_m,time_to_reach_s,end_time_s,work,path_length_rad,"
      "trap_detected,navigation_s,compute_s,per_step_us\n";
  for (const ProblemResult& r : results) {
    const bench::BenchProblem& p = r.problem;
    if (!p.valid) {
      s += fmt::format("{},{},{},{},none,0,no_problem,0,0,0,,,,,,,,,,,\n", p.arm,
                       bench::toString(p.family), p.index, p.seed);
      continue;
    }
    for (const MethodResult& m : r.methods)
      s += fmt::format("{},{},{},{},{},{:d},{},{:d},{:d},{:d},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{:.6g},{:d},{:.6g},{:.6g},{:.4g}\n",
                       p.arm, bench::toString(p.family), p.index, p.seed, m.method, m.success,
                       m.failure, m.reached, m.collided, m.joint_limit, m.final_error, m.clearance,
                       m.self_clearance, m.time_to_reach, m.end_time, m.work, m.path_length,
                       m.trap_detected, m.navigation_s, m.compute_seconds, m.per_step_us);
  }
  writeFileAtomically(file, s);
}

void writeSummaryJson(const std::filesystem::path& file, const std::vector<ProblemResult>& results,
                      const RunInfo& info) {
  using nlohmann::ordered_json;
  std::map<std::string, Group> groups;  // "arm/family/method"
  std::map<std::string, Group> totals;  // "method"
  int valid = 0, invalid = 0;
  for (const ProblemResult& r : results) {
    if (!r.problem.valid) {
      ++invalid;
      continue;
    }
    ++valid;
    for (const MethodResult& m : r.methods) {
      for (Group* g : {&groups[r.problem.arm + "/" + bench::toString(r.problem.family) + "/" + m.method],
                       &totals[m.method]}) {
        ++g->problems;
        g->success += m.success;
        g->traps += m.trap_detected;
        if (!m.success) ++g->failures[m.failure];
        if (m.success) g->reach.push_back(m.time_to_reach);
        g->compute.push_back(m.compute_seconds);
        if (m.per_step_us > 0.0) g->per_step.push_back(m.per_step_us);
      }
    }
  }
  auto groupJson = [](const Group& g) {
    ordered_json j;
    j["problems"] = g.problems;
    j["success"] = g.success;
    j["success_rate"] = g.problems ? static_cast<double>(g.success) / g.problems : 0.0;
    j["failures"] = g.failures;
    j["traps_detected"] = g.traps;
    j["time_to_reach_median_s"] = quantile(g.reach, 0.5);
    j["compute_median_s"] = quantile(g.compute, 0.5);
    j["compute_p90_s"] = quantile(g.compute, 0.9);
    j["per_step_median_us"] = quantile(g.per_step, 0.5);
    return j;
  };
  ordered_json j;
  j["command"] = info.command;
  j["threads"] = info.threads;
  j["wall_seconds"] = info.wall_seconds;
  j["problems"] = valid;
  j["problems_not_made"] = invalid;
  j["methods"] = info.methods;
  j["settings"] = ordered_json::parse(info.settings_json);
  ordered_json g = ordered_json::array();
  for (const auto& [key, grp] : groups) {
    ordered_json e;
    const auto a = key.find('/'), b = key.rfind('/');
    e["arm"] = key.substr(0, a);
    e["family"] = key.substr(a + 1, b - a - 1);
    e["method"] = key.substr(b + 1);
    e.update(groupJson(grp));
    g.push_back(e);
  }
  j["groups"] = g;
  ordered_json t;
  for (const auto& [method, grp] : totals) t[method] = groupJson(grp);
  j["by_method"] = t;
  writeFileAtomically(file, j.dump(2) + "\n");
}

std::string writePictures(const std::filesystem::path& dir, const std::vector<ProblemResult>& results,
                          const RunInfo& info) {
  // success per family and method, one data file per arm
  std::map<std::string, std::map<std::string, std::map<std::string, std::pair<int, int>>>> rate;
  std::map<std::string, std::vector<double>> compute, reach;
  for (const ProblemResult& r : results) {
    if (!r.problem.valid) continue;
    for (const MethodResult& m : r.methods) {
      auto& c = rate[r.problem.arm][bench::toString(r.problem.family)][m.method];
      ++c.first;
      c.second += m.success;
      compute[m.method].push_back(std::max(m.compute_seconds, 1e-6));
      if (m.success) reach[m.method].push_back(m.time_to_reach);
    }
  }
  std::string script =
      "set terminal pngcairo size 1200,460 font 'sans,10' noenhanced\nset output 'success.png'\n"
      "set multiplot layout 1," + std::to_string(std::max<std::size_t>(rate.size(), 1)) + "\n"
      "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.85 border -1\n"
      "set yrange [0:100]\nset ylabel 'success [%]'\nset key top right font 'sans,8'\nset grid ytics\n";
  for (const auto& [arm, fam] : rate) {
    std::string data = "family";
    for (const std::string& m : info.methods) data += " " + m;
    data += "\n";
    for (const auto& [f, ms] : fam) {
      data += f;
      for (const std::string& m : info.methods) {
        const auto it = ms.find(m);
        const double pct = it == ms.end() || it->second.first == 0
                               ? 0.0 : 100.0 * it->second.second / it->second.first;
        data += fmt::format(" {:.2f}", pct);
      }
      data += "\n";
    }
    writeFileAtomically(dir / ("success_" + arm + ".dat"), data);
    script += fmt::format("set title '{}: success per family and method'\n"
                          "plot for [c=2:{}] 'success_{}.dat' using c:xtic(1) title columnheader(c)\n",
                          arm, 1 + info.methods.size(), arm);
  }
  script += "unset multiplot\n";
  // distributions: compute per problem and time to reach, as cumulative fractions
  std::string t =
      "set terminal pngcairo size 1200,460 font 'sans,10' noenhanced\nset output 'times.png'\nset multiplot layout 1,2\n"
      "set key bottom right font 'sans,8'\nset grid\nset ylabel 'fraction of problems'\nset yrange [0:1]\n"
      "set logscale x\nset xlabel 'compute per problem [s] (controller: its steps; planner: planning)'\n"
      "set title 'compute time per problem (all problems)'\nplot ";
  std::string t2 = "unset logscale x\nset xlabel 'time to reach [s] (planner: its path at the joint speed limits)'\n"
                   "set title 'time to reach (successful problems)'\nplot ";
  bool first = true;
  for (const std::string& m : info.methods) {
    std::vector<double> c = compute[m], r = reach[m];
    std::sort(c.begin(), c.end());
    std::sort(r.begin(), r.end());
    std::string dc, dr;
    for (std::size_t i = 0; i < c.size(); ++i)
      dc += fmt::format("{:.6g} {:.6g}\n", c[i], (static_cast<double>(i) + 1.0) / static_cast<double>(c.size()));
    for (std::size_t i = 0; i < r.size(); ++i)
      dr += fmt::format("{:.6g} {:.6g}\n", r[i], (static_cast<double>(i) + 1.0) / static_cast<double>(c.size()));
    if (dc.empty()) dc = "1e-6 0\n";
    if (dr.empty()) dr = "0 0\n";
    writeFileAtomically(dir / ("compute_" + m + ".dat"), dc);
    writeFileAtomically(dir / ("reach_" + m + ".dat"), dr);
    t += (first ? "" : ", ") + fmt::format("'compute_{}.dat' using 1:2 with steps lw 2 title '{}'", m, m);
    t2 += (first ? "" : ", ") + fmt::format("'reach_{}.dat' using 1:2 with steps lw 2 title '{}'", m, m);
    first = false;
  }
  t += "\n" + t2 + "\nunset multiplot\n";
  writeFileAtomically(dir / "success.gp", script);
  writeFileAtomically(dir / "times.gp", t);
  try {
    runGnuplot(dir / "success.gp", dir);
    runGnuplot(dir / "times.gp", dir);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace impnav::clutter
