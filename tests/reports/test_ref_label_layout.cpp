// Labels of vertical reference lines: lines closer than a label's height get
// their labels stacked, never printed over each other; distant ones stay at
// the top.
#include <gtest/gtest.h>

#include "reports/internal/ref_label_layout.h"

namespace lblcheck::reports {
namespace {

constexpr double kHeightPx = 15.0, kGapPx = 8.0;

bool overlap(const RefLabel& a, double drop_a, const RefLabel& b, double drop_b) {
  if (std::abs(a.x_px - b.x_px) >= kHeightPx) return false;
  return drop_a < drop_b + b.length_px && drop_b < drop_a + a.length_px;
}

TEST(RefLabelLayout, DistantLinesKeepTheirLabelsAtTheTop) {
  const auto drops = ref_label_drops_px({{100, 60}, {200, 80}, {400, 40}}, kHeightPx, kGapPx);
  EXPECT_EQ(drops, (std::vector<double>{0, 0, 0}));
}

TEST(RefLabelLayout, CloseLinesStackTheirLabelsWithoutOverlap) {
  // A signal's arrivals: "direct" and a pair 4 px apart, a third 9 px on, a
  // fourth far away; given out of order.
  const std::vector<RefLabel> labels{{109, 50}, {100, 60}, {104, 70}, {300, 40}};
  const auto drops = ref_label_drops_px(labels, kHeightPx, kGapPx);
  for (std::size_t i = 0; i < labels.size(); ++i)
    for (std::size_t j = i + 1; j < labels.size(); ++j)
      EXPECT_FALSE(overlap(labels[i], drops[i], labels[j], drops[j])) << i << " and " << j;
  EXPECT_EQ(drops[1], 0.0) << "the leftmost stays at the top";
  EXPECT_EQ(drops[2], 60.0 + kGapPx) << "right below it";
  EXPECT_EQ(drops[0], 60.0 + kGapPx + 70.0 + kGapPx) << "below both it is near";
  EXPECT_EQ(drops[3], 0.0);
}

}  // namespace
}  // namespace lblcheck::reports
