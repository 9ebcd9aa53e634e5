#pragma once
// Numbers as text: the shortest decimal that reads back bit-exactly (std::to_chars), a fixed
// number of decimals for tables, and a strict parser that accepts a whole token or nothing.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace millimap {

// Shortest round-trip decimal of `value`, e.g. 0.1 -> "0.1", 1e-30 -> "1e-30".
std::string FormatNumber(double value);

// `value` rounded to `decimals` digits after the point (printf's %.*f), e.g. 0.31234, 3 ->
// "0.312".
std::string FormatFixed(double value, int decimals);

// The number in `token` (the whole token), or nothing. Accepts nan/inf spellings only when
// `allow_non_finite`.
std::optional<double> ParseNumber(std::string_view token, bool allow_non_finite = false);

// Calls line_fn(line, line_number) for each line of `text`, numbered from 1, without its '\n'
// (a last line without one counts too).
template <typename LineFn>
void ForEachLine(std::string_view text, LineFn&& line_fn) {
  size_t start = 0;
  int line_number = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    line_fn(text.substr(start, end - start), ++line_number);
    start = end + 1;
  }
}

// Splits a line at spaces and tabs, dropping empty tokens.
std::vector<std::string_view> SplitWhitespace(std::string_view line);

// Splits a line at commas, keeping empty fields ("a,,b" -> "a", "", "b"; "" -> one "").
std::vector<std::string_view> SplitCommas(std::string_view line);

}  // namespace millimap
