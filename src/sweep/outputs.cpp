// A sweep's output files: runs.csv, aggregate.json, scenes.json (docs/sweeps.md).
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <span>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/atomic_file.hpp"
#include "plan.hpp"
#include "yaml_text.hpp"

namespace impnav {
namespace {

using sweep_detail::num;

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

nlohmann::ordered_json optJson(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

void statsJson(nlohmann::ordered_json& j, const SweepStats& s) {
  j["runs"] = s.runs;
  j["valid_runs"] = s.valid;
  j["invalid_runs"] = s.invalid;
  j["failed_runs"] = s.failed;
  j["success_rate"] = optJson(s.success_rate);
  j["collision_rate"] = optJson(s.collision_rate);
  j["trap_rate"] = optJson(s.trap_rate);
  j["trap_detected_rate"] = optJson(s.trap_detected_rate);
  j["stuck_rate"] = optJson(s.stuck_rate);
  j["reached_rate"] = optJson(s.reached_rate);
  j["timeout_rate"] = optJson(s.timeout_rate);
  j["failure_rate"] = optJson(s.failure_rate);
  j["mean_time_to_reach"] = optJson(s.mean_time_to_reach);
  j["mean_time_to_success"] = optJson(s.mean_time_to_success);
  j["mean_min_clearance"] = optJson(s.mean_min_clearance);
  j["steps"] = s.steps;
  j["run_seconds"] = s.run_seconds;
}

nlohmann::ordered_json definitionsJson() {
  return {
      {"success", "ran to its end, reached the target (within tolerance to the end) and "
                  "min_clearance >= 0"},
      {"collided", "min_clearance < 0: the tool point entered an obstacle"},
      {"trap", "trap_detected (the controller's trap detector fired), or stuck: not reached "
               "and the tool within stuck.distance of its final point over the last "
               "stuck.window seconds"},
      {"timeout", "ran to its end, not reached, not stuck (still moving)"},
      {"rates", "over the valid runs (status 0 or 3); invalid runs (status 2) are not run"},
      {"mean_time_to_reach", "mean time_to_reach over the runs that reached, collided or not"},
      {"episodes_per_second", "simulated runs / wall time of their phase, on `threads` threads"},
      {"cpu_time_s", "CPU time of the whole process during the phase (all threads; scenario "
                     "building and parsing included)"}};
}

// One variant's entry of aggregate.json: its rates, and the wall and CPU time of its phase.
nlohmann::ordered_json variantJson(const SweepStats& s, double wall, double cpu) {
  nlohmann::ordered_json vj;
  statsJson(vj, s);
  vj["wall_time_s"] = wall;
  vj["cpu_time_s"] = cpu;
  vj["episodes_per_second"] = wall > 0.0 ? static_cast<double>(s.valid) / wall : 0.0;
  vj["steps_per_second"] = wall > 0.0 ? static_cast<double>(s.steps) / wall : 0.0;
  vj["cpu_us_per_step"] = s.steps > 0 ? 1e6 * cpu / static_cast<double>(s.steps) : 0.0;
  return vj;
}

}  // namespace

std::string Sweep::Impl::runsCsvHeader() const {
  static constexpr const char* kAxis[3] = {"x", "y", "z"};
  fmt::memory_buffer buf;
  auto out = std::back_inserter(buf);
  fmt::format_to(out, "run,variant,grid,sample,scene");
  for (const std::string& c : columns) fmt::format_to(out, ",{}", csvField(c));
  fmt::format_to(out, ",obstacles");
  for (int i = 0; i < dof; ++i) fmt::format_to(out, ",start_{}", kAxis[i]);
  for (int i = 0; i < dof; ++i) fmt::format_to(out, ",target_{}", kAxis[i]);
  fmt::format_to(out, ",status,error,success,reached,time_to_reach,final_error,min_clearance,"
                      "collided,trap,trap_detected,stuck,navigation_time,max_path_deviation,"
                      "path_length,torque_limit_exceeded,max_joint_limit_excursion,steps");
  fmt::format_to(out, "{}\n",
                 chain ? ",final_rotation_error,max_joint_speed_ratio,joint_speed_limit_steps" : "");
  return fmt::to_string(buf);
}

void Sweep::Impl::appendRunsCsvRow(fmt::memory_buffer& buf, std::size_t i,
                                   const SweepOutcome& o) const {
  auto out = std::back_inserter(buf);
  auto opt = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
  auto flag = [](bool b) { return b ? "true" : "false"; };
  const Index ix = split(i);
  fmt::format_to(out, "{},{},{},{},{}", i, variant_names[ix.v],
                 has_grid ? std::to_string(ix.g) : "", has_random ? std::to_string(ix.r) : "",
                 has_scenes ? std::to_string(ix.s) : "");
  for (const std::string& c : parameterValues(i)) fmt::format_to(out, ",{}", csvField(c));
  const bool ran = o.status != 2;
  fmt::format_to(out, ",{}", ran ? std::to_string(o.obstacles) : "");
  for (int k = 0; k < 2 * dof; ++k) {
    const std::vector<double>& v = k < dof ? o.start : o.target;
    const auto c = static_cast<std::size_t>(k % dof);
    fmt::format_to(out, ",{}", ran && c < v.size() ? num(v[c]) : "");
  }
  fmt::format_to(out, ",{},{}", o.status, csvField(o.error));
  if (!ran) {
    fmt::format_to(out, ",,,,,,,,,,,,,,,{}\n", chain ? ",,," : "");
    return;
  }
  const RunMetrics& m = o.metrics;
  fmt::format_to(out, ",{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}", flag(sweepSucceeded(o)),
                 flag(m.reached), opt(m.time_to_reach), num(m.final_error), opt(m.min_clearance),
                 flag(sweepCollided(o)), flag(sweepTrapped(o)), flag(m.trap_detected),
                 flag(o.stuck && !m.reached), num(m.navigation_time), opt(m.max_path_deviation),
                 num(m.path_length), flag(m.torque_limit_exceeded),
                 num(m.max_joint_limit_excursion), m.steps);
  // Arms from files: the pose's rotation error (empty without target.orientation).
  // And the joint speeds against the file's velocity limits (empty without limits, or not run).
  if (chain)
    fmt::format_to(out, ",{},{},{}", opt(m.final_rotation_error), opt(m.max_joint_speed_ratio),
                   m.max_joint_speed_ratio ? fmt::format("{}", m.joint_speed_limit_steps) : "");
  fmt::format_to(out, "\n");
}

std::string Sweep::runsCsv(const SweepResult& result) const {
  const Impl& p = *impl_;
  fmt::memory_buffer buf;
  const std::string header = p.runsCsvHeader();
  buf.append(header.data(), header.data() + header.size());
  for (std::size_t i = 0; i < result.outcomes.size(); ++i)
    p.appendRunsCsvRow(buf, i, result.outcomes[i]);
  return fmt::to_string(buf);
}

std::string Sweep::aggregateJson(const SweepResult& result) const {
  const Impl& p = *impl_;
  nlohmann::ordered_json j;
  j["spec"] = p.origin;
  j["name"] = p.name;
  j["description"] = p.description;
  j["seed"] = p.seed;
  j["threads"] = result.threads;
  if (result.interrupted) {  // stopped early: these are the runs before the first that did not run
    j["partial"] = true;
    j["planned_runs"] = p.runs();
  }
  const SweepStats& all = result.stats;
  statsJson(j, all);
  j["plan_time_s"] = p.plan_s;
  j["wall_time_s"] = result.wall_s;
  j["cpu_time_s"] = result.cpu_s;
  const auto simulated = static_cast<double>(all.valid);
  j["episodes_per_second"] = result.wall_s > 0.0 ? simulated / result.wall_s : 0.0;
  j["steps_per_second"] =
      result.wall_s > 0.0 ? static_cast<double>(all.steps) / result.wall_s : 0.0;
  j["cpu_us_per_step"] =
      all.steps > 0 ? 1e6 * result.cpu_s / static_cast<double>(all.steps) : 0.0;
  j["grid_points"] = p.G();
  j["samples"] = p.R();
  j["scenes"] = p.scenes.size();
  j["variant_count"] = p.V();
  j["scene_margin"] =
      p.has_scenes ? nlohmann::ordered_json(p.margin) : nlohmann::ordered_json(nullptr);
  j["stuck"] = {{"window", p.stuck.window}, {"distance", p.stuck.distance}};
  j["definitions"] = definitionsJson();
  nlohmann::ordered_json variants = nlohmann::ordered_json::object();
  for (std::size_t v = 0; v < p.V(); ++v) {
    const double wall = v < result.variant_wall_s.size() ? result.variant_wall_s[v] : 0.0;
    const double cpu = v < result.variant_cpu_s.size() ? result.variant_cpu_s[v] : 0.0;
    const SweepStats none;
    variants[p.variant_names[v]] =
        variantJson(v < result.variant_stats.size() ? result.variant_stats[v] : none, wall, cpu);
  }
  j["variants"] = variants;
  return j.dump(2) + "\n";
}

std::string Sweep::scenesJson() const {
  const Impl& p = *impl_;
  // One scene per line: a thousand scenes stay readable and diffable.
  std::string out = fmt::format("{{\n\"spec\": {},\n\"seed\": {},\n\"margin\": {},\n\"scenes\": [",
                                nlohmann::ordered_json(p.origin).dump(), p.seed, num(p.margin));
  for (std::size_t i = 0; i < p.scenes.size(); ++i) {
    const SweepScene& s = p.scenes[i];
    nlohmann::ordered_json obs = nlohmann::ordered_json::array();
    for (const SweepScene::Ball& b : s.obstacles)
      obs.push_back({{"center", b.center}, {"radius", b.radius}});
    const nlohmann::ordered_json j = {{"scene", i}, {"start", s.start}, {"target", s.target},
                                      {"obstacles", obs}, {"attempts", s.attempts}};
    out += (i ? ",\n  " : "\n  ") + j.dump();
  }
  return out + "\n]\n}\n";
}

void Sweep::write(const SweepResult& result, const std::filesystem::path& dir) const {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw Error(fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message()));
  writeFileAtomically(dir / "runs.csv", runsCsv(result));
  if (impl_->has_scenes) writeFileAtomically(dir / "scenes.json", scenesJson());
  writeFileAtomically(dir / "aggregate.json", aggregateJson(result));
}

namespace {

// runs.csv as it is streamed: rows go to DIR/.runs.csv.tmp-PID, which becomes DIR/runs.csv in one
// rename at the end (a reader never sees a half-written runs.csv under its name); dropped, and
// the temporary file removed, when the sweep fails.
class RunsCsvStream {
 public:
  explicit RunsCsvStream(const std::filesystem::path& file)
      : file_(file),
        tmp_(file.parent_path() / fmt::format(".{}.tmp-{}", file.filename().string(), ::getpid())) {
    out_ = std::fopen(tmp_.c_str(), "wb");
    if (!out_) throw Error(fmt::format("{}: cannot write: {}", tmp_.string(), std::strerror(errno)));
  }
  RunsCsvStream(const RunsCsvStream&) = delete;
  RunsCsvStream& operator=(const RunsCsvStream&) = delete;
  ~RunsCsvStream() {
    if (!out_) return;
    std::fclose(out_);
    std::error_code ec;
    std::filesystem::remove(tmp_, ec);
  }
  void write(const char* data, std::size_t n) {
    if (std::fwrite(data, 1, n, out_) != n)
      throw Error(fmt::format("{}: cannot write: {}", tmp_.string(), std::strerror(errno)));
  }
  void commit() {
    const bool ok = std::fflush(out_) == 0 && ::fsync(::fileno(out_)) == 0;
    const int err = errno;
    std::fclose(out_);
    out_ = nullptr;
    std::error_code ec;
    if (ok) std::filesystem::rename(tmp_, file_, ec);
    if (!ok || ec) {
      std::filesystem::remove(tmp_, ec);
      throw Error(fmt::format("{}: cannot write: {}", file_.string(),
                              ok ? ec.message() : std::strerror(err)));
    }
  }

