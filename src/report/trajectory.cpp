#include "impnav/report/trajectory.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "impnav/core/error.hpp"
#include "impnav/io/parse.hpp"

namespace impnav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

enum class Kind { number, optional_number, text };

// The contract's numeric columns hold numbers; clearance and sensed_* are empty without
// obstacles; the pose columns (quat_*, target_quat_*, rot_error: docs/poses.md) are numbers or
// empty; mode, flags and anything added later are not checked.
Kind kindOf(const std::string& name) {
  if (name == "clearance" || name.rfind("sensed_", 0) == 0) return Kind::optional_number;
  if (name == "rot_error" || name.rfind("quat_", 0) == 0 || name.rfind("target_quat_", 0) == 0)
    return Kind::optional_number;
  static const char* const kExact[] = {"t", "x", "y", "z", "target_x", "target_y", "target_z"};
  for (const char* n : kExact)
    if (name == n) return Kind::number;
  for (const char* prefix : {"qd", "q", "tau"}) {
    const std::string p = prefix;
    if (name.size() > p.size() && name.rfind(p, 0) == 0) {
      bool digits = true;
      for (std::size_t i = p.size(); i < name.size(); ++i) digits = digits && std::isdigit(
          static_cast<unsigned char>(name[i]));
      if (digits) return Kind::number;
    }
  }
  return Kind::text;
}

std::string shown(std::string_view s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  if (s.size() > 40) out += "...";
  return out;
}

void split(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(line.substr(start));
      return;
    }
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
}

}  // namespace

int TrajectoryScan::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

TrajectoryScan scanTrajectory(const std::filesystem::path& csv, double sense_range) {
  const std::string where = csv.string();
  std::ifstream in(csv, std::ios::binary);
  if (!in) {
    std::error_code ec;
    if (!std::filesystem::exists(csv, ec))
      throw Error(fmt::format("{}: no such file (not a run directory, or the run never started)",
                              where));
    throw Error(fmt::format("{}: cannot be read", where));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  TrajectoryScan scan;
  scan.file = csv;
  std::size_t pos = 0;
  long line_no = 0;
  auto nextLine = [&](std::string_view& line) {
    if (pos >= text.size()) return false;
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    line = std::string_view(text).substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = end + 1;
    ++line_no;
    return true;
  };

  std::string_view line;
  if (!nextLine(line) || line.empty())
    throw Error(fmt::format("{}: empty file, expected a header row (docs/outputs.md)", where));
  std::vector<std::string_view> fields;
  split(line, fields);
  for (std::string_view f : fields) {
    if (f.empty()) throw Error(fmt::format("{}:1: empty column name in the header", where));
    scan.columns.emplace_back(f);
  }
  for (std::size_t i = 0; i < scan.columns.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (scan.columns[i] == scan.columns[j])
        throw Error(fmt::format("{}:1: column '{}' appears twice", where, shown(scan.columns[i])));

  auto require = [&](const std::string& name) {
    if (scan.column(name) < 0)
      throw Error(fmt::format("{}:1: missing column '{}' (is this an impnav trajectory.csv? "
                              "header: {})", where, name, shown(line)));
  };
  for (const char* name : {"t", "x", "y", "target_x", "target_y"}) require(name);
  scan.task_dims = scan.column("z") >= 0 ? 3 : 2;
  if (scan.task_dims == 3) require("target_z");
  while (scan.column(fmt::format("q{}", scan.joints + 1)) >= 0) ++scan.joints;
  if (scan.joints == 0) require("q1");
  for (int j = 1; j <= scan.joints; ++j) {
    require(fmt::format("qd{}", j));
    require(fmt::format("tau{}", j));
  }

  const std::size_t n = scan.columns.size();
  std::vector<Kind> kinds(n);
  for (std::size_t i = 0; i < n; ++i) kinds[i] = kindOf(scan.columns[i]);
  scan.min.assign(n, kNaN);
  scan.max.assign(n, kNaN);
  std::vector<double> row(n, kNaN);

  const int cx = scan.column("x");
  const int cs = scan.column("sensed_x");
  const int dims = scan.task_dims;
  const char* axis[] = {"x", "y", "z"};
  std::vector<int> tool_cols, sensed_cols;
  for (int d = 0; d < dims; ++d) {
    tool_cols.push_back(scan.column(axis[d]));
    sensed_cols.push_back(scan.column(fmt::format("sensed_{}", axis[d])));
  }
  const bool has_sensed = cs >= 0 && cx >= 0 &&
                          std::all_of(sensed_cols.begin(), sensed_cols.end(),
                                      [](int c) { return c >= 0; });

  while (nextLine(line)) {
    if (line.empty()) {
      // Blank lines are only tolerated at the very end of the file.
      if (text.find_first_not_of("\r\n", pos) == std::string::npos) break;
      throw Error(fmt::format("{}:{}: empty line inside the data", where, line_no));
    }
    split(line, fields);
    if (fields.size() != n)
      throw Error(fmt::format("{}:{}: expected {} fields as in the header, got {} (a truncated "
                              "or garbled row)", where, line_no, n, fields.size()));
    for (std::size_t i = 0; i < n; ++i) {
      row[i] = kNaN;
      if (kinds[i] == Kind::text) {
        if (scan.columns[i] == "mode" && scan.modes.size() < 16) scan.modes.emplace(fields[i]);
        continue;
      }
      if (fields[i].empty() && kinds[i] == Kind::optional_number) continue;
      const std::optional<double> v = parseFiniteDouble(fields[i]);
      if (!v)
        throw Error(fmt::format("{}:{}: column '{}': '{}' is not a finite number", where, line_no,
                                scan.columns[i], shown(fields[i])));
      row[i] = *v;
      if (std::isnan(scan.min[i]) || *v < scan.min[i]) scan.min[i] = *v;
      if (std::isnan(scan.max[i]) || *v > scan.max[i]) scan.max[i] = *v;
    }
    if (has_sensed) {
      double d2 = 0.0;
      bool ok = true;
      for (int d = 0; d < dims; ++d) {
        const double a = row[tool_cols[d]], b = row[sensed_cols[d]];
        ok = ok && !std::isnan(b);
        d2 += (a - b) * (a - b);
      }
      if (ok && std::sqrt(d2) <= sense_range) ++scan.sensed_in_range;
    }
    if (scan.rows == 0) scan.first = row;
    ++scan.rows;
  }
  if (scan.rows == 0)
    throw Error(fmt::format("{}: a header but no data rows: nothing to plot", where));
  scan.last = row;
  return scan;
}

}  // namespace impnav
