// Reply-time tables of the paper's scenario against the physics: at 0.005 V
// every entry is the direct path, late by at most the ramp delay; at 0.013 V
// the direct path cannot trigger beyond 1 / 0.013 = 76.9 m (Q R / r < level).
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "replies/reply_table.h"
#include "scenarios/scenario.h"
#include "tests/support/paper_scenario.h"

namespace lblcheck {
namespace {

using test_support::paper;

double range_m(const ReplyTable& table, int ix, int iy, std::size_t b) {
  return (table.grid.node_end_m(ix, iy) - table.beacons[b].pos_end_m).norm();
}

TEST(TablePaper, AtTheLowLevelEveryEntryIsTheDirectPathWithinTheRampDelay) {
  const ReplyTable table = build_reply_table(paper(), {"image", 0.005, 5.0, 2});
  ASSERT_EQ(table.grid.nx, 21);
  ASSERT_EQ(table.grid.ny, 21);
  ASSERT_EQ(table.entries.size(), 21u * 21u * 4u);
  const double ramp_s = 3.0 / 12000.0;
  for (int ix = 0; ix < table.grid.nx; ++ix) {
    for (int iy = 0; iy < table.grid.ny; ++iy) {
      for (std::size_t b = 0; b < 4; ++b) {
        const BeaconReply& e = table.at(ix, iy, b);
        ASSERT_TRUE(e.is_direct()) << ix << "," << iy << " beacon " << b << ": " << e.label();
        const double late_s = e.one_way_s - range_m(table, ix, iy, b) / 1535.0;
        EXPECT_GE(late_s, -1e-12);
        EXPECT_LE(late_s, ramp_s + 1e-12);
      }
    }
  }
}

TEST(TablePaper, AtTheHighLevelTheDirectPathDoesNotTriggerBeyondOneOverTheLevel) {
  const ReplyTable table = build_reply_table(paper(), {"image", 0.013, 10.0, 2});
  const double r_limit_m = 1.0 / 0.013;  // 76.9 m
  int far = 0, near_direct = 0;
  for (int ix = 0; ix < table.grid.nx; ++ix) {
    for (int iy = 0; iy < table.grid.ny; ++iy) {
      for (std::size_t b = 0; b < 4; ++b) {
        const BeaconReply& e = table.at(ix, iy, b);
        const double r = range_m(table, ix, iy, b);
        if (r > r_limit_m) {
          ++far;
          EXPECT_FALSE(e.is_direct()) << "r = " << r << " m: " << e.label();
          if (e.replied) {
            EXPECT_GT(e.one_way_s, r / 1535.0);  // a later arrival: too late
          }
        } else if (r < 60.0) {
          near_direct += e.is_direct();
        }
      }
    }
  }
  EXPECT_GT(far, 50);          // the test covers the far part of the square
  EXPECT_GT(near_direct, 50);  // and the near part still triggers on the direct path
}

TEST(TablePaper, ExactTablesAreDistanceOverSpeed) {
  const ReplyTable table = build_reply_table(paper(), {"exact", std::nan(""), 20.0, 1});
  EXPECT_EQ(table.model, "exact");
  EXPECT_TRUE(std::isnan(table.trigger_level));
  for (int ix = 0; ix < table.grid.nx; ++ix)
    for (int iy = 0; iy < table.grid.ny; ++iy)
      for (std::size_t b = 0; b < 4; ++b)
        EXPECT_EQ(table.at(ix, iy, b).one_way_s, range_m(table, ix, iy, b) / 1535.0);
}

TEST(TablePaper, IdenticalForAnyThreadCount) {
  const ReplyTable one = build_reply_table(paper(), {"image", 0.01, 10.0, 1});
  const ReplyTable three = build_reply_table(paper(), {"image", 0.01, 10.0, 3});
  ASSERT_EQ(one.entries.size(), three.entries.size());
  for (std::size_t i = 0; i < one.entries.size(); ++i) {
    EXPECT_EQ(one.entries[i].one_way_s, three.entries[i].one_way_s);
    EXPECT_EQ(one.entries[i].label(), three.entries[i].label());
  }
}

TEST(TablePaper, GridNodesIncludeBothEdges) {
  const TableGrid grid = table_grid_over(paper().grid, 1.0);
  EXPECT_EQ(grid.nx, 101);
  EXPECT_EQ(grid.ny, 101);
  EXPECT_EQ(grid.x_m(0), 0.0);
  EXPECT_EQ(grid.x_m(100), 100.0);
  EXPECT_EQ(grid.y_m(37), 37.0);
  EXPECT_EQ(grid.depth_m, 10.0);
}

TEST(TablePaper, BadOptionsAreInputErrors) {
  EXPECT_THROW(table_grid_over(paper().grid, 3.0), InputError);  // 3 does not divide 100
  EXPECT_THROW(table_grid_over(paper().grid, 0.0), InputError);
  EXPECT_THROW(table_grid_over(paper().grid, std::nan("")), InputError);
  EXPECT_THROW(table_grid_over(paper().grid, 1e-5), InputError);  // too many nodes
  EXPECT_THROW(build_reply_table(paper(), {"sonar", 0.005, 5.0, 1}), InputError);
  EXPECT_THROW(build_reply_table(paper(), {"image", std::nan(""), 5.0, 1}), InputError);
  EXPECT_THROW(build_reply_table(paper(), {"image", -1.0, 5.0, 1}), InputError);
  EXPECT_THROW(build_reply_table(paper(), {"image", 0.005, 5.0, -2}), InputError);
}

}  // namespace
}  // namespace lblcheck
