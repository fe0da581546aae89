// libFuzzer target: the scenario loader and validator (io/scenario.hpp) on arbitrary bytes.
//
// parseScenario must either return a Scenario or throw impnav::Error with a one-line message
// naming the file; any other exception (it escapes: libFuzzer reports the abort), a crash or a
// sanitizer report is a bug. A scenario it accepts "can always start": a few steps of it are
// simulated and written, and nothing may be non-finite or fail to serialize (fuzz/checks.hpp).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 16384) return -1;  // a scenario is a few dozen lines; keep the inputs small
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string violation = impnav::fuzzcheck::checkScenarioInput(bytes);
  if (!violation.empty()) {
    std::fprintf(stderr, "fuzz_scenario: property violated: %s\n", violation.c_str());
    std::abort();
  }
  return 0;
}
