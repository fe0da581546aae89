// The tests' independent collision checker of recorded joint trajectories of a chain arm: the one
// FCL checker of the project (fcl_check/impnav_fcl/arm_checker.hpp, header-only target
// impnav_fcl_check, which the benchmark's judge uses too), under the tests' names. Used by the
// tests to judge "collision-free", never by the controller.
#pragma once

#include "impnav_fcl/arm_checker.hpp"

namespace impnav::testsupport {

using fclcheck::ArmStepClearance;
using fclcheck::FclArmChecker;

}  // namespace impnav::testsupport
