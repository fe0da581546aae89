#include "impnav/io/run.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "impnav/core/error.hpp"
#include "impnav/io/interrupt.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/io/parse.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_rnea.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/model.hpp"
#include "impnav/sim/chain_simulate.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;

bool endsWith(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// The names an older impnav (without the marker) wrote into a run folder.
bool legacyRunFile(const std::string& name) {
  return name == "trajectory.csv" || name == "summary.json" || name == "plot.gp" ||
         name == "view.html" ||
         endsWith(name, ".png") || endsWith(name, ".svg");
}

// The files listed in dir's marker, or nullopt when it has none.
std::optional<std::set<std::string>> markerList(const fs::path& dir) {
  std::error_code ec;
  const fs::path marker = dir / kRunMarker;
  if (!fs::is_regular_file(fs::symlink_status(marker, ec))) return std::nullopt;
  std::ifstream in(marker, std::ios::binary);
  if (!in) return std::nullopt;
  std::set<std::string> names;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') names.insert(line);
  return names;
}

// Whether summary.json in `dir` is one impnav wrote for the scenario `name` (older versions).
bool legacySummaryOf(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  const fs::path file = dir / "summary.json";
  if (!fs::is_regular_file(fs::symlink_status(file, ec))) return false;
  if (fs::file_size(file, ec) > (64u << 20) || ec) return false;
  std::ifstream in(file, std::ios::binary);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  return j.is_object() && j.contains("scenario") && j["scenario"] == name && j.contains("steps") &&
         j.contains("reached");
}

// The entries of `dir` that a run of `name` did not write, or nullopt when `dir` is not
// recognisably an impnav run folder at all.
std::optional<std::vector<std::string>> foreignEntries(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  const std::optional<std::set<std::string>> listed = markerList(dir);
  if (!listed) {
    if (!legacySummaryOf(dir, name) ||
        !fs::is_regular_file(fs::symlink_status(dir / "trajectory.csv", ec)))
      return std::nullopt;
  }
  std::vector<std::string> foreign;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    const bool regular = fs::is_regular_file(it->symlink_status(ec));
    const bool ours = listed ? (n == kRunMarker || listed->count(n) > 0) : legacyRunFile(n);
    if (!regular || !ours) foreign.push_back(n);
  }
  if (ec) return std::nullopt;
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

// Whether `file` is `dir` or lies anywhere below it (symbolic links resolved).
bool within(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const fs::path f = fs::weakly_canonical(fs::absolute(file, ec), ec);
  const fs::path d = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  auto fi = f.begin();
  for (auto di = d.begin(); di != d.end(); ++di, ++fi) {
    if (di->empty()) continue;  // a trailing separator
    if (fi == f.end() || *fi != *di) return false;
  }
  return true;
}

std::string listOf(const std::vector<std::string>& names) {
  const std::size_t shown = std::min<std::size_t>(names.size(), 3);
  std::string s;
  for (std::size_t i = 0; i < shown; ++i) s += (i ? ", " : "") + printableExcerpt(names[i]);
  if (names.size() > shown) s += fmt::format(" and {} more", names.size() - shown);
  return s;
}

// Writes the marker into the (temporary) run folder: the regular files it holds.
void writeMarker(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  std::string text =
      "# An impnav run folder. `impnav run` replaces this folder with a new run of the scenario\n"
      "# of the same name only while it holds nothing but this file and the files listed below.\n";
  for (const std::string& n : names) text += n + "\n";
  writeFileAtomically(dir / kRunMarker, text);
}

// Removes a folder when the scope is left early (an exception: an error, an interrupt, no memory).
struct RemoveOnExit {
  fs::path dir;
  bool armed = true;
  ~RemoveOnExit() {
    std::error_code ec;
    if (armed) fs::remove_all(dir, ec);
  }
};

// Whether `dir` holds nothing but files an impnav run writes (its outputs, the marker, the
// atomic writer's hidden temporaries): a temporary or moved-aside run folder.
bool onlyImpnavFiles(const fs::path& dir) {
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string n = it->path().filename().string();
    if (!fs::is_regular_file(it->symlink_status(ec))) return false;
    const bool atomic_tmp = (n.size() > 1 && n[0] == '.' && n.find(".tmp-") != std::string::npos) ||
                            n == ".trajectory.csv.part";
    if (!(legacyRunFile(n) || n == kRunMarker || atomic_tmp)) return false;
  }
  return !ec;
}

