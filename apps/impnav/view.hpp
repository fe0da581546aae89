// The 3-D view (report/view.hpp) on the command line: where the viewer bundle is, and the hook
// that `impnav run` calls after the pictures of each run.
#pragma once

#include <filesystem>

namespace impnav::cli {

// The viewer bundle (view/dist/viewer.js): $IMPNAV_VIEWER if set, else the source tree's when
// the binary runs from a build tree, else the installed share/impnav/view/viewer.js. Empty when
// none is there.
std::filesystem::path viewerScript();

// Writes DIR/view.html for a run just written to `dir` (moved to `final_dir` afterwards). Never
// throws: a missing viewer bundle is one warning per process, a failure a warning naming
// final_dir; the run's data are kept either way.
void writeRunView(const std::filesystem::path& dir, const std::filesystem::path& final_dir);

}  // namespace impnav::cli
