// The one atomic file writer: a reader never sees a partial file under the final name.
//
// The text goes to a temporary file in the same folder (".NAME.tmp-PID"), is flushed to disk
// (fsync), and is renamed over `file` in one step; the folder is then synced so the rename
// survives a crash. On any failure the temporary file is removed and impnav::Error
// ("FILE: reason") is thrown; `file` is then either its old self or absent, never truncated.
// Used for every file impnav writes: trajectory.csv, summary.json, gnuplot scripts, index.html.
#pragma once

#include <filesystem>
#include <string_view>

namespace impnav {

void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

}  // namespace impnav
