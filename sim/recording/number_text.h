#pragma once
// Numbers as text that read back bit-exactly: the shortest decimal that round-trips
// (std::to_chars), and a strict parser that accepts a whole token or nothing.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace millimap {

// Shortest round-trip decimal of `value`, e.g. 0.1 -> "0.1", 1e-30 -> "1e-30".
std::string FormatNumber(double value);

// The number in `token` (the whole token), or nothing. Accepts nan/inf spellings only when
// `allow_non_finite`.
std::optional<double> ParseNumber(std::string_view token, bool allow_non_finite = false);

// Splits a line at spaces and tabs, dropping empty tokens.
std::vector<std::string_view> SplitWhitespace(std::string_view line);

}  // namespace millimap
