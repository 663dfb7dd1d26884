// Sweeps of the real estimators: the built-in paper-like hole at the centre,
// the reference estimator clean, and each deliberately broken test plugin
// found where its defect was planted (small areas, short fix timeouts).
#include <gtest/gtest.h>

#include "lblcheck_test_plugins.h"
#include "scenarios/scenario.h"
#include "sweep/regions.h"
#include "sweep/sweep_runner.h"
#include "tests/support/paper_scenario.h"
#include "transport/estimator_client.h"

namespace lblcheck::sweep {
namespace {

using test_support::paper;

struct Swept {
  SweepResult result;
  std::vector<Region> regions;
};

Swept sweep_of(const std::string& spec, SweepOptions o, double timeout_s = 1.0) {
  EstimatorOptions eo;
  eo.fix_timeout_s = timeout_s;
  const ClientFactory factory = [spec, eo] { return open_estimator(spec, eo); };
  if (o.threads == 0) o.threads = 2;
  Swept s{run_sweep(paper(), o, factory, spec, {}), {}};
  s.regions = find_regions(s.result.grid, s.result.cells);
  return s;
}

SweepOptions area(double x0, double y0, double x1, double y1, double spacing_m, int levels = 0) {
  SweepOptions o;
  o.area = std::array<double, 4>{x0, y0, x1, y1};
  o.spacing_m = spacing_m;
  o.refine_levels = levels;
  return o;
}

bool contains(const Region& r, double x, double y) {
  return r.bbox_m[0] <= x && x <= r.bbox_m[2] && r.bbox_m[1] <= y && y <= r.bbox_m[3];
}

int count(const Region& r, Verdict v) {
  return r.verdict_counts[static_cast<int>(v)];
}

TEST(SweepEstimators, PaperLikeWithExactTimesHasAnEstimatorDefectHoleAtTheCentre) {
  SweepOptions o;
  o.spacing_m = 5;
  o.refine_levels = 1;
  const Swept s = sweep_of("builtin:paper-like", o);
  ASSERT_TRUE(s.result.complete);
  ASSERT_FALSE(s.regions.empty());
  const Region& r = s.regions.front();
  EXPECT_EQ(r.attribution, Attribution::kEstimatorDefect);
  EXPECT_TRUE(contains(r, 50, 50));
  EXPECT_GT(count(r, Verdict::kNoFix), 0);
  // The documented defect: a disc of radius ~5 m (stall_threshold_m).
  EXPECT_LT(r.bbox_m[2] - r.bbox_m[0], 14.0);
}

TEST(SweepEstimators, PaperLikeFixedByItsOptionHasNoDefect) {
  SweepOptions o = area(40, 40, 60, 60, 2);
  EstimatorOptions eo;
  eo.options["stall_threshold_m"] = "0";
  const ClientFactory factory = [eo] { return open_estimator("builtin:paper-like", eo); };
  const SweepResult r = run_sweep(paper(), o, factory, "fixed", {});
  EXPECT_TRUE(find_regions(r.grid, r.cells).empty());
}

TEST(SweepEstimators, ReferenceHasNoRegion) {
  SweepOptions o;
  o.spacing_m = 5;
  o.refine_levels = 1;
  const Swept s = sweep_of("builtin:reference", o);
  ASSERT_TRUE(s.result.complete);
  EXPECT_TRUE(s.regions.empty());
}

TEST(SweepEstimators, CrashNearBeaconIsACrashRegionAtBeaconOne) {
  // A generous fix deadline: a crash ends a fix at once, but a sanitizer build
  // of the plugin host spends seconds symbolising its report first, and a
  // short deadline would turn the crash into a TIMEOUT.
  const Swept s = sweep_of(test_plugins::kCrashNearBeacon, area(0, 0, 8, 8, 1), 10.0);
  ASSERT_EQ(s.regions.size(), 1u);
  const Region& r = s.regions[0];
  EXPECT_EQ(r.attribution, Attribution::kEstimatorDefect);
  EXPECT_GT(count(r, Verdict::kCrash), 0);
  EXPECT_TRUE(contains(r, 1, 1));
  EXPECT_LE(r.bbox_m[2], 4.0);  // planted within 3 m of (0, 0)
  for (const CellResult& c : s.result.cells) {
    if (c.verdict == Verdict::kCrash) EXPECT_LT(std::hypot(c.x_m, c.y_m), 3.0);
  }
}

TEST(SweepEstimators, HangInBoxIsATimeoutRegionOverTheBox) {
  const Swept s = sweep_of(test_plugins::kHangInBox, area(58, 28, 66, 36, 1), 0.3);
  ASSERT_EQ(s.regions.size(), 1u);
  const Region& r = s.regions[0];
  EXPECT_EQ(count(r, Verdict::kTimeout), 16);  // cell centres 60.5 .. 63.5 in both axes
  EXPECT_EQ(r.bbox_m, (std::array<double, 4>{60, 30, 64, 34}));
}

TEST(SweepEstimators, NanOnDiagonalIsInvalidOnlyOnTheDiagonal) {
  const Swept s = sweep_of(test_plugins::kNanOnDiagonal, area(44, 44, 56, 56, 1));
  int invalid = 0;
  for (const CellResult& c : s.result.cells) {
    if (c.verdict == Verdict::kInvalid) {
      ++invalid;
      EXPECT_LT(std::abs(c.x_m - c.y_m), 0.5);
      EXPECT_EQ(c.attribution, Attribution::kEstimatorDefect);
    } else {
      EXPECT_EQ(c.verdict, Verdict::kPass);
    }
  }
  EXPECT_EQ(invalid, 12);
  ASSERT_FALSE(s.regions.empty());
  EXPECT_EQ(s.regions[0].attribution, Attribution::kEstimatorDefect);
}

TEST(SweepEstimators, MirrorPickIsAWrongFixRegionNorthOf70m) {
  const Swept s = sweep_of(test_plugins::kMirrorPick, area(40, 60, 60, 80, 2));
  ASSERT_EQ(s.regions.size(), 1u);
  const Region& r = s.regions[0];
  EXPECT_GT(count(r, Verdict::kWrongFix), 0);
  EXPECT_NEAR(r.bbox_m[1], 70.0, 1e-9);
  EXPECT_NEAR(r.bbox_m[3], 80.0, 1e-9);
  EXPECT_GT(s.result.cells[r.worst_cell].err_m, 100.0);  // mirrored across y = 0
}

TEST(SweepEstimators, HardcodedSoundSpeedIsWrongEverywhereButTheCentre) {
  const Swept s = sweep_of(test_plugins::kHardcodedSoundSpeed, area(40, 40, 60, 60, 4));
  ASSERT_FALSE(s.regions.empty());
  EXPECT_EQ(s.regions[0].attribution, Attribution::kEstimatorDefect);
  EXPECT_GT(count(s.regions[0], Verdict::kWrongFix), 0);
  for (const CellResult& c : s.result.cells) {
    const bool centre = std::abs(c.x_m - 50) < 1e-9 && std::abs(c.y_m - 50) < 1e-9;
    EXPECT_EQ(c.verdict, centre ? Verdict::kPass : Verdict::kWrongFix) << c.x_m << "," << c.y_m;
  }
}

TEST(SweepEstimators, ReferencePluginOutOfProcessMatchesBuiltin) {
  const Swept plugin = sweep_of(test_plugins::kReferencePlugin, area(10, 10, 30, 30, 5));
  EXPECT_TRUE(plugin.regions.empty());
  EXPECT_EQ(plugin.result.cells.size(), 16u);
}

}  // namespace
}  // namespace lblcheck::sweep
