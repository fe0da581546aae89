// Conditions a control or plant step reports, one bit each (trajectory.csv's `flags` column).
#pragma once

#include <cstdint>
#include <string>

namespace impnav {

enum StepFlag : std::uint32_t {
  kFlagSingular = 1u << 0,        // the damped inverse of J was active
  kFlagRescaled = 1u << 1,        // Cartesian Rescaling scaled the commanded force down
  kFlagSaturated = 1u << 2,       // a commanded torque exceeded its limit; the actuator clipped it
  kFlagBiasSaturated = 1u << 3,   // even zero Cartesian force would break a torque limit
  kFlagJointLimit = 1u << 4,      // a joint-limit damper acted
  kFlagInsideObstacle = 1u << 5,  // the tool point is inside an obstacle
  kFlagTrap = 1u << 6,            // a local-minimum trap was detected at this step
  kFlagClamped = 1u << 7,         // a non-finite torque was replaced by zero
};
inline constexpr int kFlagCount = 8;

// Name of bit i ("singular", "rescaled", ...).
const char* flagName(int bit);

// "singular;rescaled" for a mask; "" for none.
std::string flagsText(std::uint32_t flags);

}  // namespace impnav
