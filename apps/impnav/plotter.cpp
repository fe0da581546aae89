#include <string>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/interrupt.hpp"
#include "impnav/report/plot.hpp"
#include "progress.hpp"
#include "view.hpp"

namespace impnav::cli {

std::function<void(const std::filesystem::path&, const std::filesystem::path&)> defaultPlotter() {
  return [](const std::filesystem::path& dir, const std::filesystem::path& final_dir) {
    try {
      plotRun(dir);
    } catch (const Error& e) {
      // Ctrl-C reaches gnuplot too: the run is being discarded, its pictures do not matter.
      if (interruptRequested()) return;
      // The run's data are complete and kept; only the pictures are missing.
      // The message names the temporary folder the run is written to; name the final one.
      std::string why = e.what();
      for (std::size_t at; (at = why.find(dir.string())) != std::string::npos;)
        why.replace(at, dir.string().size(), final_dir.string());
      fmt::print(stderr, "impnav: warning: no pictures for {}: {}\n", final_dir.string(), why);
    }
    writeRunView(dir, final_dir);  // view.html (apps/impnav/view.cpp)
  };
}

}  // namespace impnav::cli
