#include "impnav/io/run.hpp"

#include <unistd.h>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/outputs.hpp"
#include "impnav/sim/simulate.hpp"

namespace impnav {
namespace {

template <int N>
RunOutcome runOne(const Scenario<N>& sc, const std::filesystem::path& out_root,
                  const RunOptions& options) {
  namespace fs = std::filesystem;
  const SimResult<N> result = simulate(sc, options.progress);

  // Everything goes into a hidden temporary folder first, which replaces DIR/<name> at the end:
  // an interrupted run leaves only the hidden folder, never a truncated file under a final name.
  std::error_code ec;
  fs::create_directories(out_root, ec);
  if (ec) throw Error(fmt::format("{}: cannot create the output folder: {}", out_root.string(), ec.message()));
  const fs::path final_dir = out_root / sc.name;
  const fs::path tmp_dir = out_root / fmt::format(".{}.tmp-{}", sc.name, ::getpid());
  fs::remove_all(tmp_dir, ec);
  fs::create_directories(tmp_dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot create: {}", tmp_dir.string(), ec.message()));
  writeFileAtomically(tmp_dir / "trajectory.csv", trajectoryCsv(result));
  writeFileAtomically(tmp_dir / "summary.json", summaryJson(sc, result).dump(2) + "\n");
  if (options.plots && options.plot) options.plot(tmp_dir, final_dir);
  // An earlier run of that name is moved aside (one atomic rename) before the new one moves in,
  // and deleted only then: deleting it in place would leave it half-deleted if killed meanwhile.
  const fs::path old_dir = out_root / fmt::format(".{}.old-{}", sc.name, ::getpid());
  fs::remove_all(old_dir, ec);
  if (fs::exists(final_dir, ec)) {
    fs::rename(final_dir, old_dir, ec);
    if (ec)
      throw Error(fmt::format("{}: cannot move the earlier run aside: {}", final_dir.string(),
                              ec.message()));
  }
  fs::rename(tmp_dir, final_dir, ec);
  if (ec) throw Error(fmt::format("{}: cannot move the run into place: {}", final_dir.string(), ec.message()));
  fs::remove_all(old_dir, ec);

  RunOutcome outcome;
  outcome.name = sc.name;
  outcome.dir = final_dir;
  outcome.status = result.metrics.status;
  if (result.metrics.error)
    outcome.error = fmt::format("step {}, t = {} s: {}", result.metrics.error->step,
                                result.metrics.error->time, result.metrics.error->reason);
  return outcome;
}

}  // namespace

RunOutcome runScenario(const AnyScenario& scenario, const std::filesystem::path& out_root,
                       const RunOptions& options) {
  return std::visit([&](const auto& sc) { return runOne(sc, out_root, options); }, scenario);
}

}  // namespace impnav
