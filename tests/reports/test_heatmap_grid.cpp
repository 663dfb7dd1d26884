#include "reports/internal/heatmap_grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/errors.h"
#include "tests/support/math_constants.h"

namespace lblcheck::reports {
namespace {

using test_support::kNaN;

Heatmap grid(int nx, int ny, double fill) {
  Heatmap m;
  m.nx = nx;
  m.ny = ny;
  m.values.assign(static_cast<std::size_t>(nx) * ny, fill);
  return m;
}

TEST(HeatmapGrid, ReductionKeepsALoneFailingCell) {
  Heatmap m = grid(1001, 1001, 0.0);
  m.palette = Palette::kCategorical;
  m.category_labels = {"PASS", "NO_FIX", "WRONG_FIX"};
  m.values[500 * 1001 + 777] = 2.0;
  const ColourGrid g = heatmap_colour_grid(m, 480, 470, "t");
  EXPECT_EQ(g.nx, 480);
  EXPECT_EQ(g.ny, 470);
  EXPECT_EQ(std::count(g.values.begin(), g.values.end(), 2.0), 1);
  // In the right place: the block whose fine-cell range [j n / m, (j + 1) n / m)
  // holds cell (777, 500).
  auto block_of = [](int cell, int n, int m) {
    int j = 0;
    while ((j + 1) * static_cast<long long>(n) / m <= cell) ++j;
    return j;
  };
  const int bx = block_of(777, 1001, 480), by = block_of(500, 1001, 470);
  EXPECT_EQ(g.values[static_cast<std::size_t>(by) * 480 + bx], 2.0);
}

TEST(HeatmapGrid, SmallGridsAreNotResampled) {
  Heatmap m = grid(3, 2, 1.0);
  m.values = {1, 2, 3, 4, 5, 6};
  const ColourGrid g = heatmap_colour_grid(m, 500, 500, "t");
  EXPECT_EQ(g.nx, 3);
  EXPECT_EQ(g.ny, 2);
  EXPECT_EQ(g.values, m.values);
  EXPECT_DOUBLE_EQ(g.range.lo, 1.0);
  EXPECT_DOUBLE_EQ(g.range.hi, 6.0);
}

TEST(HeatmapGrid, BlankOnlyWhereTheWholeBlockIsBlank) {
  Heatmap m = grid(4, 4, kNaN);
  m.values[0] = 1.0;  // block (0,0) of a 2x2 reduction has one value
  const ColourGrid g = heatmap_colour_grid(m, 2, 2, "t");
  EXPECT_EQ(g.values[0], 1.0);
  EXPECT_TRUE(std::isnan(g.values[1]) && std::isnan(g.values[2]) && std::isnan(g.values[3]));
  EXPECT_TRUE(g.any_blank);
}

TEST(HeatmapGrid, SequentialKeepsTheWorstAndDivergingTheFurthest) {
  Heatmap m = grid(4, 1, 0.0);
  m.values = {0.1, 9.0, -5.0, 1.0};
  EXPECT_EQ(heatmap_colour_grid(m, 1, 1, "t").values[0], 9.0);
  m.palette = Palette::kDiverging;
  m.values = {0.1, 2.0, -5.0, 1.0};
  const ColourGrid g = heatmap_colour_grid(m, 1, 1, "t");
  EXPECT_EQ(g.values[0], -5.0);
  EXPECT_DOUBLE_EQ(g.range.lo, -5.0);  // symmetric about zero by default
  EXPECT_DOUBLE_EQ(g.range.hi, 5.0);
}

TEST(HeatmapGrid, LogScaleClampsNonPositiveAndInfinite) {
  Heatmap m = grid(4, 1, 1.0);
  m.log_scale = true;
  m.values = {0.0, 0.01, 10.0, std::numeric_limits<double>::infinity()};
  const ColourGrid g = heatmap_colour_grid(m, 10, 10, "t");
  EXPECT_DOUBLE_EQ(g.range.lo, -2.0);
  EXPECT_DOUBLE_EQ(g.range.hi, 1.0);
  EXPECT_DOUBLE_EQ(g.values[0], -2.0);  // zero error drawn at the low end, not blank
  EXPECT_DOUBLE_EQ(g.values[3], 1.0);
  EXPECT_TRUE(g.clipped_low);
  EXPECT_TRUE(g.clipped_high);
}

TEST(HeatmapGrid, ExplicitRangeClampsAndFlatDataWidens) {
  Heatmap m = grid(3, 1, 1.0);
  m.values = {-1.0, 0.5, 3.0};
  m.v_min = 0.0;
  m.v_max = 1.0;
  const ColourGrid g = heatmap_colour_grid(m, 10, 10, "t");
  EXPECT_EQ(g.values, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_TRUE(g.clipped_low && g.clipped_high);
  const ColourGrid flat = heatmap_colour_grid(grid(2, 2, 7.0), 10, 10, "t");
  EXPECT_LT(flat.range.lo, 7.0);
  EXPECT_GT(flat.range.hi, 7.0);
  EXPECT_FALSE(flat.clipped_low || flat.clipped_high);
}

TEST(HeatmapGrid, RejectsBadInput) {
  EXPECT_THROW(heatmap_colour_grid(grid(0, 0, 1.0), 10, 10, "t"), InputError);
  Heatmap short_values = grid(2, 2, 1.0);
  short_values.values.pop_back();
  EXPECT_THROW(heatmap_colour_grid(short_values, 10, 10, "t"), InputError);
  Heatmap inverted = grid(2, 2, 1.0);
  inverted.v_min = 2.0;
  inverted.v_max = 1.0;
  EXPECT_THROW(heatmap_colour_grid(inverted, 10, 10, "t"), InputError);
  Heatmap nan_extent = grid(2, 2, 1.0);
  nan_extent.x1 = kNaN;
  EXPECT_THROW(heatmap_colour_grid(nan_extent, 10, 10, "t"), InputError);
  Heatmap cat = grid(2, 2, 0.0);
  cat.palette = Palette::kCategorical;
  cat.category_labels = {"PASS"};
  cat.values[3] = -1.0;
  EXPECT_THROW(heatmap_colour_grid(cat, 10, 10, "t"), InputError);
  cat.values[3] = kNaN;  // blank is fine
  EXPECT_NO_THROW(heatmap_colour_grid(cat, 10, 10, "t"));
}

}  // namespace
}  // namespace lblcheck::reports
