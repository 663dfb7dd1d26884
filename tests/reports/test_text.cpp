// Small pieces every writer relies on: UTF-8 repair, escaping, base64,
// number formatting, PNG header reading.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <limits>

#include "reports/internal/base64.h"
#include "reports/internal/markup_escape.h"
#include "reports/number_format.h"
#include "reports/palette.h"
#include "reports/internal/plot_text.h"
#include "reports/internal/png_info.h"
#include "reports/internal/utf8.h"

namespace lblcheck::reports {
namespace {

TEST(Utf8, KeepsValidTextAndReplacesInvalidBytes) {
  EXPECT_EQ(valid_utf8("plain ascii"), "plain ascii");
  EXPECT_EQ(valid_utf8("σ = 0.5 m, 10⁻³ s"), "σ = 0.5 m, 10⁻³ s");
  EXPECT_EQ(valid_utf8("a\xff"
                       "b"),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(valid_utf8("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");                  // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
  EXPECT_EQ(valid_utf8("cut \xE2\x82"), "cut \xEF\xBF\xBD\xEF\xBF\xBD");
}

RC_GTEST_PROP(Utf8, RepairIsIdempotent, (std::string bytes)) {
  const std::string once = valid_utf8(bytes);
  RC_ASSERT(valid_utf8(once) == once);
}

TEST(MarkupEscape, EscapesSpecialAndControlCharacters) {
  EXPECT_EQ(escape_markup("<a href=\"x\">&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(escape_markup("tab\tnl\n"), "tab\tnl\n");
  EXPECT_EQ(escape_markup(std::string("nul\0x", 5)), "nul\xEF\xBF\xBDx");
  EXPECT_EQ(escape_markup("bell\x07"), "bell\xEF\xBF\xBD");
}

TEST(PlotText, EscapesPlplotHashAndDropsControls) {
  EXPECT_EQ(plot_text("beacon #2"), "beacon ##2");
  EXPECT_EQ(plot_text("two\nlines"), "two lines");
  EXPECT_EQ(plot_text("ok"), "ok");
}

TEST(Base64, MatchesRfc4648Vectors) {
  EXPECT_EQ(base64_encode(""), "");
  EXPECT_EQ(base64_encode("f"), "Zg==");
  EXPECT_EQ(base64_encode("fo"), "Zm8=");
  EXPECT_EQ(base64_encode("foo"), "Zm9v");
  EXPECT_EQ(base64_encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64_encode(std::string("\xff\x00\xfe", 3)), "/wD+");
}

TEST(NumberFormat, ShortestRoundTripAndMissingValues) {
  EXPECT_EQ(format_round_trip(0.0282), "0.0282");
  EXPECT_EQ(format_round_trip(100.0), "100");
  EXPECT_EQ(format_round_trip(1e-7), "1e-07");
  EXPECT_EQ(format_round_trip(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_EQ(format_round_trip(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_round_trip(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_significant(0.123456, 3), "0.123");
  EXPECT_EQ(format_significant(std::numeric_limits<double>::quiet_NaN()), "");
}

TEST(PngInfo, ReadsIhdrAndRejectsOtherData) {
  // Signature + IHDR for a 1100 x 650 image (width/height big-endian).
  const std::string header("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\0\x04\x4c\0\0\x02\x8a", 24);
  const auto size = png_size(header);
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->width_px, 1100u);
  EXPECT_EQ(size->height_px, 650u);
  EXPECT_FALSE(png_size(header.substr(0, 20)).has_value());
  EXPECT_FALSE(png_size("GIF89a and more bytes to fill it up").has_value());
  EXPECT_FALSE(png_file_size("/nonexistent/x.png").has_value());
}

TEST(Palette, VerdictColoursInVerdictOrder) {
  EXPECT_EQ(to_hex(categorical_colour(0)), "#2ea043");                       // PASS green
  EXPECT_EQ(to_hex(categorical_colour(3)), "#d62728");                       // CRASH red
  EXPECT_EQ(to_hex(categorical_colour(12)), to_hex(categorical_colour(0)));  // wraps
  EXPECT_EQ(to_hex(sequential_colour(0.0)), "#440154");                      // viridis ends
  EXPECT_EQ(to_hex(sequential_colour(1.0)), "#fde725");
  EXPECT_EQ(to_hex(diverging_colour(0.5)), "#f7f7f7");  // white-ish middle
  EXPECT_EQ(to_hex(series_colour(colour::kBlack)), "#000000");
}

}  // namespace
}  // namespace lblcheck::reports
