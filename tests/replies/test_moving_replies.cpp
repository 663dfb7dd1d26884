// A moving vehicle's replies from any source: the iterated back leg (what
// image, grt and table: get) against the closed form on the exact source,
// the static path unchanged, and the fallback where the triggering arrival
// jumps between iterates.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/ping.h"
#include "replies/moving_replies.h"
#include "replies/reply_source_factory.h"
#include "scenarios/scenario.h"
#include "tests/replies/opaque_source.h"
#include "tests/support/paper_scenario.h"

namespace lblcheck {
namespace {

using test_support::paper;

using test_support::Opaque;

VehicleMotion moving(double vx, double vy, const Vec3& arm = Vec3::Zero()) {
  return motion_along(Vec3(vx, vy, 0.0), arm);
}

TEST(MovingReplies, IteratedBackLegAgreesWithTheClosedForm) {
  const auto exact = make_reply_source("exact", paper(), 0.005);
  ASSERT_NE(exact->straight_lines(), nullptr);
  const Opaque opaque(*exact);
  for (const Vec3& p : {Vec3(50, 50, 10), Vec3(5, 90, 10), Vec3(97, 3, 10)}) {
    for (const VehicleMotion& m :
         {moving(1.5, 0), moving(0, -3), moving(2.1, 2.1, Vec3(1.0, -0.4, 0.2))}) {
      const auto closed = moving_replies(*exact, p, m, 0.01);
      const auto iterated = moving_replies(opaque, p, m, 0.01);
      ASSERT_EQ(closed.size(), iterated.size());
      for (size_t b = 0; b < closed.size(); ++b) {
        EXPECT_EQ(closed[b].iterations, 0);
        EXPECT_GT(iterated[b].iterations, 1);
        EXPECT_LE(iterated[b].iterations, 8) << "a contraction of ratio |v| / c settles fast";
        EXPECT_DOUBLE_EQ(closed[b].legs.out_s, iterated[b].legs.out_s);
        EXPECT_NEAR(closed[b].legs.back_s, iterated[b].legs.back_s, 1e-13);
        EXPECT_TRUE(iterated[b].is_direct());
      }
    }
  }
}

TEST(MovingReplies, AtRestTheSourcesTimesUnchanged) {
  const auto image = make_reply_source("image", paper(), 0.005);
  const Vec3 p(31, 62, 10);
  const auto still = moving_replies(*image, p, VehicleMotion{}, 0.0);
  const auto plain = image->replies(p);
  ASSERT_EQ(still.size(), plain.size());
  for (size_t b = 0; b < plain.size(); ++b) {
    EXPECT_EQ(still[b].legs.twtt_s(0.02), round_trip_s(plain[b].one_way_s, 0.02));
    EXPECT_EQ(still[b].label(), plain[b].label());
  }
}

TEST(MovingReplies, ImageBackLegMovesAsTheRangeDoes) {
  // Where the direct path triggers, the image method's one-way time is the
  // direct path's plus a detection delay of a fraction of a millisecond that
  // varies slowly with range, so the back leg of a moving vehicle differs
  // from its at-rest time by what the closed form says, to within the share
  // that delay has (the reply leaves that much later: under 1 %).
  const auto image = make_reply_source("image", paper(), 0.005);
  const auto exact = make_reply_source("exact", paper(), 0.005);
  const Vec3 p(40, 45, 10);
  const VehicleMotion m = moving(3.0, 0.0);
  const auto img = moving_replies(*image, p, m, 0.0);
  const auto ex = moving_replies(*exact, p, m, 0.0);
  const auto img_rest = image->replies(p);
  const auto ex_rest = exact->replies(p);
  for (size_t b = 0; b < img.size(); ++b) {
    ASSERT_TRUE(img[b].is_direct());
    const double closed_s = ex[b].legs.back_s - ex_rest[b].one_way_s;
    EXPECT_GT(std::abs(closed_s), 5e-5);  // 3 m/s over ~0.05 s: tens of microseconds
    EXPECT_NEAR(img[b].legs.back_s - img_rest[b].one_way_s, closed_s, 0.01 * std::abs(closed_s));
  }
}

// One beacon heard by a reflection 5 ms late west of x = 50 m and by the
// direct path east of it: a vehicle crossing x = 50 during the back leg
// finds no fixed point (west of the line the reply would arrive east of it,
// and the other way round).
class Jump final : public ReplySource {
 public:
  size_t beacon_count() const override { return 1; }
  std::vector<BeaconReply> replies(const Vec3& p) const override {
    BeaconReply r;
    r.replied = true;
    r.one_way_s = p.norm() / 1500.0 + (p.x() > 50.0 ? 0.0 : 0.005);
    r.bounces = p.x() > 50.0 ? 0 : 2;
    return {r};
  }
  std::string describe() const override { return "jump"; }
};

TEST(MovingReplies, ArrivalThatJumpsIsBracketedToWhereItChanges) {
  const Jump source;
  const Vec3 p0(49.9778, 0.0, 0.0);
  const double v = 0.3;
  const auto r = moving_replies(source, p0, moving(v, 0.0), 0.0);
  ASSERT_TRUE(r[0].replied);
  const double out_s = p0.x() / 1500.0 + 0.005;
  EXPECT_DOUBLE_EQ(r[0].legs.out_s, out_s);
  // The reply leaves with the transducer at x0 + v out; it is timed when the
  // transducer reaches x = 50, where the arrival changes.
  const double at_change_s = (50.0 - (p0.x() + v * out_s)) / v;
  EXPECT_NEAR(r[0].legs.back_s, at_change_s, 1e-12);
  EXPECT_GT(r[0].iterations, BackLegSolve{}.max_iterations);
  EXPECT_EQ(r[0].bounces, 2);  // the later of the two legs' arrivals
}

}  // namespace
}  // namespace lblcheck
