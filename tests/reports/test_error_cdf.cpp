// The error CDF figure's data: a staircase from 0 to 1 over the sorted
// errors, the median and p95 marked with the values summary.json gives.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "reports/error_cdf.h"

namespace lblcheck::reports {
namespace {

TEST(ErrorCdf, AStaircaseOverTheSortedErrorsWithTheMedianAndP95Marked) {
  const std::vector<double> errors_m{0.3, 0.1, std::numeric_limits<double>::quiet_NaN(), 0.2, 0.4};
  std::vector<Eigen::Vector2d> as_vectors;
  for (const double e : errors_m) as_vectors.emplace_back(e, 0.0);
  const HorizontalErrorStats stats = horizontal_error_stats(as_vectors);
  const LinePlot plot = error_cdf_plot(errors_m, stats, "t");
  ASSERT_EQ(plot.series.size(), 1u);
  const Series& cdf = plot.series[0];
  // 4 finite errors: from (0, 0), two points per step, ending at 1.
  ASSERT_EQ(cdf.x.size(), 1u + 2u * 4u);
  EXPECT_DOUBLE_EQ(cdf.y.back(), 1.0);
  for (std::size_t i = 1; i < cdf.x.size(); ++i) {
    EXPECT_GE(cdf.x[i], cdf.x[i - 1]) << "sorted";
    EXPECT_GE(cdf.y[i], cdf.y[i - 1]) << "non-decreasing";
  }
  EXPECT_DOUBLE_EQ(cdf.x[1], 0.1);
  EXPECT_DOUBLE_EQ(cdf.y[2], 0.25) << "a quarter of the fixes within 0.1 m";
  ASSERT_EQ(plot.vlines.size(), 2u);
  EXPECT_DOUBLE_EQ(plot.vlines[0].value, stats.median_m);
  EXPECT_EQ(plot.vlines[0].label, "median 0.25 m");
  EXPECT_DOUBLE_EQ(plot.vlines[1].value, stats.p95_m);
  EXPECT_NE(plot.title.find("4 fixes"), std::string::npos) << plot.title;
}

TEST(ErrorCdf, NoFixesIsALabelledEmptyFigure) {
  const LinePlot plot = error_cdf_plot({}, horizontal_error_stats({}), "t");
  ASSERT_EQ(plot.series.size(), 1u);
  EXPECT_EQ(plot.series[0].label, "no fixes");
  EXPECT_TRUE(plot.vlines.empty());
}

}  // namespace
}  // namespace lblcheck::reports
