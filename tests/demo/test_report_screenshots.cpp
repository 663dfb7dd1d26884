// The demo page and a sweep page as a browser shows them (headless
// Chromium): the embedded figures decode and draw. Checked on the
// screenshot's pixels: the verdict map's colours are on screen, so a broken data URI or a figure that failed to embed
// shows as a failure, not as a page that merely exists.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "reports/palette.h"
#include "tests/reports/png_pixels.h"
#include "tests/support/chromium_screenshot.h"
#include "tests/support/cli_runner.h"
#include "tests/support/scratch_dir.h"

namespace lblcheck {
namespace {

namespace fs = std::filesystem;

// Pixels within 3 of `c` per channel (the browser may round colours).
long pixels_near(const reports::test::RgbImage& img, reports::Rgb c) {
  long n = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      if (std::abs(p[0] - c.r) <= 3 && std::abs(p[1] - c.g) <= 3 && std::abs(p[2] - c.b) <= 3) ++n;
    }
  }
  return n;
}

reports::test::RgbImage screenshot_of(const fs::path& html, const fs::path& scratch, int height) {
  if (!fs::exists(test_support::kChromium)) return {};
  std::string log;
  const auto shot = test_support::chromium_screenshot(html, scratch, 1200, height, &log);
  EXPECT_TRUE(shot.has_value()) << log;
  if (!shot) return {};
  const auto img = reports::test::read_rgb_png(*shot);
  EXPECT_TRUE(img.has_value()) << *shot;
  return img.value_or(reports::test::RgbImage{});
}

TEST(ReportScreenshots, TheSweepPagesVerdictMapDrawsInTheBrowser) {
  if (!fs::exists(test_support::kChromium)) GTEST_SKIP() << "chromium is not installed";
  const fs::path d = test_support::fresh_scratch_dir("screenshot_sweep");
  const auto sweep =
      test_support::run_cli("sweep -q --spacing-m 5 --refine-levels 1 -o " + (d / "out").string());
  ASSERT_EQ(sweep.exit_code, 1) << "paper-like's central hole";
  const auto img = screenshot_of(d / "out" / "index.html", d / "browser", 2400);
  ASSERT_GT(img.width, 0);
  const long pass = pixels_near(img, reports::categorical_colour(0));
  const long failing = pixels_near(img, reports::categorical_colour(1)) +
                       pixels_near(img, reports::categorical_colour(2));
  EXPECT_GT(pass, 50000) << "the verdict map's PASS cells";
  EXPECT_GT(failing, 200) << "the hole's NO_FIX / WRONG_FIX cells";
}

TEST(ReportScreenshots, TheDemoPageShowsItsContentsAndFigures) {
  if (!fs::exists(test_support::kChromium)) GTEST_SKIP() << "chromium is not installed";
  const fs::path d = test_support::fresh_scratch_dir("screenshot_demo");
  const auto demo = test_support::run_cli("demo -q -o " + (d / "out").string());
  ASSERT_EQ(demo.exit_code, 1);
  // The top of the page: the contents, then the sweep's verdict map.
  const auto img = screenshot_of(d / "out" / "index.html", d / "browser", 2000);
  ASSERT_GT(img.width, 0);
  EXPECT_GT(pixels_near(img, {0xf6, 0xf8, 0xfa}), 20000) << "the contents box";
  EXPECT_GT(pixels_near(img, reports::categorical_colour(0)), 50000) << "the verdict map";
  EXPECT_GT(pixels_near(img, reports::categorical_colour(1)), 500) << "its central hole";
}

}  // namespace
}  // namespace lblcheck
