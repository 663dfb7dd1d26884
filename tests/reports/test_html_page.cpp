#include "reports/html_page.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/errors.h"
#include "figure_fixtures.h"
#include "reports/plot.h"
#include "tests/support/text_file.h"

namespace lblcheck::reports {
namespace {

std::string base64_decode(std::string_view in) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::string out;
  int bits = 0, acc = 0;
  for (const char c : in) {
    const int v = value(c);
    if (v < 0) break;  // '=' padding
    acc = (acc << 6) | v;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((acc >> bits) & 0xFF);
    }
  }
  return out;
}

TEST(HtmlPage, ContentsLinkEverySectionAfterThemAndOnlyWhenAsked) {
  HtmlPage plain("p");
  plain.heading("A");
  EXPECT_EQ(plain.html().find("<nav"), std::string::npos);
  EXPECT_NE(plain.html().find("<h2>A</h2>"), std::string::npos) << "no ids without contents";

  HtmlPage page("p");
  page.paragraph("intro");
  page.contents();
  page.heading("Sweep & regions").heading("detail", 3).heading("Missions");
  const std::string html = page.html();
  const size_t nav = html.find("<nav"), intro = html.find("intro"), first = html.find("<h2");
  ASSERT_NE(nav, std::string::npos);
  EXPECT_LT(intro, nav);
  EXPECT_LT(nav, first) << "the contents sit where contents() was called";
  EXPECT_NE(html.find("<a href=\"#section-1\">Sweep &amp; regions</a>"), std::string::npos) << html;
  EXPECT_NE(html.find("<h2 id=\"section-1\">Sweep &amp; regions</h2>"), std::string::npos);
  EXPECT_NE(html.find("<a href=\"#section-2\">Missions</a>"), std::string::npos);
  EXPECT_EQ(html.find("#section-3"), std::string::npos) << "level-3 headings are not listed";
}

TEST(HtmlPage, EscapesAllText) {
  HtmlPage page("Sweep <paper> & \"friends\"");
  page.heading("Regions <1>")
      .paragraph("a < b && c > d")
      .table({"id", "attribution"}, {{"1", "<script>alert(1)</script>"}, {"2"}}, "cap & tion")
      .list({"x'y"})
      .link("cells.csv?a=1&b=2", "cells <csv>")
      .preformatted("lblcheck replay \"r.yaml\"\n");
  const std::string html = page.html();
  EXPECT_EQ(html.find("<script>"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("<title>Sweep &lt;paper&gt; &amp; &quot;friends&quot;</title>"),
            std::string::npos);
  EXPECT_NE(html.find("<p>a &lt; b &amp;&amp; c &gt; d</p>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Regions &lt;1&gt;</h2>"), std::string::npos);
  EXPECT_NE(html.find("<li>x&#39;y</li>"), std::string::npos);
  EXPECT_NE(html.find("href=\"cells.csv?a=1&amp;b=2\""), std::string::npos);
  EXPECT_NE(html.find("<pre>lblcheck replay &quot;r.yaml&quot;\n</pre>"), std::string::npos);
  // The short row is padded to the header's width.
  EXPECT_NE(html.find("<tr><td>2</td><td></td></tr>"), std::string::npos);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(HtmlPage, EmbedsFigureAsDataUriWithNoExternalReference) {
  const auto dir = test::fresh_dir("html");
  LinePlot p;
  p.series.push_back({"s", {0, 1, 2}, {0, 1, 0}});
  p.width_px = 400;
  p.height_px = 300;
  render_line_plot(p, dir / "fig.png");
  HtmlPage page("report");
  page.figure(dir / "fig.png", "Figure 1: a <test>");
  page.write(dir / "index.html");
  const std::string html = test_support::read_text(dir / "index.html");
  EXPECT_EQ(html, page.html());
  const std::string marker = "src=\"data:image/png;base64,";
  const auto at = html.find(marker);
  ASSERT_NE(at, std::string::npos);
  const auto end = html.find('"', at + marker.size());
  EXPECT_EQ(
      base64_decode(std::string_view(html).substr(at + marker.size(), end - at - marker.size())),
      test_support::read_text(dir / "fig.png"));
  EXPECT_NE(html.find("width=\"400\" height=\"300\""), std::string::npos);
  EXPECT_NE(html.find("<figcaption>Figure 1: a &lt;test&gt;</figcaption>"), std::string::npos);
  EXPECT_EQ(html.find("fig.png"), std::string::npos) << "the page must not refer to the file";
}

TEST(HtmlPage, MissingOrNonPngFigureIsInputError) {
  const auto dir = test::fresh_dir("html_bad");
  HtmlPage page("report");
  EXPECT_THROW(page.figure(dir / "none.png", "x"), InputError);
  std::ofstream(dir / "fake.png") << "not a png";
  EXPECT_THROW(page.figure(dir / "fake.png", "x"), InputError);
  EXPECT_THROW(page.figure_png("GIF89a", "x"), InputError);
  EXPECT_EQ(page.html().find("<figure>"), std::string::npos);
}

}  // namespace
}  // namespace lblcheck::reports
