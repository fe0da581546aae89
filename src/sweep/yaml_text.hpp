// YAML text of the trees a sweep builds: every run's scenario is dumped to text and parsed by the
// scenario loader like a file. dumpYaml keeps what YAML::Dump loses (a quoted scalar stays
// quoted, explicit tags stay) and is fast (a direct block writer, the emitter as a fallback).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace impnav::sweep_detail {

// A number in its shortest round-trip form.
std::string num(double x);

// Block-style YAML text of a tree, one document, ending in a newline.
std::string dumpYaml(const YAML::Node& n);
// Flow-style YAML of a value on one line (runs.csv cells, grid values).
std::string flowYaml(const YAML::Node& n);

}  // namespace impnav::sweep_detail
