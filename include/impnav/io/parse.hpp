// Strict number parsing for command-line values and `inspect --batch` lines, and user text
// quoted in error messages.
//
// Every token must be a complete finite decimal number: "1e-3" and "-0.5" pass; "", "abc",
// "1.2.3", "nan", "inf", "0x10" and "1," fail. Nothing throws except through the wrappers that
// say so; the parsers report the failing token for the error message.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace impnav {

// One finite double from the whole of `token`, or nullopt.
std::optional<double> parseFiniteDouble(std::string_view token);

struct ParsedList {
  std::vector<double> values;
  std::string error;  // empty when every token parsed; else what was wrong with which token
};

// Splits `text` on `separator` (',' for CLI values) or on any whitespace (separator = ' ').
ParsedList parseNumberList(std::string_view text, char separator);

// User text fit for an error message: at most 40 characters (then "..."), control bytes shown
// as '?', so that a message stays one line and never drives the terminal.
std::string printableExcerpt(std::string_view text);

}  // namespace impnav
