// The one exception type of impnav, for loading, configuration and API misuse.
//
// Messages say what was expected, what was found and, where it helps, a hint. Inside the
// simulation loop failures are reported with a status instead (see sim/simulate.hpp); assert is
// only for internal invariants.
#pragma once

#include <stdexcept>
#include <string>

namespace impnav {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace impnav
