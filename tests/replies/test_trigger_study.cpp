// The trigger study on the paper's scenario: below the bound every node
// triggers on the direct path; above it the far part of the square does not.
#include <gtest/gtest.h>

#include <cmath>

#include "replies/trigger_study.h"
#include "core/errors.h"
#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

TEST(TriggerStudy, PaperLevelsAgainstTheBound) {
  const Scenario paper = load_scenario("paper");
  const TriggerStudyResult r = run_trigger_study(paper, {"image", 10.0, 2});
  EXPECT_NEAR(r.r_max_m, 100.0 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.level_bound, 1.0 / (100.0 * std::sqrt(2.0)), 1e-12);
  ASSERT_EQ(r.cells.size(), 12u);  // 3 levels x 4 beacons
  for (const TriggerStudyCell& c : r.cells) {
    EXPECT_NEAR(c.direct_fraction + c.later_fraction + c.none_fraction, 1.0, 1e-12);
    EXPECT_EQ(c.nodes, 121u);
    if (c.level == 0.005) {
      EXPECT_EQ(c.direct_fraction, 1.0);
      EXPECT_LE(c.max_range_error_m, 1535.0 * 3.0 / 12000.0 + 1e-9);  // the ramp delay
      EXPECT_GE(c.mean_range_error_m, 0.0);
    }
    if (c.level == 0.013) {
      // Nodes beyond 1 / 0.013 = 76.9 m of the beacon cannot trigger directly.
      EXPECT_GT(c.later_fraction + c.none_fraction, 0.3);
      EXPECT_GT(c.max_range_error_m, 5.0);  // a later arrival: metres of range error
    }
  }
  // The per-beacon fractions of the symmetric square agree.
  EXPECT_EQ(r.cells[8].later_fraction, r.cells[10].later_fraction);
}

TEST(TriggerStudy, RangeErrorMapMatchesTheFractions) {
  const Scenario paper = load_scenario("paper");
  const TriggerStudyResult r = run_trigger_study(paper, {"image", 20.0, 1});
  for (const TriggerStudyCell& c : r.cells) {
    std::size_t nan = 0;
    for (double e : c.range_error_m) nan += std::isnan(e);
    EXPECT_EQ(static_cast<double>(nan) / c.nodes, c.none_fraction);
  }
}

TEST(TriggerStudy, BadOptionsAreInputErrors) {
  const Scenario paper = load_scenario("paper");
  EXPECT_THROW(run_trigger_study(paper, {"exact", 10.0, 1}), InputError);
  EXPECT_THROW(run_trigger_study(paper, {"image", 7.0, 1}), InputError);
  Scenario none = paper;
  none.trigger_levels.clear();
  EXPECT_THROW(run_trigger_study(none, {"image", 10.0, 1}), InputError);
}

}  // namespace
}  // namespace lblcheck
