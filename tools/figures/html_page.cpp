#include "tools/figures/html_page.h"

#include <algorithm>

namespace millimap::figures {

std::string EscapeHtml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void HtmlPage::Heading(const std::string& text, int level) {
  const std::string tag = "h" + std::to_string(std::clamp(level, 2, 3));
  body_ += "<" + tag + ">" + EscapeHtml(text) + "</" + tag + ">\n";
}

void HtmlPage::Paragraph(const std::string& text) { body_ += "<p>" + EscapeHtml(text) + "</p>\n"; }

void HtmlPage::Command(const std::string& command_line) {
  body_ += "<pre><code>" + EscapeHtml(command_line) + "</code></pre>\n";
}

void HtmlPage::Figures(const std::vector<HtmlFigure>& row) {
  body_ += "<div class=\"row\">\n";
  for (const HtmlFigure& f : row) {
    body_ += "<figure><img src=\"" + EscapeHtml(f.file) + "\" alt=\"" + EscapeHtml(f.caption) +
             "\"><figcaption>" + EscapeHtml(f.caption) + "</figcaption></figure>\n";
  }
  body_ += "</div>\n";
}

void HtmlPage::Table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows,
                     const std::string& caption) {
  body_ += "<table>\n<caption>" + EscapeHtml(caption) + "</caption>\n<tr>";
  for (const std::string& h : header) body_ += "<th>" + EscapeHtml(h) + "</th>";
  body_ += "</tr>\n";
  for (const std::vector<std::string>& row : rows) {
    body_ += "<tr>";
    for (const std::string& cell : row) body_ += "<td>" + EscapeHtml(cell) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</table>\n";
}

std::string HtmlPage::Html() const {
  return "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         EscapeHtml(title_) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;margin:2em;max-width:1800px;color:#222}\n"
         ".row{display:flex;flex-wrap:wrap;gap:1.5em;align-items:flex-start}\n"
         "figure{margin:0 0 1em 0}\nfigure img{max-width:100%;border:1px solid #ccc}\n"
         "figcaption{font-size:0.9em;max-width:640px;color:#444}\n"
         "table{border-collapse:collapse;margin:1em 0}\n"
         "td,th{border:1px solid #bbb;padding:0.25em 0.6em;text-align:right}\n"
         "caption{caption-side:bottom;font-size:0.9em;color:#444;text-align:left}\n"
         "pre{background:#f4f4f4;padding:0.5em;white-space:pre-wrap}\n"
         "</style>\n</head>\n<body>\n<h1>" +
         EscapeHtml(title_) + "</h1>\n" + body_ +
         "<script>\nwindow.addEventListener('load', function () {\n"
         "  for (const img of document.images) {\n"
         "    img.setAttribute('data-loaded', img.complete && img.naturalWidth > 0 ? 'yes' : "
         "'no');\n  }\n});\n</script>\n</body>\n</html>\n";
}

}  // namespace millimap::figures
