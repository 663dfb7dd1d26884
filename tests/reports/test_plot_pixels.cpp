// What the figures show, checked on decoded pixels: exact category colours
// in the right cells, blank (white) NaN cells, a white page, series colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include "figure_fixtures.h"
#include "png_pixels.h"
#include "reports/palette.h"
#include "reports/plot.h"
#include "tests/support/math_constants.h"

namespace lblcheck::reports {
namespace {

using test_support::kNaN;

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

// Pixels of the colour bar's numbers and label: the panel right of the bar.
struct PanelInk {
  long coloured = 0;  // saturated pixels: text drawn in a series colour
  long dark = 0;      // near-black pixels: text drawn in ink
};

PanelInk colour_bar_text_pixels(const test::RgbImage& img) {
  PanelInk ink;
  // The panel is the right 140 px; the bar itself its first ~30 px.
  for (int y = 0; y < img.height * 6 / 10; ++y) {
    for (int x = img.width - 105; x < img.width; ++x) {
      const auto p = img.at(x, y);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      if (hi - lo > 60) ++ink.coloured;
      if (hi < 90) ++ink.dark;
    }
  }
  return ink;
}

TEST(PlotPixels, TheColourBarsTextIsInkWhateverColourTheLastOverlayHad) {
  const auto dir = test::fresh_dir("pixels_bar_ink");
  Heatmap m;
  m.nx = m.ny = 4;
  m.values.resize(16);
  for (int i = 0; i < 16; ++i) m.values[i] = 1.0 + i;
  m.colourbar_label = "error (m)";
  // Unlabelled overlays (no legend below the bar), the last one orange.
  m.overlays.push_back({"", {0.2, 0.8}, {0.2, 0.8}, SeriesStyle::kLine, colour::kBlue});
  m.overlays.push_back({"", {0.5}, {0.5}, SeriesStyle::kCircles, colour::kOrange});
  render_heatmap(m, dir / "m.png");
  const auto img = test::read_rgb_png(dir / "m.png");
  ASSERT_TRUE(img.has_value());
  const PanelInk ink = colour_bar_text_pixels(*img);
  EXPECT_GT(ink.dark, 200) << "the numbers and the label are drawn";
  EXPECT_EQ(ink.coloured, 0) << "no text in the overlay's orange";
}

// Saturated pixels in the side panel's bar column: the colour ramp.
long colour_bar_pixels(const test::RgbImage& img) {
  long n = 0;
  for (int y = 0; y < img.height * 6 / 10; ++y) {
    for (int x = img.width - 140; x < img.width - 105; ++x) {
      const auto p = img.at(x, y);
      if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60) ++n;
    }
  }
  return n;
}

Heatmap errors_of(std::vector<double> values, std::optional<double> floor) {
  Heatmap m;
  m.nx = m.ny = 2;
  m.values = std::move(values);
  m.log_scale = true;
  m.floor = floor;
  m.colourbar_label = "error (m, log)";
  return m;
}

TEST(PlotPixels, AnErrorMapFlatAtItsFloorSaysSoInsteadOfAOneTickColourBar) {
  const auto dir = test::fresh_dir("pixels_floor");
  render_heatmap(errors_of({1e-6, 1e-6, 1e-6, 1e-6}, 1e-6), dir / "flat.png");
  const auto flat = test::read_rgb_png(dir / "flat.png");
  ASSERT_TRUE(flat.has_value());
  EXPECT_EQ(colour_bar_pixels(*flat), 0) << "no colour bar";
  EXPECT_GT(colour_bar_text_pixels(*flat).dark, 200) << "the note";
  EXPECT_GT(find_colour(*flat, sequential_colour(0.0)).count, 100000)
      << "the whole map in the ramp's lowest colour";
  // One value above the floor: a real bar again.
  render_heatmap(errors_of({1e-6, 1e-6, 1e-6, 3e-3}, 1e-6), dir / "varied.png");
  const auto varied = test::read_rgb_png(dir / "varied.png");
  ASSERT_TRUE(varied.has_value());
  EXPECT_GT(colour_bar_pixels(*varied), 2000);
}

// The bar's numbers right of it: runs of pixel rows whose ink spans at least
// 25 px across, as a horizontal number does (the rotated label's letters span
// one character height).
int colour_bar_label_count(const test::RgbImage& img) {
  int labels = 0;
  bool in_label = false;
  for (int y = 0; y < img.height * 9 / 10; ++y) {
    int first = -1, last = -1;
    for (int x = img.width - 112; x < img.width; ++x) {
      if (std::max({img.at(x, y)[0], img.at(x, y)[1], img.at(x, y)[2]}) >= 90) continue;
      if (first < 0) first = x;
      last = x;
    }
    const bool wide = first >= 0 && last - first >= 25;
    if (wide && !in_label) ++labels;
    in_label = wide;
  }
  return labels;
}

TEST(PlotPixels, ALogColourBarSpanningLessThanADecadeGetsSeveralLabels) {
  const auto dir = test::fresh_dir("pixels_sub_decade");
  render_heatmap(errors_of({2e-3, 3e-3, 5e-3, 8e-3}, std::nullopt), dir / "m.png");
  const auto img = test::read_rgb_png(dir / "m.png");
  ASSERT_TRUE(img.has_value());
  EXPECT_GE(colour_bar_label_count(*img), 3);
}

}  // namespace
}  // namespace lblcheck::reports
