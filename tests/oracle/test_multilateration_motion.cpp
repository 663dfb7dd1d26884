// The oracle told the vehicle's motion: it recovers the reference point at
// the interrogation from a moving vehicle's replies (and its lever arm); at
// rest it answers exactly what the static oracle does.
#include <gtest/gtest.h>

#include <cmath>

#include "core/vehicle_motion.h"
#include "oracle/multilateration.h"

namespace lblcheck {
namespace {

LblConfig square(double turnaround_s = 0.0) {
  LblConfig c;
  const double xy[4][2] = {{0, 0}, {100, 0}, {100, 100}, {0, 100}};
  for (int i = 0; i < 4; ++i)
    c.beacons.push_back({"B" + std::to_string(i + 1), Vec3(xy[i][0], xy[i][1], 10.0)});
  c.turnaround_s = turnaround_s;
  return c;
}

Ping moving_ping(const LblConfig& c, const Vec3& truth, const VehicleMotion& m, bool depth = true) {
  Ping p;
  for (const Beacon& b : c.beacons)
    p.twtt_s.push_back(straight_line_legs(b.pos_end_m, truth, m, c.sound_speed_mps, c.turnaround_s)
                           .twtt_s(c.turnaround_s));
  if (depth) p.depth_m = truth.z();
  p.motion = m;
  return p;
}

TEST(OracleMotion, RecoversTheReferencePointOfAMovingVehicle) {
  for (double turnaround_s : {0.0, 0.05}) {
    const LblConfig c = square(turnaround_s);
    for (const Vec3& truth : {Vec3(50, 50, 10), Vec3(20, 75, 10), Vec3(88, 9, 14)}) {
      for (const Vec3& v : {Vec3(1.5, 0, 0), Vec3(0, -3, 0), Vec3(-2.1, 2.1, 0)}) {
        const Ping ping = moving_ping(c, truth, motion_along(v));
        const OracleFix fix = solve_fix(c, ping);
        ASSERT_TRUE(fix.usable) << fix.message;
        EXPECT_LT((fix.pos_end_m - truth).norm(), 1e-7)
            << truth.transpose() << " v " << v.transpose();
        for (double r : fix.residuals_m) EXPECT_LT(std::abs(r), 1e-7);
        EXPECT_LT(least_squares_cost_m2(c, ping, truth), 1e-14);
        // The same replies solved at rest are off by the motion's error.
        Ping at_rest = ping;
        at_rest.motion.reset();
        EXPECT_GT((solve_fix(c, at_rest).pos_end_m - truth).norm(), 1e-3);
      }
    }
  }
}

TEST(OracleMotion, RecoversTheReferencePointThroughTheLeverArm) {
  const LblConfig c = square(0.01);
  const Vec3 truth(30, 60, 10);
  for (double heading_deg : {0.0, 90.0, 215.0}) {
    VehicleMotion m;
    m.heading_deg = heading_deg;
    m.lever_arm_frd_m = Vec3(1.2, -0.4, 0.5);
    for (double speed : {0.0, 1.5}) {
      const double h = heading_deg * M_PI / 180.0;
      m.velocity_end_mps = Vec3(std::sin(h), std::cos(h), 0.0) * speed;
      const OracleFix fix = solve_fix(c, moving_ping(c, truth, m));
      ASSERT_TRUE(fix.usable) << fix.message;
      EXPECT_LT((fix.pos_end_m - truth).norm(), 1e-7) << heading_deg << " " << speed;
    }
  }
}

TEST(OracleMotion, WithoutDepthTooInThreeDimensions) {
  LblConfig c = square();
  c.beacons[1].pos_end_m.z() = 18.0;  // off one plane: no mirror
  c.beacons[3].pos_end_m.z() = 3.0;
  const Vec3 truth(45, 55, 12);
  const OracleFix fix = solve_fix(c, moving_ping(c, truth, motion_along(Vec3(1.5, 1.0, 0)), false));
  ASSERT_TRUE(fix.usable) << fix.message;
  EXPECT_LT((fix.pos_end_m - truth).norm(), 1e-6);
}

TEST(OracleMotion, AtRestIdenticalToTheStaticOracle) {
  const LblConfig c = square(0.02);
  const Vec3 truth(37, 64, 10);
  Ping plain = moving_ping(c, truth, VehicleMotion{});
  plain.motion.reset();
  plain.twtt_s[2] += 3e-5;  // some misfit, so that residuals are not all zero
  Ping still = plain;
  still.motion = VehicleMotion{};  // zero velocity, no lever arm
  const OracleFix a = solve_fix(c, plain), b = solve_fix(c, still);
  EXPECT_EQ(a.pos_end_m, b.pos_end_m);
  EXPECT_EQ(a.residuals_m, b.residuals_m);
  EXPECT_EQ(a.cost_m2, b.cost_m2);
  EXPECT_EQ(a.covariance_m2, b.covariance_m2);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(least_squares_cost_m2(c, plain, truth), least_squares_cost_m2(c, still, truth));
}

TEST(OracleMotion, BadMotionIsInvalidInput) {
  const LblConfig c = square();
  Ping p = moving_ping(c, Vec3(50, 50, 10), motion_along(Vec3(1, 0, 0)));
  p.motion->velocity_end_mps.x() = std::nan("");
  EXPECT_EQ(solve_fix(c, p).termination, OracleTermination::kInvalidInput);
  p.motion->velocity_end_mps = Vec3(2000, 0, 0);
  const OracleFix f = solve_fix(c, p);
  EXPECT_EQ(f.termination, OracleTermination::kInvalidInput);
  EXPECT_NE(f.message.find("sound speed"), std::string::npos) << f.message;
}

}  // namespace
}  // namespace lblcheck
