#include <gtest/gtest.h>

#include <limits>

#include "core/errors.h"
#include "reports/internal/axis_range.h"
#include "reports/internal/axis_ticks.h"

namespace lblcheck::reports {
namespace {

TEST(AxisRange, PadsDataAndHonoursExplicitLimits) {
  RangeAccumulator acc;
  acc.add(std::vector<double>{1.0, std::numeric_limits<double>::quiet_NaN(), 3.0,
                              std::numeric_limits<double>::infinity()});
  const AxisRange r = resolve_range(acc.range(), std::nullopt, std::nullopt, 0.1, "t");
  EXPECT_DOUBLE_EQ(r.lo, 0.8);
  EXPECT_DOUBLE_EQ(r.hi, 3.2);
  const AxisRange fixed = resolve_range(acc.range(), 0.0, 10.0, 0.1, "t");
  EXPECT_DOUBLE_EQ(fixed.lo, 0.0);
  EXPECT_DOUBLE_EQ(fixed.hi, 10.0);
}

TEST(AxisRange, NeverEmptyOrInverted) {
  const AxisRange none = resolve_range(std::nullopt, std::nullopt, std::nullopt, 0.1, "t");
  EXPECT_LT(none.lo, none.hi);
  const AxisRange flat = resolve_range(AxisRange{5e5, 5e5}, std::nullopt, std::nullopt, 0.0, "t");
  EXPECT_LT(flat.lo, 5e5);
  EXPECT_GT(flat.hi, 5e5);
  // One explicit bound beyond all the data.
  const AxisRange beyond = resolve_range(AxisRange{1, 2}, 10.0, std::nullopt, 0.0, "t");
  EXPECT_DOUBLE_EQ(beyond.lo, 10.0);
  EXPECT_GT(beyond.hi, 10.0);
  EXPECT_THROW(resolve_range(std::nullopt, 2.0, 1.0, 0.0, "t"), InputError);
  EXPECT_THROW(resolve_range(std::nullopt, std::numeric_limits<double>::quiet_NaN(), 1.0, 0.0, "t"),
               InputError);
  EXPECT_THROW(resolve_range(AxisRange{-1e308, 1e308}, std::nullopt, std::nullopt, 0.5, "t"),
               InputError);
}

TEST(AxisTicks, NiceStepsAndCleanLabels) {
  EXPECT_DOUBLE_EQ(nice_ticks({0, 100}).step, 20.0);
  EXPECT_DOUBLE_EQ(nice_ticks({0.02, 0.08}).step, 0.01);
  EXPECT_DOUBLE_EQ(nice_ticks({0, 0.026}).step, 0.005);
  EXPECT_EQ(tick_label(0.025, 0.005), "0.025");
  EXPECT_EQ(tick_label(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(tick_label(-1e-18, 0.01), "0.00");
  EXPECT_EQ(tick_label(500020, 20), "500020");
  EXPECT_EQ(tick_label(2e-7, 1e-7), "2e-07");
  EXPECT_EQ(longest_tick_label({-0.026, 0.026}, nice_ticks({-0.026, 0.026})), 5);  // "-0.02"
}

}  // namespace
}  // namespace lblcheck::reports
