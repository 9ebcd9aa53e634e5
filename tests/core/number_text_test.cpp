#include "sim/core/number_text.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace millimap {
namespace {

std::vector<std::pair<std::string, int>> Lines(std::string_view text) {
  std::vector<std::pair<std::string, int>> lines;
  ForEachLine(text, [&](std::string_view line, int n) { lines.emplace_back(line, n); });
  return lines;
}

TEST(NumberText, ForEachLineNumbersFromOneAndKeepsEmptyLines) {
  using L = std::vector<std::pair<std::string, int>>;
  EXPECT_EQ(Lines(""), L{});
  EXPECT_EQ(Lines("a"), (L{{"a", 1}}));
  EXPECT_EQ(Lines("a\n"), (L{{"a", 1}}));
  EXPECT_EQ(Lines("a\n\nb c\n"), (L{{"a", 1}, {"", 2}, {"b c", 3}}));
  EXPECT_EQ(Lines("\nx"), (L{{"", 1}, {"x", 2}}));
}

TEST(NumberText, FormatFixedRoundsToTheDecimalsAsked) {
  EXPECT_EQ(FormatFixed(0.31234, 3), "0.312");
  EXPECT_EQ(FormatFixed(0.9996, 3), "1.000");
  EXPECT_EQ(FormatFixed(-2.5, 0), "-2");  // round half to even, as printf
  EXPECT_EQ(FormatFixed(1e300, 1).size(), 303u);  // 301 digits, the point and one decimal
}

TEST(NumberText, SplitWhitespaceDropsEmptyTokens) {
  const auto tokens = SplitWhitespace(" 1\t 2  x ");
  ASSERT_EQ(tokens.size(), 3u);
  EXPECT_EQ(tokens[0], "1");
  EXPECT_EQ(tokens[2], "x");
}

}  // namespace
}  // namespace millimap

namespace millimap {
namespace {

TEST(SplitCommas, KeepsEmptyFields) {
  using V = std::vector<std::string_view>;
  EXPECT_EQ(SplitCommas("a,,b"), (V{"a", "", "b"}));
  EXPECT_EQ(SplitCommas("a, b,"), (V{"a", " b", ""}));
  EXPECT_EQ(SplitCommas(""), (V{""}));
}

}  // namespace
}  // namespace millimap
