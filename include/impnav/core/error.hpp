// The one exception type of impnav, for loading, configuration and API misuse.
//
// Messages say what was expected, what was found and, where it helps, a hint. Inside the
// simulation loop failures are reported with a status instead (see sim/simulate.hpp); assert is
// only for internal invariants.
//
// An error about one value of an input also carries where it is as data (ErrorSite): the file,
// the key path ("controller.repulsion.range", "links[1].length") and the line. A loader that
// catches an error from a lower layer (e.g. buildModel's checks) places it by that key, never
// by reading the message text.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace impnav {

struct ErrorSite {
  std::string file;    // the input's name ("" when not from a file)
  std::string key;     // key path of the offending value ("" when none), relative to what was
                       // checked: buildModel says "links[1].length", the loader "robot.links[1].length"
  std::string reason;  // the message without file, key and line
  int line = 0;        // 1-based line in the file, 0 when unknown
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {
    site_.reason = message;
  }
  // `message` is the whole text of what(); `site` the same facts as data.
  Error(const std::string& message, ErrorSite site)
      : std::runtime_error(message), site_(std::move(site)) {}

  const ErrorSite& site() const noexcept { return site_; }
  const std::string& key() const noexcept { return site_.key; }
  const std::string& reason() const noexcept { return site_.reason; }

 private:
  ErrorSite site_;
};

}  // namespace impnav
