// The parts of the 3-D view's writer (report/view.hpp) its sources share: trajectory.csv read
// for the view, the checked fields of summary.json, the obstacles as the page's shape list, and
// the arm of an arm from a file (view_chain.cpp). Internal to src/report.
//
//   view_data.cpp   the CSV, summary.json's fields, the shape list
//   view_chain.cpp  arms from files: the collision shapes posed per frame, closest-point pairs
//   view.cpp        the thesis arms, the page's data as a whole, the HTML page
#pragma once

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "impnav/core/types.hpp"

namespace impnav::view_detail {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // what the page gets, in this order
using in_json = nlohmann::json;       // summary.json as read (io/summary_reader.hpp)

inline constexpr double kFkTolerance = 1e-6;  // [m] recorded tool point vs. forward kinematics

// Rounded for the page: 10 µm is far below a pixel, and short numbers keep the file small.
// round(x * 10^d) / 10^d is the double nearest to the d-decimal number (an exact power of ten
// and one correctly rounded division), so that it prints as those digits.
inline double roundTo(double x, double per_unit) { return std::round(x * per_unit) / per_unit; }
inline double position(double x) { return roundTo(x, 1e5); }

std::string readFile(const fs::path& file);

// trajectory.csv: every row split; numbers parsed on demand (only the kept rows are read whole).
struct Csv {
  fs::path file;
  std::vector<std::string> columns;
  std::string text;
  struct Row {
    std::size_t line;       // 1-based line number in the file
    std::string_view text;  // the row, fields split on demand (a long run has many rows)
  };
  std::vector<Row> rows;

  int column(std::string_view name) const;   // -1: no such column
  int require(std::string_view name) const;  // throws naming the file when missing
  // The text of row r, column c as in the file (the row has the header's number of fields; a
  // quoted field with its quotes).
  std::string_view field(std::size_t r, int c) const;
  std::string unquoted(std::size_t r, int c) const;  // the text without the quotes
  // The number in row r, column c; nullopt for an empty field when `optional`.
  std::optional<double> number(std::size_t r, int c, bool optional = false) const;
};

Csv readCsv(const fs::path& file);

// The columns the view reads (indices into Csv::columns; -1 or empty: absent).
struct Columns {
  int t = -1, clearance = -1, mode = -1;
  std::vector<int> tool, target, sensed, q;
};

// summary.json's fields: null counts as absent; a field of the wrong type is an error naming it.
const in_json* field(const in_json& s, const char* name);
[[noreturn]] void badField(const fs::path& file, const std::string& name, const std::string& want,
                           const in_json& got);
double finiteNumber(const fs::path& file, const std::string& name, const in_json& v);
std::vector<double> vector(const fs::path& file, const std::string& name, const in_json& v,
                           std::size_t min_size, std::size_t max_size);
json rounded(const std::vector<double>& v);

// One obstacle of summary.json as a shape of the page: {type, parameters..., velocity?}
// (docs/report.md, "The 3-D view"); a type the page does not know is {type} alone.
json shapeOf(const fs::path& file, std::size_t index, const in_json& o, int dim);

// The arm of an arm from a file (view_chain.cpp): does summary.json say the run is one (a
// `robot_file`, or a bundled arm's name as `robot`)?
bool isChainRun(const in_json& summary);

// Fills the page's arm of a chain run into `out`: points/arm (base, joint origins, tool point),
// links (the collision shapes in their body frames), link_bodies and body_pose (each body's pose
// per kept frame), and `pairs` (one entry per kept frame: the closest points of every link shape and obstacle within `range`;
// range < 0: none). `obstacles` is the page's shape list. The chain is read from the file that
// summary.json names and must give the recorded tool points. Returns the number of link shapes.
struct ChainArmInput {
  const Csv& csv;
  const Columns& columns;
  const std::vector<std::size_t>& kept;
  const std::vector<double>& t;  // every row's time [s]
  const in_json& summary;
  fs::path summary_file;
  const json& obstacles;
  double range = -1.0;  // [m]
};
int fillChainArm(const ChainArmInput& in, json& out, json& pairs, int& points);

}  // namespace impnav::view_detail
