// The report's HTML page (tools/figures/html_page.h): every text escaped, the parts in order.

#include "tools/figures/html_page.h"

#include <gtest/gtest.h>

namespace millimap::figures {
namespace {

TEST(EscapeHtml, EscapesTheFiveSpecialCharacters) {
  EXPECT_EQ(EscapeHtml(R"(<a href="x">Tom & Jerry's</a>)"),
            "&lt;a href=&quot;x&quot;&gt;Tom &amp; Jerry&#39;s&lt;/a&gt;");
  EXPECT_EQ(EscapeHtml("plain"), "plain");
}

TEST(HtmlPage, HoldsItsPartsInOrderWithEveryTextEscaped) {
  HtmlPage page("runs <1>");
  page.Heading("Stress & smoke");
  page.Paragraph("a < b");
  page.Command("millimap stress --out \"d\"");
  page.Figures({{"figures/01_a.png", "caption 'a'"}});
  page.Table({"map", "F"}, {{"radar", "0.5"}}, "scores");
  const std::string html = page.Html();
  EXPECT_NE(html.find("<title>runs &lt;1&gt;</title>"), std::string::npos);
  const size_t heading = html.find("Stress &amp; smoke");
  const size_t paragraph = html.find("a &lt; b");
  const size_t command = html.find("millimap stress --out &quot;d&quot;");
  const size_t figure = html.find("figures/01_a.png");
  const size_t table = html.find("<td>radar</td><td>0.5</td>");
  ASSERT_NE(heading, std::string::npos);
  ASSERT_NE(paragraph, std::string::npos);
  ASSERT_NE(command, std::string::npos);
  ASSERT_NE(figure, std::string::npos);
  ASSERT_NE(table, std::string::npos);
  EXPECT_LT(heading, paragraph);
  EXPECT_LT(paragraph, command);
  EXPECT_LT(command, figure);
  EXPECT_LT(figure, table);
  EXPECT_NE(html.find("caption &#39;a&#39;"), std::string::npos);
  EXPECT_EQ(html.find("<1>"), std::string::npos) << "no raw text";
}

}  // namespace
}  // namespace millimap::figures
