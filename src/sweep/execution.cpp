// Running a sweep's runs (Sweep::run): each run's scenario built, parsed like a file and
// simulated, on threads() threads; a run's outcome is a pure function of its scenario.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "parallel.hpp"
#include "plan.hpp"
#include "spec_reader.hpp"
#include "yaml_text.hpp"

namespace impnav {
namespace {

using sweep_detail::armOf;
using sweep_detail::dumpYaml;
using sweep_detail::scenarioProblem;

constexpr int kStuckSamples = 40;  // records per stuck window (sweeps without --keep-runs)

double processCpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The steps the stuck test looks at: every `stride`-th and the last. Without --keep-runs exactly
// these are recorded; with it (every step recorded) the test sees the same ones, so runs.csv does
// not depend on --keep-runs.
int stuckStride(const StuckCriterion& c, double dt) {
  return static_cast<int>(std::clamp(std::floor(c.window / kStuckSamples / dt), 1.0, 1e9));
}

// Records of either loop: StepRecord<N> or ChainStepRecord (fields t and x).
template <class Record>
bool stuckAtEnd(const std::vector<Record>& records, const StuckCriterion& c, double dt) {
  if (records.empty()) return false;
  const Record& last = records.back();
  if (last.t < c.window) return false;
  const long stride = stuckStride(c, dt);
  for (auto it = records.rbegin(); it != records.rend() && it->t >= last.t - c.window - 1e-12;
       ++it) {
    if (it != records.rbegin() && std::lround(it->t / dt) % stride != 0) continue;
    if ((it->x - last.x).norm() > c.distance) return false;
  }
  return true;
}

// The run folder of a kept run (--keep-runs).
void keepRun(const std::filesystem::path& dir, const std::string& trajectory,
             const nlohmann::ordered_json& summary) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create: {}", dir.string(), ec.message()));
  writeFileAtomically(dir / "trajectory.csv", trajectory);
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
}

// Simulates one run of either kind of arm (Scenario<N> or ChainScenario) into `out`.
template <class S>
void runOne(const S& given, const StuckCriterion& stuck,
            const std::optional<std::filesystem::path>& keep, SweepOutcome& out) {
  S sc = given;
  if (!keep) sc.record_every = stuckStride(stuck, sc.dt);
  const auto result = simulate(sc);
  out.metrics = result.metrics;
  out.status = result.metrics.status;
  if (result.metrics.error)
    out.error = fmt::format("step {}, t = {} s: {}", result.metrics.error->step,
                            result.metrics.error->time, result.metrics.error->reason);
  out.stuck = out.status == 0 && !out.metrics.reached && stuckAtEnd(result.records, stuck, sc.dt);
  out.obstacles = static_cast<int>(sc.obstacles.size());
  out.start = std::vector<double>(sc.start_x.data(), sc.start_x.data() + sc.start_x.size());
  out.target = std::vector<double>(sc.target.position.data(),
                                   sc.target.position.data() + sc.target.position.size());
  if (keep) keepRun(*keep / sc.name, trajectoryCsv(result), summaryJson(sc, result));
}

}  // namespace

namespace {

// What each worker thread keeps: its own trees (yaml-cpp nodes are not shared across threads).
struct RunContext {
  YAML::Node base;
  std::vector<YAML::Node> overlays;
};

// Builds, parses and simulates run `i` into `out`.
void runAt(const Sweep::Impl& p, RunContext& ctx, std::size_t i, SweepOutcome& out) {
  const std::string origin = p.runOrigin(i);
  std::optional<AnyScenario> sc;
  try {
    sc = parseScenario(dumpYaml(p.build(ctx.base, ctx.overlays, i)), origin);
    if (armOf(*sc).name != p.arm)
      throw Error("robot.model: a sweep runs one arm; this run's is another");
  } catch (const Error& e) {
    out.status = 2;
    out.error = scenarioProblem(e);
    return;
  } catch (const YAML::Exception& e) {
    out.status = 2;
    out.error = fmt::format("cannot build the scenario: {}", e.what());
    return;
  }
  try {
    std::visit([&](const auto& s) { runOne(s, p.stuck, p.keep_runs_dir, out); }, *sc);
  } catch (const Error&) {
    throw;  // writing a kept run failed: the sweep cannot do what was asked
  } catch (const std::exception& e) {
    out.status = 3;
    out.error = fmt::format("the run failed: {}", e.what());
  }
}

}  // namespace

SweepResult Sweep::Impl::stream(const RunSink& sink, const SweepControl& control) const {
  SweepResult res;
  res.threads = threads;
  res.variant_stats.resize(V());
  std::vector<SweepTally> tallies(V());
  SweepTally all;
  const std::size_t per_variant = G() * R() * S();
  // Results wait at most this far behind the first unfinished run (bounded memory).
  const std::size_t window = std::max<std::size_t>(256, 64 * static_cast<std::size_t>(threads));
  const auto stop = [&] { return control.stop && control.stop(); };
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = processCpuSeconds();
  for (std::size_t v = 0; v < V() && !res.interrupted; ++v) {  // one phase per variant, timed
    const auto tv = std::chrono::steady_clock::now();
    const double cv = processCpuSeconds();
    const std::size_t begin = v * per_variant, end = begin + per_variant;
    res.finished = sweep_detail::orderedParallelFor<SweepOutcome>(
        begin, end, threads, window,
        [&] { return RunContext{YAML::Load(base_yaml), loadOverlays()}; },
        [&](RunContext& ctx, std::size_t i, SweepOutcome& out) { runAt(*this, ctx, i, out); },
        [&](std::size_t i, const SweepOutcome& out) {
          all.add(out);
          tallies[v].add(out);
          if (out.status == 2 && !res.first_invalid) {
            res.first_invalid = i;
            res.first_invalid_error = out.error;
          }
          if (sink) sink(i, out);
        },
        stop,
        [&](std::size_t done) {
          if (control.progress) control.progress(begin + done, runs());
        });
    res.interrupted = res.finished < end;
    res.variant_wall_s.push_back(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - tv).count());
    res.variant_cpu_s.push_back(processCpuSeconds() - cv);
  }
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.cpu_s = processCpuSeconds() - c0;
  res.stats = all.stats();
  for (std::size_t v = 0; v < V(); ++v) res.variant_stats[v] = tallies[v].stats();
  return res;
}

SweepResult Sweep::run(const SweepControl& control) const {
  std::vector<SweepOutcome> outcomes;
  SweepResult res = impl_->stream(
      [&](std::size_t, const SweepOutcome& o) { outcomes.push_back(o); }, control);
  res.outcomes = std::move(outcomes);
  return res;
}

SweepResult Sweep::run(const std::function<void(std::size_t, std::size_t)>& progress) const {
  SweepControl control;
  control.progress = progress;
  return run(control);
}

}  // namespace impnav
