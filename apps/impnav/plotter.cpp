#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/report/plot.hpp"
#include "progress.hpp"

namespace impnav::cli {

std::function<void(const std::filesystem::path&)> defaultPlotter() {
  return [](const std::filesystem::path& dir) {
    try {
      plotRun(dir);
    } catch (const Error& e) {
      // The run's data are complete and kept; only the pictures are missing.
      fmt::print(stderr, "impnav: warning: no pictures for {}: {}\n", dir.filename().string(), e.what());
    }
  };
}

}  // namespace impnav::cli
