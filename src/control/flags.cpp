#include "impnav/control/flags.hpp"

namespace impnav {

const char* flagName(int bit) {
  static constexpr const char* kNames[kFlagCount] = {
      "singular", "rescaled", "saturated", "bias_saturated",
      "joint_limit", "inside_obstacle", "trap", "clamped"};
  return bit >= 0 && bit < kFlagCount ? kNames[bit] : "?";
}

std::string flagsText(std::uint32_t flags) {
  std::string out;
  for (int i = 0; i < kFlagCount; ++i) {
    if (!(flags & (1u << i))) continue;
    if (!out.empty()) out += ';';
    out += flagName(i);
  }
  return out;
}

}  // namespace impnav
