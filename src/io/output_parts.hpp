// What the writers of src/io/outputs.cpp (thesis arms) and src/io/chain_outputs.cpp (arms from
// files) share. Private to src/io.
#pragma once

#include <cstddef>
#include <optional>

#include <nlohmann/json.hpp>

#include "impnav/control/target.hpp"
#include "impnav/core/types.hpp"

namespace impnav::output_detail {

inline constexpr std::size_t kCsvFlushBytes = 1u << 20;  // the writers' buffer [bytes]

template <int N>
nlohmann::ordered_json vecJson(const Vec<N>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < N; ++i) a.push_back(v[i]);
  return a;
}

inline nlohmann::ordered_json optJson(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

inline const char* motionName(TargetMotion m) {
  switch (m) {
    case TargetMotion::fixed: return "static";
    case TargetMotion::line: return "line";
    case TargetMotion::circle: return "circle";
  }
  return "?";
}

}  // namespace impnav::output_detail
