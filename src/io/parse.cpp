#include "impnav/io/parse.hpp"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace impnav {

std::optional<double> parseFiniteDouble(std::string_view token) {
  if (token.empty()) return std::nullopt;
  // from_chars accepts neither a leading '+' nor whitespace: allow the former explicitly.
  if (token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '+' || token.front() == '-') return std::nullopt;
  }
  double value = 0.0;
  const char* first = token.data();
  const char* last = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec != std::errc() || ptr != last || !std::isfinite(value)) return std::nullopt;
  return value;
}

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string shown(std::string_view token) {
  std::string out;
  for (char c : token.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  if (token.size() > 40) out += "...";
  return out;
}
}  // namespace

ParsedList parseNumberList(std::string_view text, char separator) {
  ParsedList out;
  std::size_t i = 0;
  int index = 0;
  auto take = [&](std::string_view tok) {
    ++index;
    if (!out.error.empty()) return;
    if (auto v = parseFiniteDouble(tok)) {
      out.values.push_back(*v);
    } else {
      out.error = tok.empty() ? fmt::format("value {} is empty", index)
                              : fmt::format("value {} '{}' is not a finite number", index, shown(tok));
    }
  };
  if (separator == ' ') {
    while (i < text.size()) {
      while (i < text.size() && isSpace(text[i])) ++i;
      if (i >= text.size()) break;
      std::size_t j = i;
      while (j < text.size() && !isSpace(text[j])) ++j;
      take(text.substr(i, j - i));
      i = j;
    }
  } else {
    if (text.empty()) {
      out.error = "no values given";
      return out;
    }
    std::size_t start = 0;
    for (std::size_t k = 0; k <= text.size(); ++k) {
      if (k == text.size() || text[k] == separator) {
        std::string_view tok = text.substr(start, k - start);
        while (!tok.empty() && isSpace(tok.front())) tok.remove_prefix(1);
        while (!tok.empty() && isSpace(tok.back())) tok.remove_suffix(1);
        take(tok);
        start = k + 1;
      }
    }
  }
  return out;
}

std::string printableExcerpt(std::string_view text) {
  std::string out;
  for (char c : text.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 32 || u == 127) ? '?' : c;
  }
  if (text.size() > 40) out += "...";
  return out;
}

}  // namespace impnav