 private:
  std::filesystem::path file_, tmp_;
  std::FILE* out_ = nullptr;
};

}  // namespace

SweepResult Sweep::runInto(const std::filesystem::path& dir, const SweepControl& control) const {
  const Impl& p = *impl_;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw Error(fmt::format("{}: cannot create the output folder: {}", dir.string(), ec.message()));
  RunsCsvStream csv(dir / "runs.csv");
  const std::string header = p.runsCsvHeader();
  csv.write(header.data(), header.size());
  fmt::memory_buffer buf;
  const SweepResult result = p.stream(
      [&](std::size_t i, const SweepOutcome& o) {
        p.appendRunsCsvRow(buf, i, o);
        if (buf.size() < (1u << 16)) return;
        csv.write(buf.data(), buf.size());
        buf.clear();
      },
      control);
  csv.write(buf.data(), buf.size());
  csv.commit();
  if (p.has_scenes) writeFileAtomically(dir / "scenes.json", scenesJson());
  writeFileAtomically(dir / "aggregate.json", aggregateJson(result));
  return result;
}

std::uintmax_t Sweep::expectedRunsCsvBytes() const {
  const Impl& p = *impl_;
  SweepOutcome typical;  // every number 17 characters wide, as most doubles print
  const double x = 0.12345678901234567;
  typical.metrics.reached = true;
  typical.metrics.time_to_reach = typical.metrics.min_clearance = x;
  typical.metrics.max_path_deviation = x;
  typical.metrics.final_error = typical.metrics.navigation_time = typical.metrics.path_length = x;
  typical.metrics.max_joint_limit_excursion = x;
  typical.metrics.final_rotation_error = x;  // a column of arms from files only
  typical.metrics.steps = 12345;
  typical.obstacles = 3;
  typical.start = typical.target = std::vector<double>(static_cast<std::size_t>(p.dof), x);
  fmt::memory_buffer row;
  p.appendRunsCsvRow(row, p.runs() > 0 ? p.runs() - 1 : 0, typical);
  return p.runsCsvHeader().size() + static_cast<std::uintmax_t>(row.size()) * p.runs();
}

}  // namespace impnav
