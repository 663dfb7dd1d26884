// What the figures show, checked on decoded pixels: exact category colours
// in the right cells, blank (white) NaN cells, a white page, series colours.
#include <gtest/gtest.h>

#include <limits>

#include "figure_fixtures.h"
#include "png_pixels.h"
#include "reports/palette.h"
#include "reports/plot.h"

namespace lblcheck::reports {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Blob {
  long count = 0;
  double cx = 0, cy = 0;  // centroid in pixels (y down)
};

Blob find_colour(const test::RgbImage& img, Rgb c) {
  Blob b;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      if (p[0] == c.r && p[1] == c.g && p[2] == c.b) {
        ++b.count;
        b.cx += x;
        b.cy += y;
      }
    }
  }
  if (b.count) {
    b.cx /= b.count;
    b.cy /= b.count;
  }
  return b;
}

TEST(PlotPixels, CategoricalCellsAreExactColoursInTheRightPlaces) {
  const auto dir = test::fresh_dir("pixels_cat");
  Heatmap m;
  m.nx = m.ny = 2;
  m.palette = Palette::kCategorical;
  m.category_labels = {"PASS", "NO_FIX", "WRONG_FIX", "CRASH", "TIMEOUT", "INVALID"};
  // values[iy * nx + ix], iy = 0 at the bottom (south).
  m.values = {0 /*SW PASS*/, 3 /*SE CRASH*/, kNaN /*NW blank*/, 4 /*NE TIMEOUT*/};
  render_heatmap(m, dir / "m.png");
  const auto img = test::read_rgb_png(dir / "m.png");
  ASSERT_TRUE(img.has_value());
  const Blob pass = find_colour(*img, categorical_colour(0));
  const Blob crash = find_colour(*img, categorical_colour(3));
  const Blob timeout = find_colour(*img, categorical_colour(4));
  // Each cell is a quarter of a ~600 px map: tens of thousands of pixels.
  EXPECT_GT(pass.count, 40000);
  EXPECT_GT(crash.count, 40000);
  EXPECT_GT(timeout.count, 40000);
  EXPECT_NEAR(pass.count, crash.count, 0.05 * pass.count);
  EXPECT_GT(crash.cx, pass.cx + 200);     // east of PASS
  EXPECT_NEAR(crash.cy, pass.cy, 20);     // same row
  EXPECT_LT(timeout.cy, crash.cy - 200);  // north of CRASH (y grows down)
  const auto blank = img->at(static_cast<int>(pass.cx), static_cast<int>(timeout.cy));
  EXPECT_EQ(blank, (std::array<int, 3>{255, 255, 255})) << "NaN cell must be blank";
  EXPECT_EQ(img->at(2, 2), (std::array<int, 3>{255, 255, 255})) << "white page";
}

TEST(PlotPixels, LineSeriesUsesItsPaletteColour) {
  const auto dir = test::fresh_dir("pixels_line");
  LinePlot p;
  p.series.push_back({"orange", {0, 1}, {0, 1}, SeriesStyle::kLine, colour::kOrange});
  render_line_plot(p, dir / "p.png");
  const auto img = test::read_rgb_png(dir / "p.png");
  ASSERT_TRUE(img.has_value());
  EXPECT_GT(find_colour(*img, series_colour(colour::kOrange)).count, 500);
  EXPECT_EQ(find_colour(*img, series_colour(colour::kBlue)).count, 0);
}

}  // namespace
}  // namespace lblcheck::reports
