// The moving vehicle's two-way time: the closed-form back leg against a
// brute-force root of the same geometry, the static limit bit for bit, and
// the lever arm turned by the heading against a hand computation.
#include <gtest/gtest.h>

#include <cmath>

#include "core/ping.h"
#include "core/vehicle_motion.h"

namespace lblcheck {
namespace {

constexpr double kC = 1535.0;

// The arrival time found by bisection on the definition: the reply leaves
// the beacon at T and reaches the transducer at s when c (s - T) equals the
// distance from the beacon to the transducer's place at s.
double bisected_arrival_s(const Vec3& beacon, const Vec3& p0, const Vec3& v, double turnaround_s) {
  const double out_s = (beacon - p0).norm() / kC;
  const double leave_s = out_s + turnaround_s;
  auto gap = [&](double s) { return kC * (s - leave_s) - (p0 + v * s - beacon).norm(); };
  double lo = leave_s, hi = leave_s + 10.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(VehicleMotion, StraightLineTimeMatchesTheDefinitionOfTheArrival) {
  const Vec3 beacon(100.0, 0.0, 10.0);
  for (const Vec3& v : {Vec3(1.5, 0, 0), Vec3(-3, 0, 0), Vec3(0, 3, 0), Vec3(2, -2, 0.5)}) {
    for (double turnaround_s : {0.0, 0.05}) {
      VehicleMotion m;
      m.velocity_end_mps = v;
      const Vec3 p0(30.0, 40.0, 10.0);
      const RoundTripLegs legs = straight_line_legs(beacon, p0, m, kC, turnaround_s);
      EXPECT_NEAR(legs.twtt_s(turnaround_s), bisected_arrival_s(beacon, p0, v, turnaround_s), 1e-14)
          << v.transpose();
      // The reply closes the distance to where the vehicle is at arrival.
      const Vec3 at_rx = p0 + v * legs.twtt_s(turnaround_s);
      EXPECT_NEAR(legs.back_s * kC, (at_rx - beacon).norm(), 1e-10);
    }
  }
}

TEST(VehicleMotion, HeadOnClosedForm) {
  // Moving straight at the beacon from range R: out = R / c, the reply
  // leaves when the vehicle is R - v (out + d) away and meets it after
  // (R - v (out + d)) / (c + v).
  const double R = 80.0, v = 3.0, d = 0.02;
  VehicleMotion m;
  m.velocity_end_mps = Vec3(v, 0, 0);
  const RoundTripLegs legs = straight_line_legs(Vec3(R, 0, 0), Vec3::Zero(), m, kC, d);
  const double out = R / kC;
  EXPECT_DOUBLE_EQ(legs.out_s, out);
  EXPECT_NEAR(legs.back_s, (R - v * (out + d)) / (kC + v), 1e-16);
  // And away from it: (R + v (out + d)) / (c - v).
  m.velocity_end_mps = Vec3(-v, 0, 0);
  const RoundTripLegs away = straight_line_legs(Vec3(R, 0, 0), Vec3::Zero(), m, kC, d);
  EXPECT_NEAR(away.back_s, (R + v * (out + d)) / (kC - v), 1e-16);
}

TEST(VehicleMotion, AtRestIsTheStaticRoundTripBitForBit) {
  const Vec3 beacon(0.0, 100.0, 10.0), p0(37.25, 61.5, 10.0);
  const RoundTripLegs legs = straight_line_legs(beacon, p0, VehicleMotion{}, kC, 0.013);
  EXPECT_FALSE(legs.moved);
  EXPECT_EQ(legs.twtt_s(0.013), round_trip_s((beacon - p0).norm() / kC, 0.013));
  EXPECT_EQ(legs.twtt_s(0.013, 2e-5), round_trip_s((beacon - p0).norm() / kC + 2e-5, 0.013));
}

TEST(VehicleMotion, BackLegRefusesSpeedsAtOrAboveSound) {
  EXPECT_TRUE(std::isnan(back_leg_s(Vec3(10, 0, 0), Vec3(kC, 0, 0), kC)));
  EXPECT_TRUE(std::isnan(back_leg_s(Vec3(10, 0, 0), Vec3(1, 0, 0), 0.0)));
}

TEST(VehicleMotion, LeverArmTurnedByTheHeadingByHand) {
  VehicleMotion m;
  m.lever_arm_frd_m = Vec3(2.0, 0.5, 0.3);  // 2 m forward, 0.5 m starboard, 0.3 m down
  // Heading north: forward is +y (north), starboard +x (east).
  m.heading_deg = 0.0;
  EXPECT_NEAR((lever_arm_end_m(m) - Vec3(0.5, 2.0, 0.3)).norm(), 0.0, 1e-15);
  // Heading east: forward +x, starboard -y (south).
  m.heading_deg = 90.0;
  EXPECT_NEAR((lever_arm_end_m(m) - Vec3(2.0, -0.5, 0.3)).norm(), 0.0, 1e-15);
  // Heading 30 deg: forward (sin 30, cos 30) = (0.5, 0.866), starboard
  // (cos 30, -sin 30) = (0.866, -0.5): 2 * fwd + 0.5 * stbd.
  m.heading_deg = 30.0;
  const double s = 0.5, c = std::sqrt(3.0) / 2.0;
  EXPECT_NEAR((lever_arm_end_m(m) - Vec3(2 * s + 0.5 * c, 2 * c - 0.5 * s, 0.3)).norm(), 0.0,
              1e-15);
  EXPECT_NEAR((transducer_pos_end_m(Vec3(10, 20, 5), m) -
               Vec3(10 + 2 * s + 0.5 * c, 20 + 2 * c - 0.5 * s, 5.3))
                  .norm(),
              0.0, 1e-14);
}

TEST(VehicleMotion, MotionAlongHeadsWhereItMoves) {
  EXPECT_NEAR(motion_along(Vec3(1.5, 0, 0)).heading_deg, 90.0, 1e-12);
  EXPECT_NEAR(motion_along(Vec3(0, -2, 0)).heading_deg, 180.0, 1e-12);
  EXPECT_EQ(motion_along(Vec3::Zero()).heading_deg, 0.0);
  EXPECT_TRUE(motion_along(Vec3::Zero()).is_static());
}

}  // namespace
}  // namespace lblcheck
