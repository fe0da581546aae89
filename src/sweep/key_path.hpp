// Key paths into a scenario's YAML tree (`controller.repulsion.gain`, `obstacles[0].center`,
// `start[2]`), and the edits a sweep makes there: set a value, merge an overlay (mappings merge
// key by key, anything else replaces, null deletes).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace impnav::sweep_detail {

struct Seg {
  std::string key;  // a mapping key, or
  long index = -1;  // a list index
};
using Path = std::vector<Seg>;

// The path in `s`, or nullopt when it is not one (names of letters, digits and _, indices [i]).
std::optional<Path> parsePath(std::string_view s);
// The text of the first `upto` segments.
std::string pathText(const Path& p, std::size_t upto);

// The node at `path`, creating missing mapping keys (and turning a null into a mapping) when
// `create`; throws Error(reason) when the path cannot be followed.
YAML::Node nodeAt(YAML::Node root, const Path& path, std::size_t depth, bool create);
// Sets the value at `path` (a list index must exist); throws Error(reason).
void setAt(YAML::Node root, const Path& path, const YAML::Node& value);
// Merges `overlay` (a mapping whose keys may be key paths) into `target`: mappings merge key by
// key, anything else replaces, null deletes. Throws Error(reason).
void mergeInto(YAML::Node target, const YAML::Node& overlay);
// The node at a path, or the deepest node that exists on the way (for pointing at a line).
YAML::Mark deepestMark(const YAML::Node& root, const Path& path);

// An edit of a run's scenario: the value to put at a key path. Generated numbers are kept as
// numbers and turned into nodes directly (parsing their text for every run would cost more than
// a short simulation); anything else is YAML text.
struct Edit {
  enum class Shape { text, scalar, list, balls };
  Path path;
  std::string value;            // the value as YAML text (Shape::text)
  Shape shape = Shape::text;
  std::vector<double> numbers;  // scalar: 1; list: n; balls: (width + 1) per ball (centre, radius)
  int width = 0;                // balls: coordinates per centre
};


// The node an edit puts at its path.
YAML::Node materialize(const Edit& e);

}  // namespace impnav::sweep_detail
