// A small builder for self-contained report pages: everything (CSS, figures
// as base64 data URIs) is inside the one file, so the page opens offline,
// can be attached to a ticket or archived by CI without its folder.
// All text is escaped; callers never pass markup.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace lblcheck::reports {

class HtmlPage {
 public:
  // `title` is the <title> and the page's top heading.
  explicit HtmlPage(std::string_view title);

  HtmlPage& heading(std::string_view text, int level = 2);  // level clamped to 2..6
  // A table of contents here: a link to every level-2 heading added after
  // this call (each gets an id), filled in when the page is written.
  HtmlPage& contents();
  HtmlPage& paragraph(std::string_view text);
  // Rows shorter than the header are padded with empty cells.
  HtmlPage& table(const std::vector<std::string>& header,
                  const std::vector<std::vector<std::string>>& rows, std::string_view caption = {});
  HtmlPage& list(const std::vector<std::string>& items);
  // Embeds the PNG file; throws InputError if it is missing or not a PNG.
  HtmlPage& figure(const std::filesystem::path& png_path, std::string_view caption);
  // Embeds PNG bytes already in memory; throws InputError if they are not a PNG.
  HtmlPage& figure_png(std::string_view png_bytes, std::string_view caption);
  // A link on its own line; `href` is relative to the page or absolute.
  HtmlPage& link(std::string_view href, std::string_view text);
  HtmlPage& preformatted(std::string_view text);

  std::string html() const;
  // Writes html() to `path` atomically.
  void write(const std::filesystem::path& path) const;

 private:
  std::string title_;
  std::string body_;
  bool contents_ = false;
  std::size_t contents_at_ = 0;  // where in body_ the contents go
  std::vector<std::string> sections_;
};

}  // namespace lblcheck::reports
