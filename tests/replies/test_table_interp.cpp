// The paper's bilinear interpolation: properties over random tables and
// positions, and the interpolation error of an exact table against closed
// forms (convexity of the range function, its 1 / r curvature).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "replies/bilinear.h"
#include "replies/interp_error.h"
#include "replies/reply_table.h"
#include "scenarios/scenario.h"
#include "tests/support/paper_scenario.h"

namespace lblcheck {
namespace {

ReplyTable synthetic_table(int nx, int ny, double spacing_m,
                           const std::function<double(double, double)>& time_s) {
  ReplyTable t;
  t.beacons = {Beacon{"B1", Vec3(0, 0, 10)}};
  t.grid =
      TableGrid{-20.0, 5.0, -20.0 + (nx - 1) * spacing_m, 5.0 + (ny - 1) * spacing_m, 10.0, nx, ny};
  t.spacing_m = spacing_m;
  t.entries.resize(t.grid.nodes());
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy)
      t.entries[t.index(ix, iy, 0)] = BeaconReply{true, time_s(t.grid.x_m(ix), t.grid.y_m(iy)), 0};
  return t;
}

rc::Gen<double> gen_unit() {
  return rc::gen::map(rc::gen::inRange(0, 1'000'001), [](int k) { return k / 1e6; });
}

RC_GTEST_PROP(Bilinear, ReproducesALinearFieldExactly, ()) {
  const double a = *rc::gen::inRange(-1000, 1000) / 100.0;
  const double bx = *rc::gen::inRange(-1000, 1000) / 1e5;
  const double by = *rc::gen::inRange(-1000, 1000) / 1e5;
  const double spacing = *rc::gen::element(0.5, 1.0, 5.0, 12.5);
  const int nx = *rc::gen::inRange(2, 12), ny = *rc::gen::inRange(2, 12);
  const auto field = [&](double x, double y) { return a + bx * x + by * y; };
  const ReplyTable t = synthetic_table(nx, ny, spacing, field);
  const double x = t.grid.x0_m + *gen_unit() * (t.grid.x1_m - t.grid.x0_m);
  const double y = t.grid.y0_m + *gen_unit() * (t.grid.y1_m - t.grid.y0_m);
  const BeaconReply r = interpolate_reply(t, 0, x, y);
  RC_ASSERT(r.replied);
  RC_ASSERT(std::abs(r.one_way_s - field(x, y)) <= 1e-12 * (1.0 + std::abs(field(x, y))));
}

RC_GTEST_PROP(Bilinear, StaysWithinTheFourNodeValues, ()) {
  const double t1 = *rc::gen::inRange(0, 100000) / 1e3, t2 = *rc::gen::inRange(0, 100000) / 1e3;
  const double t3 = *rc::gen::inRange(0, 100000) / 1e3, t4 = *rc::gen::inRange(0, 100000) / 1e3;
  const double s = *gen_unit(), t = *gen_unit();
  const double v = bilinear(t1, t2, t3, t4, s, t);
  const double lo = std::min({t1, t2, t3, t4}), hi = std::max({t1, t2, t3, t4});
  RC_ASSERT(v >= lo - 1e-12 * hi);
  RC_ASSERT(v <= hi + 1e-12 * hi);
}

RC_GTEST_PROP(Bilinear, ExactAtNodes, ()) {
  const int nx = *rc::gen::inRange(2, 30), ny = *rc::gen::inRange(2, 30);
  const ReplyTable t =
      synthetic_table(nx, ny, 2.5, [](double x, double y) { return std::hypot(x, y) / 1535.0; });
  const int ix = *rc::gen::inRange(0, nx), iy = *rc::gen::inRange(0, ny);
  const BeaconReply r = interpolate_reply(t, 0, t.grid.x_m(ix), t.grid.y_m(iy));
  RC_ASSERT(r.replied);
  RC_ASSERT(r.one_way_s == t.at(ix, iy, 0).one_way_s);  // bit-exact
}

RC_GTEST_PROP(Bilinear, OutsideTheTableIsNoReply, ()) {
  const ReplyTable t = synthetic_table(5, 7, 5.0, [](double, double) { return 0.01; });
  const double margin = 1e-6 + *gen_unit() * 50.0;
  const double inside_x = t.grid.x0_m + *gen_unit() * 20.0;
  const double inside_y = t.grid.y0_m + *gen_unit() * 30.0;
  const int side = *rc::gen::inRange(0, 4);
  const double x = side == 0 ? t.grid.x0_m - margin : side == 1 ? t.grid.x1_m + margin : inside_x;
  const double y = side == 2 ? t.grid.y0_m - margin : side == 3 ? t.grid.y1_m + margin : inside_y;
  RC_ASSERT(!interpolate_reply(t, 0, x, y).replied);
}

TEST(Bilinear, PaperEquationCornerOrder) {
  // T1 at (x1, y1), T2 at (x2, y1), T3 at (x1, y2), T4 at (x2, y2).
  EXPECT_EQ(bilinear(1, 2, 3, 4, 0, 0), 1);
  EXPECT_EQ(bilinear(1, 2, 3, 4, 1, 0), 2);
  EXPECT_EQ(bilinear(1, 2, 3, 4, 0, 1), 3);
  EXPECT_EQ(bilinear(1, 2, 3, 4, 1, 1), 4);
  EXPECT_DOUBLE_EQ(bilinear(1, 2, 3, 4, 0.5, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(bilinear(0, 0, 0, 8, 0.25, 0.5), 1.0);
}

TEST(Bilinear, NaNAndNoneCornersAreNoReplyNeverBlended) {
  ReplyTable t = synthetic_table(3, 3, 10.0, [](double x, double) { return 0.01 + x * 1e-4; });
  EXPECT_FALSE(interpolate_reply(t, 0, std::nan(""), 10.0).replied);
  EXPECT_FALSE(interpolate_reply(t, 1, -10.0, 10.0).replied);  // no such beacon
  t.entries[t.index(1, 1, 0)] = BeaconReply{};                 // the centre node: none
  EXPECT_FALSE(interpolate_reply(t, 0, -15.0, 10.0).replied);  // a cell with that corner
  EXPECT_FALSE(interpolate_reply(t, 0, -10.0, 15.0).replied);  // on its node
  // On the cell's edge away from the none corner the corner has no weight.
  const BeaconReply edge = interpolate_reply(t, 0, -15.0, 5.0);
  ASSERT_TRUE(edge.replied);
  EXPECT_DOUBLE_EQ(edge.one_way_s, 0.01 - 15.0 * 1e-4);
  // A later arrival in a weighted corner marks the interpolated reply.
  t.entries[t.index(2, 2, 0)] = BeaconReply{true, 0.02, 2};
  EXPECT_EQ(interpolate_reply(t, 0, 0.0, 20.0).label(), "bounce:2");
}

TEST(Bilinear, RoundTripIsTwiceOneWayPlusTurnaround) {
  const ReplyTable t =
      synthetic_table(3, 3, 10.0, [](double x, double y) { return 0.02 + (x + y) * 1e-5; });
  const double one_way = interpolate_reply(t, 0, -13.0, 12.0).one_way_s;
  EXPECT_EQ(table_round_trip_s(t, 0, -13.0, 12.0, 0.0), 2.0 * one_way);
  EXPECT_EQ(table_round_trip_s(t, 0, -13.0, 12.0, 0.003), 2.0 * one_way + 0.003);
  EXPECT_TRUE(std::isnan(table_round_trip_s(t, 0, 100.0, 12.0, 0.0)));
}

using test_support::paper;

TEST(InterpError, CellNextToABeaconMatchesTheClosedForm) {
  // Beacon B1 on the corner node (0, 0) at the table's depth: in the first
  // cell r = 0, h, h, h sqrt(2) at the corners, so at the centre the table
  // gives h (2 + sqrt 2) / 4 against the true h / sqrt 2.
  const double h = 5.0;
  const ReplyTable t = build_reply_table(paper(), {"exact", std::nan(""), h, 1});
  const double got_m = interpolate_reply(t, 0, h / 2, h / 2).one_way_s * 1535.0;
  EXPECT_NEAR(got_m, h * (2.0 + std::sqrt(2.0)) / 4.0, 1e-12);
  EXPECT_NEAR(got_m - h / std::sqrt(2.0), 0.1464 * h, 1e-3 * h);
}

TEST(InterpError, PositiveByConvexityBoundedByCurvatureAndLargestNearTheBeacon) {
  const double h = 10.0;
  const ReplyTable t = build_reply_table(paper(), {"exact", std::nan(""), h, 2});
  const InterpErrorResult r = interpolation_error(t, 10, 2);
  EXPECT_EQ(r.fine.nx, 101);
  ASSERT_EQ(r.beacons.size(), 4u);
  for (const InterpErrorMap& map : r.beacons) {
    EXPECT_EQ(map.no_reply_points, 0u);
    for (int iy = 0; iy < r.fine.ny; ++iy) {
      for (int ix = 0; ix < r.fine.nx; ++ix) {
        const double e_m = map.error_s[iy * r.fine.nx + ix] * 1535.0;
        const double dist = (r.fine.node_end_m(ix, iy) - map.beacon.pos_end_m).norm();
        // Jensen: the weights are a convex combination and r is convex.
        ASSERT_GE(e_m, -1e-9);
        // |error| <= h^2 / 8 (|r_xx| + |r_yy|), and r_xx + r_yy = 1 / r.
        if (dist > 3 * h) {
          ASSERT_LE(e_m, h * h / (8.0 * (dist - h * std::sqrt(2.0))) + 1e-9);
        }
      }
    }
    EXPECT_LT(map.max_distance_to_beacon_m, h * std::sqrt(2.0));
    EXPECT_GE(map.max_abs_error_s * 1535.0, 0.1464 * h - 1e-3);
    EXPECT_GT(map.rms_error_s, 0.0);
    EXPECT_LT(map.rms_error_s, map.max_abs_error_s);
  }
  // Identical for any thread count.
  const InterpErrorResult one = interpolation_error(t, 10, 1);
  EXPECT_EQ(one.beacons[2].error_s, r.beacons[2].error_s);
}

}  // namespace
}  // namespace lblcheck
