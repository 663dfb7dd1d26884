#include "scenarios/lbl_config.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lblcheck {
namespace {

TEST(LblConfig, PaperGivesItsBeaconsAndConstantSpeed) {
  const Scenario s = load_scenario("paper");
  const LblConfig config = make_lbl_config(s);
  ASSERT_EQ(config.beacons.size(), 4u);
  EXPECT_EQ(config.beacons[2].id, "B3");
  EXPECT_EQ(config.sound_speed_mps, 1535.0);
  EXPECT_EQ(config.turnaround_s, 0.0);
}

TEST(LblConfig, ProfileSpeedIsTheHarmonicMeanOverTheWaterColumn) {
  Waveguide w;
  w.depth_m = 20.0;
  w.sound_speed.depth_m = {0.0, 10.0, 30.0};
  w.sound_speed.speed_mps = {1500.0, 1500.0, 1520.0};
  // 10 m at 1500, then 10 m linear 1500 -> 1510 (the profile is cut at the bottom).
  const double slowness_s = 10.0 / 1500.0 + 10.0 * std::log(1510.0 / 1500.0) / 10.0;
  EXPECT_NEAR(nominal_sound_speed_mps(w), 20.0 / slowness_s, 1e-9);
  EXPECT_GT(nominal_sound_speed_mps(w), 1500.0);
  EXPECT_LT(nominal_sound_speed_mps(w), 1505.0);
}

TEST(LblConfig, PingKeepsWhatTheEstimatorMaySeeOnly) {
  PingRecord record;
  record.t_s = 4.0;
  record.twtt_s = {0.1, std::nan("")};
  record.depth_m = 10.0;
  record.prior_pos_end_m = Vec3(1, 2, 3);
  record.true_pos_end_m = Vec3(4, 5, 6);
  const Ping ping = to_ping(record);
  EXPECT_EQ(ping.t_s, 4.0);
  ASSERT_EQ(ping.twtt_s.size(), 2u);
  EXPECT_FALSE(Ping::is_reply(ping.twtt_s[1]));
  EXPECT_EQ(ping.depth_m, 10.0);
  EXPECT_EQ(ping.prior_pos_end_m, Vec3(1, 2, 3));
}

}  // namespace
}  // namespace lblcheck
