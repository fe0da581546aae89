// A one-line progress indicator on a terminal (stderr), silent otherwise.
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
  ProgressLine(std::string label, bool enabled)
      : label_(std::move(label)), enabled_(enabled && ::isatty(STDERR_FILENO)),
        start_(std::chrono::steady_clock::now()) {}
  void update(double fraction) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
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
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_, last_{};
};

// The pictures for a run folder: the gnuplot plotter of report/plot.hpp.
std::function<void(const std::filesystem::path&, const std::filesystem::path&)> defaultPlotter();

}  // namespace impnav::cli
