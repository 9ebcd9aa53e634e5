#pragma once
// One self-contained HTML page (the `report` command's): headings, paragraphs, commands, rows of
// figures with captions, and tables, in one file with its style inline; the figures are image
// files beside it, named relative to it, so the page needs no network. Every text is escaped.
// An inline script marks each image data-loaded="yes" or "no" on the page's load event, so that
// a headless browser's --dump-dom tells whether every figure loaded (tests/e2e).

#include <string>
#include <vector>

namespace millimap::figures {

// &, <, >, " and ' as HTML entities.
std::string EscapeHtml(const std::string& text);

struct HtmlFigure {
  std::string file;     // relative to the page
  std::string caption;  // plain text
};

class HtmlPage {
 public:
  explicit HtmlPage(std::string title) : title_(std::move(title)) {}

  void Heading(const std::string& text, int level = 2);  // level 2 or 3
  void Paragraph(const std::string& text);
  void Command(const std::string& command_line);     // in a code block
  void Figures(const std::vector<HtmlFigure>& row);  // side by side, wrapping on narrow screens
  void Table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows, const std::string& caption);

  std::string Html() const;

 private:
  std::string title_;
  std::string body_;
};

}  // namespace millimap::figures
