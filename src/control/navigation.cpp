#include "impnav/control/navigation.hpp"

namespace impnav {

const char* toString(ControlMode mode) {
  switch (mode) {
    case ControlMode::impedance: return "impedance";
    case ControlMode::navigation: return "navigation";
    case ControlMode::pd: return "pd";
  }
  return "?";
}

}  // namespace impnav
