// One-way replies from any source: at rest with perfect clocks the source's
// one-way times bit for bit; clock errors add what the clock model says; a
// moving vehicle's one leg against the quadratic, and the iteration that the
// acoustic models get against it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/vehicle_motion.h"
#include "replies/one_way_replies.h"
#include "replies/reply_source_factory.h"
#include "scenarios/scenario.h"
#include "tests/replies/opaque_source.h"
#include "tests/support/paper_scenario.h"

namespace lblcheck {
namespace {

using test_support::paper;

using test_support::Opaque;

TEST(OneWayReplies, AtRestWithPerfectClocksTheyAreTheSourcesTimes) {
  const auto image = make_reply_source("image", paper(), 0.005);
  const Vec3 p(30, 60, 10);
  const std::vector<BeaconReply> still = image->replies(p);
  const auto one_way = one_way_replies(*image, p, VehicleMotion{}, 42.0, {0.0}, OneWayClocks{});
  ASSERT_EQ(one_way.size(), still.size());
  for (size_t b = 0; b < still.size(); ++b) {
    EXPECT_EQ(one_way[b].replied, still[b].replied);
    EXPECT_EQ(one_way[b].legs.out_s, still[b].one_way_s);
    EXPECT_EQ(one_way[b].legs.twtt_s(0.02), 2 * still[b].one_way_s + 0.02);
    EXPECT_EQ(one_way[b].label(), still[b].label());
  }
}

TEST(OneWayReplies, ClockErrorsAddToTheMeasuredTime) {
  const auto exact = make_reply_source("exact", paper(), 0.005);
  const Vec3 p(30, 60, 10);
  OneWayClocks clocks;
  clocks.vehicle = {2e-4, 0.0, 0.0};
  clocks.beacons.assign(4, ClockError{});
  clocks.beacons[2] = {-3e-4, 0.0, 0.0};  // B3 behind: transmits late
  const auto r = one_way_replies(*exact, p, VehicleMotion{}, 10.0, {0.1}, clocks);
  const std::vector<BeaconReply> still = exact->replies(p);
  for (size_t b = 0; b < 4; ++b) {
    const double expected = still[b].one_way_s + 2e-4 + (b == 2 ? 3e-4 : 0.0);
    EXPECT_NEAR(r[b].legs.out_s, expected, 1e-15) << "beacon " << b;
  }
}

TEST(OneWayReplies, AMovingVehicleHearsEachBeaconWhereItHasGotTo) {
  const auto exact = make_reply_source("exact", paper(), 0.005);
  const Opaque opaque(*exact);
  const Vec3 p(20, 70, 10);
  const VehicleMotion m = motion_along(Vec3(1.5, -2.0, 0.0));
  OneWayClocks clocks;
  clocks.beacons.assign(4, ClockError{5e-4, 0.1, 0.0});
  const double t0_s = 100.0, delay_s = 0.05;
  const auto closed = one_way_replies(*exact, p, m, t0_s, {delay_s}, clocks);
  const auto iterated = one_way_replies(opaque, p, m, t0_s, {delay_s}, clocks);
  for (size_t b = 0; b < 4; ++b) {
    // The signal leaves when the beacon's clock reads t0 + delay; c u =
    // |p + v (sent + u) - beacon| by hand, solved by fixed-point iteration.
    const double sent_s = transmit_after_s(clocks.beacons[b], t0_s, delay_s);
    const Vec3 beacon = paper().beacons[b].pos_end_m;
    double u = (p - beacon).norm() / 1535.0;
    for (int k = 0; k < 50; ++k)
      u = (p + m.velocity_end_mps * (sent_s + u) - beacon).norm() / 1535.0;
    const double by_hand = (sent_s - delay_s) + u;
    EXPECT_NEAR(closed[b].legs.out_s, by_hand, 1e-14) << "beacon " << b;
    EXPECT_NEAR(iterated[b].legs.out_s, by_hand, 1e-13) << "beacon " << b;
    EXPECT_GT(iterated[b].iterations, 1);
  }
}

}  // namespace
}  // namespace lblcheck