bool processAlive(long pid) {
  if (pid <= 0 || pid > 0x7fffffffL) return false;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// The streaming trajectory.csv writer of a scenario's arm.
template <int N>
TrajectoryCsvWriter<N> trajectoryWriter(const Scenario<N>&, const fs::path& file) {
  return TrajectoryCsvWriter<N>(file);
}
ChainTrajectoryCsvWriter trajectoryWriter(const ChainScenario& sc, const fs::path& file) {
  return ChainTrajectoryCsvWriter(file, sc);
}

// The name of joint i of the scenario's arm ("" for a thesis arm, which has no velocity limits).
template <int N>
std::string jointName(const Scenario<N>&, int) {
  return {};
}
std::string jointName(const ChainScenario& sc, int i) {
  return i >= 0 && i < sc.dof() ? sc.chain->joints[static_cast<std::size_t>(i)].name : std::string();
}

template <class Sc>
RunOutcome runOne(const Sc& sc, const fs::path& out_root, const RunOptions& options) {
  const fs::path final_dir = out_root / sc.name;
  // Refused before anything is run or written.
  checkRunFolderReplaceable(final_dir, sc.name, options, sc.source);

  RunOutcome outcome;
  outcome.name = sc.name;
  outcome.dir = final_dir;
  // Everything goes into a hidden temporary folder first, which replaces DIR/<name> at the end:
  // an interrupted run leaves only the hidden folder, never a truncated file under a final name.
  std::error_code ec;
  fs::create_directories(out_root, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the output folder: {}", out_root.string(), ec.message()));
  outcome.notes = removeStaleTemporaries(out_root);
  const fs::path tmp_dir = out_root / fmt::format(".{}.tmp-{}", sc.name, ::getpid());
  fs::remove_all(tmp_dir, ec);
  fs::create_directories(tmp_dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create: {}", tmp_dir.string(), ec.message()));
  RemoveOnExit tmp_guard{tmp_dir};

  // The trajectory streams to its file as the run goes: memory does not grow with the length.
  RunMetrics m;
  {
    // Under a hidden name until it is complete, like every file the run writes.
    const fs::path partial = tmp_dir / ".trajectory.csv.part";
    auto csv = trajectoryWriter(sc, partial);
    SimOptions so;
    so.progress = options.progress;
    so.stop = options.stop;
    m = simulate(sc, csv, so);
    if (m.stopped)
      throw Interrupted(fmt::format(
          "the run of '{}' stopped at t = {:g} s of {:g} s; removed its temporary folder {}",
          printableExcerpt(sc.name), static_cast<double>(m.steps) * sc.dt, sc.duration,
          tmp_dir.string()));
    csv.close();
    fs::rename(partial, tmp_dir / "trajectory.csv", ec);
    if (ec) throw Error(fmt::format("{}: cannot rename into place: {}", partial.string(), ec.message()));
  }
  writeFileAtomically(tmp_dir / "summary.json", summaryJson(sc, m).dump(2) + "\n");
  if (options.plots && options.plot) options.plot(tmp_dir, final_dir);
  if (options.stop && options.stop())
    throw Interrupted(fmt::format("the run of '{}' was being written; removed its temporary "
                                  "folder {}", printableExcerpt(sc.name), tmp_dir.string()));
  writeMarker(tmp_dir);
  // Checked again: DIR/<name> may have changed while the run ran.
  checkRunFolderReplaceable(final_dir, sc.name, options, sc.source);
  // An earlier run of that name is moved aside (one atomic rename) before the new one moves in,
  // and deleted only then: deleting it in place would leave it half-deleted if killed meanwhile
  // (a later run restores it, removeStaleTemporaries).
  const fs::path old_dir = out_root / fmt::format(".{}.old-{}", sc.name, ::getpid());
  fs::remove_all(old_dir, ec);
  if (fs::exists(fs::symlink_status(final_dir, ec))) {
    fs::rename(final_dir, old_dir, ec);
    if (ec)
      throw Error(fmt::format("{}: cannot move the earlier run aside: {}", final_dir.string(),
                              ec.message()));
  }
  fs::rename(tmp_dir, final_dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot move the run into place: {}", final_dir.string(), ec.message()));
  tmp_guard.armed = false;
  fs::remove_all(old_dir, ec);

  outcome.status = m.status;
  if (m.error)
    outcome.error = fmt::format("step {}, t = {} s: {}", m.error->step, m.error->time, m.error->reason);
  outcome.reached = m.reached;
  outcome.time_to_reach = m.time_to_reach;
  outcome.final_error = m.final_error;
  outcome.joint_stop_steps = m.joint_stop_steps;
  outcome.max_joint_speed_ratio = m.max_joint_speed_ratio;
  outcome.max_joint_speed_joint = jointName(sc, m.max_joint_speed_joint);
  outcome.joint_speed_limit_steps = m.joint_speed_limit_steps;
  return outcome;
}

}  // namespace

void checkRunFolderReplaceable(const fs::path& final_dir, const std::string& name,
                               const RunOptions& options, const fs::path& scenario_source) {
  std::vector<fs::path> inputs = options.inputs;
  if (!scenario_source.empty()) inputs.push_back(scenario_source);
  for (const fs::path& in : inputs)
    if (within(in, final_dir))
      throw Error(fmt::format(
          "{}: the run of '{}' would replace this, and it holds {}, a scenario file being run; "
          "impnav never deletes its input: choose another --out or move the file",
          final_dir.string(), printableExcerpt(name), in.string()));
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(final_dir, ec);
  if (!fs::exists(st) || options.force) return;
  if (fs::is_directory(st)) {
    const std::optional<std::vector<std::string>> foreign = foreignEntries(final_dir, name);
    if (!foreign)
      throw Error(fmt::format(
          "{}: a folder that is not an earlier impnav run of '{}' (it has no {} marker); impnav "
          "run replaces only its own run folders: move it away, choose another --out, or give "
          "--force to replace it and everything in it",
          final_dir.string(), printableExcerpt(name), kRunMarker));
    if (!foreign->empty())
      throw Error(fmt::format(
          "{}: an earlier impnav run, but it also holds {} that impnav did not write; move {} "
          "away, or give --force to replace the folder with everything in it",
          final_dir.string(), listOf(*foreign), foreign->size() == 1 ? "it" : "them"));
    return;
  }
  const char* what = fs::is_symlink(st) ? "a symbolic link" : fs::is_regular_file(st) ? "a file" : "a special file";
  throw Error(fmt::format(
      "{}: exists and is {}, not an earlier impnav run; impnav run does not replace it: move it "
      "away, choose another --out, or give --force to replace it",
      final_dir.string(), what));
}

std::vector<std::string> removeStaleTemporaries(const fs::path& out_root) {
  std::vector<std::string> notes;
  std::error_code ec;
  std::vector<fs::path> entries;
  for (fs::directory_iterator it(out_root, ec), end; !ec && it != end; it.increment(ec))
    entries.push_back(it->path());
  std::sort(entries.begin(), entries.end());
  for (const fs::path& p : entries) {
    // .NAME.tmp-PID or .NAME.old-PID
    const std::string n = p.filename().string();
    const std::size_t dash = n.rfind('-');
    if (n.size() < 8 || n[0] != '.' || dash == std::string::npos || dash < 6) continue;
    const std::string kind = n.substr(dash - 4, 4);
    if (kind != ".tmp" && kind != ".old") continue;
    const std::string digits = n.substr(dash + 1);
    if (digits.empty() || digits.size() > 10 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
      continue;
    const long pid = std::stol(digits);
    const std::string name = n.substr(1, dash - 5);
    if (name.empty() || pid == static_cast<long>(::getpid()) || processAlive(pid)) continue;
    if (!fs::is_directory(fs::symlink_status(p, ec)) || !onlyImpnavFiles(p)) continue;
    const fs::path final_dir = out_root / name;
    if (kind == ".old" && !fs::exists(fs::symlink_status(final_dir, ec))) {
      fs::rename(p, final_dir, ec);
      if (!ec)
        notes.push_back(fmt::format("restored {}: an impnav run (process {}, no longer running) "
                                    "had moved it aside as {} and ended before replacing it",
                                    final_dir.string(), pid, p.string()));
      continue;
    }
    fs::remove_all(p, ec);
    if (!ec)
      notes.push_back(fmt::format("removed {}, left by an impnav run that ended without tidying up "
                                  "(process {} no longer runs)", p.string(), pid));
  }
  return notes;
}

namespace {

// The torques that hold the start pose against gravity, net of Coulomb friction, that exceed a
// joint's limit: "joint 2 needs 95 N m, its limit is 87 N m".
std::vector<std::string> shortOfGravity(const std::vector<double>& need,
                                        const std::vector<double>& limit) {
  std::vector<std::string> short_of;
  for (std::size_t i = 0; i < need.size(); ++i)
    if (need[i] > limit[i] * (1.0 + 1e-9))
      short_of.push_back(fmt::format("joint {} needs {:.3g} N m, its limit is {:g} N m", i + 1,
                                     need[i], limit[i]));
  return short_of;
}

template <int N>
std::vector<std::string> gravityShortfall(const Scenario<N>& sc) {
  // Holding still at the start needs |G_i(q0)| of joint i; Coulomb friction helps by c_i.
  const Vec<N> g = gravityTorque(buildModel(sc.arm), sc.start_q);
  std::vector<double> need, limit;
  for (int i = 0; i < N; ++i) {
    need.push_back(std::abs(g[i]) - sc.arm.coulomb[i]);
    limit.push_back(sc.arm.tau_max[i]);
  }
  return shortOfGravity(need, limit);
}

std::vector<std::string> gravityShortfall(const ChainScenario& sc) {
  const Chain& chain = *sc.chain;
  ChainData d = makeChainData(chain);
  chainKinematics(chain, d, sc.start_q);
  chainBias(chain, d, ChainVec::Zero(chain.dof));  // G(q0)
  std::vector<double> need, limit;
  for (int i = 0; i < chain.dof; ++i) {
    need.push_back(std::abs(d.bias[i]) - chain.joints[i].coulomb);
    limit.push_back(chain.joints[i].effort_limit);
  }
  return shortOfGravity(need, limit);
}

}  // namespace

std::vector<std::string> scenarioWarnings(const AnyScenario& scenario) {
  return std::visit(
      [](const auto& sc) {
        std::vector<std::string> out;
        const std::vector<std::string> short_of = gravityShortfall(sc);
        if (!short_of.empty())
          out.push_back(fmt::format(
              "robot.torque_limits cannot hold the start pose against gravity ({}): the arm "
              "will sag{}",
              fmt::join(short_of, "; "),
              sc.joint_stops ? " until its joints rest on their stops (the joint limits)"
                             : ", and robot.joint_stops is false: its joints may pass their limits"));
        return out;
      },
      scenario);
}

RunOutcome runScenario(const AnyScenario& scenario, const fs::path& out_root,
                       const RunOptions& options) {
  return std::visit([&](const auto& sc) { return runOne(sc, out_root, options); }, scenario);
}

}  // namespace impnav
