// The 3-D view of a run: RUN_DIR/view.html, one self-contained page (docs/report.md, "The 3-D
// view") drawn by three.js in the browser, straight from disk.
//
// The page is the viewer script (view/dist/viewer.js: three.js and view/src/viewer.js bundled by
// `npm run build` in view/) inlined next to the run's data, which are read from the run folder
// alone: trajectory.csv (docs/outputs.md) and, when there, summary.json (robot, obstacles,
// repulsion range, outcome). A thesis arm (planar2, elbow3) is drawn as its chain of joint
// points, computed per frame with the model's forward kinematics (model/kinematics.hpp) from the
// recorded joint angles; an arm from a file (robot: {model: panda|ur5e} or {file: ...}) as its
// collision shapes (model/chain_shapes.hpp), each body's pose computed per frame with the chain's
// kinematics (model/chain_kinematics.hpp) from the file summary.json names (robot_file, tool).
//
// Strict like the plots: a missing folder or trajectory.csv, a garbled row, an unknown robot, a
// robot_file that cannot be read or joint angles that do not give the recorded tool points throw
// impnav::Error("FILE[:LINE]: reason"), and nothing is written.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace impnav {

struct ViewOptions {
  std::filesystem::path viewer_script;  // the bundled viewer (view/dist/viewer.js)
  double frame_interval = 0.02;         // smallest time between two kept frames [s]
  std::size_t max_frames = 5000;        // at most this many frames (longer runs: wider spacing)
};

// The decimation: indices of the rows kept from the times `t` [s] (non-decreasing): the first
// and the last row always, and in between a row whenever at least `interval` has passed since
// the last one kept; `interval` widens to (t_end - t_0) / (max_frames - 1) for long runs, so at
// most max_frames rows are kept (max_frames >= 2).
std::vector<std::size_t> decimateRows(const std::vector<double>& t, double interval,
                                      std::size_t max_frames);

// The run's data as the page reads them (the format of view/src/viewer.js, "format": 1): the
// kept frames' times, chain points, targets, clearances, modes and closest-point pairs (and the
// tool's and the target's orientations when trajectory.csv has quat_* columns), the
// obstacles as a shape list ({"type": "sphere", "center", "radius", "velocity"?}, ...), the start
// and the outcome; for an arm from a file also its collision shapes in their body frames
// ("links"), the bodies that carry them ("link_bodies") and their poses per frame ("body_pose":
// [x, y, z, qw, qx, qy, qz] each), the pairs then being every link shape's closest points to every
// obstacle within the repulsion range (geometry::signedDistance). Reads RUN_DIR/trajectory.csv
// and RUN_DIR/summary.json (optional for the thesis arms; an arm from a file needs it).
struct ViewData {
  nlohmann::ordered_json json;
  std::size_t rows = 0;    // data rows of trajectory.csv
  std::size_t frames = 0;  // kept
  int points = 0;          // chain points per frame (base, joints, tool point)
  int links = 0;           // collision shapes drawn (arms from files; 0 for the thesis arms)
};
ViewData loadViewData(const std::filesystem::path& run_dir, const ViewOptions& options = {});

// The page: `script` (the viewer bundle) and the data inlined. Every '<' of the JSON is written
// as \u003c so that no text of the run (a description with "</script>") can close its element.
// Throws impnav::Error if the script itself contains "</script".
std::string viewHtml(const ViewData& data, const std::string& script);

struct ViewResult {
  std::filesystem::path file;  // RUN_DIR/view.html
  std::size_t rows = 0, frames = 0;
  std::uintmax_t bytes = 0;
};

// Writes RUN_DIR/view.html (atomically). Throws impnav::Error when the folder, its files or the
// viewer script cannot be read.
ViewResult writeView(const std::filesystem::path& run_dir, const ViewOptions& options);

}  // namespace impnav
