// Region matching on hand-made sweeps of a 10 x 10 grid of 1 m cells: the
// statuses, the shared area across refinement levels, and the refusals.
#include <gtest/gtest.h>

#include <initializer_list>
#include <string>
#include <utility>

#include "core/errors.h"
#include "diff/region_diff.h"
#include "diff/signature_diff.h"

namespace lblcheck::diff {
namespace {

using sweep::Attribution;
using sweep::CellKey;
using sweep::CellResult;
using sweep::Verdict;

SweepFolder folder(int max_level = 1) {
  SweepFolder f;
  f.dir = "synthetic";
  f.grid.x0_m = 0, f.grid.y0_m = 0, f.grid.x1_m = 10, f.grid.y1_m = 10;
  f.grid.nx = f.grid.ny = 10;
  f.grid.dx_m = f.grid.dy_m = 1.0;
  f.grid.max_level = max_level;
  return f;
}

// Every base cell of the grid passes except `failing` (level-0 keys), whose
// cells fail with `a`.
SweepFolder with_failing(std::initializer_list<std::pair<int, int>> failing,
                         Attribution a = Attribution::kEstimatorDefect) {
  SweepFolder f = folder();
  for (int ix = 0; ix < 10; ++ix) {
    for (int iy = 0; iy < 10; ++iy) {
      CellResult c;
      c.key = {0, ix, iy};
      c.x_m = ix + 0.5, c.y_m = iy + 0.5;
      for (const auto& [fx, fy] : failing) {
        if (fx == ix && fy == iy) c.verdict = Verdict::kNoFix, c.attribution = a;
      }
      f.cells.push_back(c);
    }
  }
  return f;
}

TEST(RegionDiff, TheSameFailuresAreUnchanged) {
  const SweepFolder a = with_failing({{4, 4}, {4, 5}});
  const SweepDiff d = diff_sweeps(a, a);
  ASSERT_EQ(d.changes.size(), 1u);
  EXPECT_EQ(d.changes[0].status, RegionStatus::kSame);
  EXPECT_DOUBLE_EQ(d.changes[0].iou, 1.0);
  EXPECT_FALSE(d.anything_new());
}

TEST(RegionDiff, ANewRegionAFixedOneAndAGrownOne) {
  const SweepFolder before = with_failing({{1, 1}, {7, 7}});
  const SweepFolder after = with_failing({{1, 1}, {1, 2}, {4, 8}});
  const SweepDiff d = diff_sweeps(before, after);
  EXPECT_EQ(d.count(RegionStatus::kGrown), 1);  // (1,1) -> (1,1)+(1,2)
  EXPECT_EQ(d.count(RegionStatus::kNew), 1);    // (4,8)
  EXPECT_EQ(d.count(RegionStatus::kFixed), 1);  // (7,7)
  EXPECT_TRUE(d.anything_new());
  for (const RegionChange& c : d.changes) {
    if (c.status != RegionStatus::kGrown) continue;
    EXPECT_DOUBLE_EQ(c.area_before_m2, 1.0);
    EXPECT_DOUBLE_EQ(c.area_after_m2, 2.0);
    EXPECT_DOUBLE_EQ(c.shared_m2, 1.0);
    EXPECT_DOUBLE_EQ(c.new_area_m2, 1.0);
    EXPECT_DOUBLE_EQ(c.iou, 0.5);
  }
}

TEST(RegionDiff, AShrunkRegionIsNothingNew) {
  const SweepDiff d = diff_sweeps(with_failing({{3, 3}, {3, 4}}), with_failing({{3, 3}}));
  ASSERT_EQ(d.changes.size(), 1u);
  EXPECT_EQ(d.changes[0].status, RegionStatus::kShrunk);
  EXPECT_FALSE(d.anything_new());
}

TEST(RegionDiff, AConfidentWrongFixWhereTheEstimatorDeclinedBeforeIsWorse) {
  const SweepFolder before = with_failing({{2, 2}, {2, 3}});
  SweepFolder after = before;
  for (CellResult& c : after.cells)
    if (c.key == CellKey{0, 2, 3}) c.verdict = Verdict::kWrongFix;  // same area, worse verdict
  const SweepDiff d = diff_sweeps(before, after);
  ASSERT_EQ(d.changes.size(), 1u);
  EXPECT_EQ(d.changes[0].status, RegionStatus::kWorse);
  EXPECT_DOUBLE_EQ(d.changes[0].worse_m2, 1.0);
  EXPECT_TRUE(d.anything_new());
  // The other way round (a wrong fix now declined) is no regression.
  const SweepDiff back = diff_sweeps(after, before);
  EXPECT_EQ(back.changes[0].status, RegionStatus::kSame);
  EXPECT_FALSE(back.anything_new());
}

TEST(RegionDiff, ADefectWhereTheGeometryFailedBeforeIsNew) {
  const SweepDiff d = diff_sweeps(with_failing({{5, 5}}, Attribution::kGeometryLimit),
                                  with_failing({{5, 5}}, Attribution::kEstimatorDefect));
  EXPECT_EQ(d.count(RegionStatus::kNew), 1);
  EXPECT_EQ(d.count(RegionStatus::kFixed), 1);
}

TEST(RegionDiff, AreaIsSharedAcrossRefinementLevels) {
  // BEFORE: base cell (5,5) fails whole. AFTER: it was refined into 3 x 3
  // children and only the middle row fails: a third of it, still inside.
  const SweepFolder before = with_failing({{5, 5}});
  SweepFolder after = with_failing({});
  std::erase_if(after.cells, [](const CellResult& c) { return c.key == CellKey{0, 5, 5}; });
  for (int cx = 15; cx < 18; ++cx) {
    for (int cy = 15; cy < 18; ++cy) {
      CellResult c;
      c.key = {1, cx, cy};
      c.x_m = (cx + 0.5) / 3.0, c.y_m = (cy + 0.5) / 3.0;
      if (cy == 16) c.verdict = Verdict::kNoFix, c.attribution = Attribution::kEstimatorDefect;
      after.cells.push_back(c);
    }
  }
  const SweepDiff d = diff_sweeps(before, after);
  ASSERT_EQ(d.changes.size(), 1u);
  const RegionChange& c = d.changes[0];
  EXPECT_EQ(c.status, RegionStatus::kShrunk);
  EXPECT_NEAR(c.shared_m2, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(c.iou, 1.0 / 3.0, 1e-12);
  // And the other way round the finer failures grew into the whole cell.
  const SweepDiff back = diff_sweeps(after, before);
  ASSERT_EQ(back.changes.size(), 1u);
  EXPECT_EQ(back.changes[0].status, RegionStatus::kGrown);
  EXPECT_NEAR(back.changes[0].new_area_m2, 2.0 / 3.0, 1e-12);
}

TEST(RegionDiff, DifferentGridsAreRefused) {
  SweepFolder other = with_failing({});
  other.grid.max_level = 3;
  EXPECT_THROW(diff_sweeps(with_failing({}), other), InputError);
}

TEST(RegionDiff, OtherReplyTimesOrToleranceAreRefusedNamingTheKey) {
  // AFTER with exact times would make the image-method hole look fixed.
  SweepFolder before = with_failing({{5, 5}}), after = with_failing({});
  before.experiment["times"] = "image";
  after.experiment["times"] = "exact";
  try {
    diff_sweeps(before, after);
    FAIL() << "compared sweeps of other reply times";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("times"), std::string::npos) << e.what();
  }
  after.experiment["times"] = "image";
  EXPECT_NO_THROW(diff_sweeps(before, after));
}

TEST(SignatureDiff, NewGoneAndStillBySignature) {
  FuzzFolder before, after;
  before.failures = {{"exact/NO_FIX", "exact", "NO_FIX", "", "", ""},
                     {"noise/NO_FIX", "noise", "NO_FIX", "", "", ""}};
  after.failures = {{"noise/NO_FIX", "noise", "NO_FIX", "", "", ""},
                    {"prior/WRONG_FIX", "prior", "WRONG_FIX", "", "", ""}};
  const FuzzDiff d = diff_fuzz(before, after);
  EXPECT_EQ(d.count("new"), 1);
  EXPECT_EQ(d.count("still"), 1);
  EXPECT_EQ(d.count("gone"), 1);
  EXPECT_TRUE(d.anything_new());
  EXPECT_EQ(d.changes.front().failure.signature, "prior/WRONG_FIX");
  EXPECT_FALSE(diff_fuzz(after, after).anything_new());
}

}  // namespace
}  // namespace lblcheck::diff
