// libFuzzer target: the `impnav inspect --batch` line parser (io/parse.hpp) on arbitrary bytes.
//
// Properties (fuzz/checks.hpp; a violation aborts, which libFuzzer reports as a crash):
// - parseFiniteDouble returns only finite values, and only for tokens that strtod reads whole to
//   the very same double (no silent truncation, no different rounding);
// - parseNumberList (' ' as in --batch, ',' as in --q) returns only finite values; with no error,
//   one value per token, each what parseFiniteDouble makes of its token; an error message is
//   printable (it is echoed to the terminal).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string violation = impnav::fuzzcheck::checkInspectLine(text);
  if (!violation.empty()) {
    std::fprintf(stderr, "fuzz_inspect_line: property violated: %s\n", violation.c_str());
    std::abort();
  }
  return 0;
}
