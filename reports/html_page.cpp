#include "reports/html_page.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "reports/internal/base64.h"
#include "reports/internal/markup_escape.h"
#include "reports/internal/png_info.h"

namespace lblcheck::reports {
namespace {

// Kept small and neutral: the figures carry the information.
constexpr std::string_view kStyle =
    R"(body{font-family:"DejaVu Sans",Arial,sans-serif;max-width:1150px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{border-bottom:2px solid #1f77b4;padding-bottom:.2em}
h2{margin-top:1.6em;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:1em 0;font-size:.92em}
th,td{border:1px solid #bbb;padding:.25em .6em;text-align:left;vertical-align:top}
th{background:#eef3f8}
tr:nth-child(even) td{background:#fafafa}
caption{caption-side:bottom;font-style:italic;padding-top:.3em;color:#555}
figure{margin:1.2em 0}
figure img{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-style:italic;color:#555;margin-top:.3em}
pre{background:#f4f4f4;border:1px solid #ddd;padding:.6em;overflow-x:auto}
)";

}  // namespace

HtmlPage::HtmlPage(std::string_view title) : title_(title) {
  body_ += "<h1>" + escape_markup(title) + "</h1>\n";
}

HtmlPage& HtmlPage::heading(std::string_view text, int level) {
  std::string tag = "h";
  tag += std::to_string(std::clamp(level, 2, 6));
  std::string id;
  if (contents_ && tag == "h2") {
    sections_.emplace_back(text);
    id = " id=\"section-" + std::to_string(sections_.size()) + "\"";
  }
  body_ += "<" + tag + id + ">" + escape_markup(text) + "</" + tag + ">\n";
  return *this;
}

HtmlPage& HtmlPage::contents() {
  contents_ = true;
  contents_at_ = body_.size();
  return *this;
}

HtmlPage& HtmlPage::paragraph(std::string_view text) {
  body_ += "<p>" + escape_markup(text) + "</p>\n";
  return *this;
}

HtmlPage& HtmlPage::table(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows,
                          std::string_view caption) {
  body_ += "<table>\n";
  if (!caption.empty()) body_ += "<caption>" + escape_markup(caption) + "</caption>\n";
  body_ += "<thead><tr>";
  for (const auto& h : header) body_ += "<th>" + escape_markup(h) + "</th>";
  body_ += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    body_ += "<tr>";
    const std::size_t cells = std::max(row.size(), header.size());
    for (std::size_t i = 0; i < cells; ++i)
      body_ += "<td>" + (i < row.size() ? escape_markup(row[i]) : std::string()) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
  return *this;
}

HtmlPage& HtmlPage::list(const std::vector<std::string>& items) {
  body_ += "<ul>\n";
  for (const auto& item : items) body_ += "<li>" + escape_markup(item) + "</li>\n";
  body_ += "</ul>\n";
  return *this;
}

HtmlPage& HtmlPage::figure(const std::filesystem::path& png_path, std::string_view caption) {
  std::ifstream in(png_path, std::ios::binary);
  if (!in) throw InputError(png_path.string(), "figure cannot be read");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!png_size(bytes.view())) throw InputError(png_path.string(), "figure is not a PNG file");
  return figure_png(bytes.view(), caption);
}

HtmlPage& HtmlPage::figure_png(std::string_view png_bytes, std::string_view caption) {
  const auto size = png_size(png_bytes);
  if (!size) throw InputError("figure '" + std::string(caption) + "'", "bytes are not a PNG image");
  const std::string alt = escape_markup(caption);
  body_ += "<figure><img alt=\"" + alt + "\" width=\"" + std::to_string(size->width_px) +
           "\" height=\"" + std::to_string(size->height_px) + "\" src=\"data:image/png;base64," +
           base64_encode(png_bytes) + "\">";
  if (!caption.empty()) body_ += "<figcaption>" + alt + "</figcaption>";
  body_ += "</figure>\n";
  return *this;
}

HtmlPage& HtmlPage::link(std::string_view href, std::string_view text) {
  body_ += "<p><a href=\"" + escape_markup(href) + "\">" + escape_markup(text) + "</a></p>\n";
  return *this;
}

HtmlPage& HtmlPage::preformatted(std::string_view text) {
  body_ += "<pre>" + escape_markup(text) + "</pre>\n";
  return *this;
}

std::string HtmlPage::html() const {
  std::string out;
  out.reserve(body_.size() + kStyle.size() + 256);
  out += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  out += "<title>" + escape_markup(title_) + "</title>\n<style>\n";
  out += kStyle;
  out += "</style>\n</head>\n<body>\n";
  if (!contents_ || sections_.empty()) {
    out += body_;
  } else {
    out.append(body_, 0, contents_at_);
    // Styled in place: pages without contents keep their bytes.
    out +=
        "<nav class=\"contents\" style=\"background:#f6f8fa;border:1px solid #ddd;"
        "padding:.2em 1em;display:inline-block\">\n<p><strong>Contents</strong></p>\n<ol>\n";
    for (std::size_t i = 0; i < sections_.size(); ++i)
      out += "<li><a href=\"#section-" + std::to_string(i + 1) + "\">" +
             escape_markup(sections_[i]) + "</a></li>\n";
    out += "</ol>\n</nav>\n";
    out.append(body_, contents_at_);
  }
  out += "</body>\n</html>\n";
  return out;
}

void HtmlPage::write(const std::filesystem::path& path) const {
  write_file_atomic(path, html());
}

}  // namespace lblcheck::reports
