// A one-line progress indicator on a terminal (stderr); elsewhere (a log file, a pipe) silent, or,
// with `log_every_s` > 0, one plain line that often.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include <fmt/format.h>

namespace impnav::cli {

class ProgressLine {
 public:
  ProgressLine(std::string label, bool enabled, double log_every_s = 0.0)
      : label_(std::move(label)), enabled_(enabled && ::isatty(STDERR_FILENO)),
        log_every_s_(enabled && !enabled_ ? log_every_s : 0.0),
        start_(std::chrono::steady_clock::now()), last_(start_) {}
  void update(double fraction) {
    const auto now = std::chrono::steady_clock::now();
    if (log_every_s_ > 0.0 && now - last_ >= std::chrono::duration<double>(log_every_s_) &&
        fraction < 1.0) {
      last_ = now;
      const double elapsed = std::chrono::duration<double>(now - start_).count();
      const double eta = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
      fmt::print(stderr, "{}: {:.1f}% after {:.0f} s, ETA {:.0f} s\n", label_, 100.0 * fraction,
                 elapsed, eta);
      return;
    }
    if (!enabled_) return;
    if (now - last_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 1e-6 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    const int width = 30;
    const int filled = static_cast<int>(fraction * width);
    fmt::print(stderr, "\r{} [{}{}] {:3.0f}%  ETA {:.1f} s ", label_, std::string(filled, '#'),
               std::string(width - filled, '.'), 100.0 * fraction, eta);
    shown_ = true;
  }
  void finish() {
    if (shown_) fmt::print(stderr, "\r\033[K");
    shown_ = false;
  }
  ~ProgressLine() { finish(); }

 private:
  std::string label_;
  bool enabled_;
  double log_every_s_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
};

// The pictures for a run folder: the gnuplot plotter of report/plot.hpp.
std::function<void(const std::filesystem::path&, const std::filesystem::path&)> defaultPlotter();

}  // namespace impnav::cli
