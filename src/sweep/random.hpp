// Random streams of a sweep: splitmix64, keyed by (seed, stream, index). The n-th number of a
// stream is a pure function of those, so nothing depends on threads or on the order of work.
#pragma once

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

#include "impnav/io/parse.hpp"

namespace impnav::sweep_detail {

inline constexpr std::uint64_t kStreamScene = 0x5CE7E5ull;
inline constexpr std::uint64_t kStreamSample = 0x5A3F1Eull;

constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index)
      : state_(mix64(mix64(seed + 0x9E3779B97F4A7C15ull * (stream + 1)) ^ index)) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix64(state_);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  long integer(long lo, long hi) {  // [lo, hi]
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<long>(next() % span);
  }

 private:
  std::uint64_t state_;
};

// Generated numbers are rounded before they are used, so that what runs is exactly what the files
// show, in few digits: scene geometry to 1 µm, random values to 6 significant digits.
inline double toMicrons(double x) { return std::round(x * 1e6) / 1e6; }
inline double toSignificant(double x) { return *parseFiniteDouble(fmt::format("{:.6g}", x)); }

}  // namespace impnav::sweep_detail
