// builtin:reference on thin layouts: beacons nearly on a line (depth known)
// have a second, mirror minimum across that line, and noisy ranges can lead
// the linear start into it. The estimator must end in the better fit, as the
// least-squares benchmark does. The first two cases are fuzzer reproducers
// (noise property, 82x and 55x the benchmark's error before the fixes).
#include <gtest/gtest.h>

#include <cmath>

#include "lblcheck/conformance/battery.h"
#include "oracle/multilateration.h"
#include "transport/estimator_client.h"

namespace lblcheck {
namespace {

LblConfig near_line_layout() {
  LblConfig config;
  config.sound_speed_mps = 1535;
  const double y_m[5] = {0.2549345108138581, 0.833585108645778, -0.8563410770333086,
                         -0.1231215130450376, -0.4574694181819179};
  for (int i = 0; i < 5; ++i)
    config.beacons.push_back({"B" + std::to_string(i + 1), Vec3(25.0 * i, y_m[i], 10)});
  return config;
}

// Fixes `ping` with builtin:reference and with the least-squares benchmark,
// expects the two within 1 cm of each other (the better fit, not merely a
// local one), and returns the benchmark's horizontal error from `truth`
// (infinity when either gave no fix).
double benchmark_error_if_same_fix_m(const LblConfig& config, const Ping& ping, const Vec3& truth) {
  auto client = open_estimator("builtin:reference", {});
  client->configure(config);
  const FixOutcome fix = client->fix(ping);
  const OracleFix benchmark = solve_fix(config, ping);
  EXPECT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  EXPECT_TRUE(benchmark.usable) << benchmark.message;
  if (fix.kind != FixKind::kOk || !benchmark.usable) return HUGE_VAL;
  EXPECT_LT((position_or_nan(fix) - benchmark.pos_end_m).head<2>().norm(), 0.01)
      << "fix " << position_or_nan(fix).transpose() << ", benchmark "
      << benchmark.pos_end_m.transpose();
  return (benchmark.pos_end_m - truth).head<2>().norm();
}

TEST(ReferenceThinLayouts, ANoisyPingNearTheBeaconLineEndsInTheBetterOfTheMirrorFits) {
  const LblConfig config = near_line_layout();
  const Vec3 truth(3.438182141926549, -0.7818529017560077, 10);
  Ping ping;
  ping.depth_m = 10;
  ping.twtt_s = {0.004695288502460137, 0.02815674883243484, 0.06069664651616767,
                 0.09324158107943634, 0.12579157712639824};
  EXPECT_LT(benchmark_error_if_same_fix_m(config, ping, truth), 0.5);
}

// A vehicle half a metre from the middle beacon of a 100 m line of 7 (a fuzz
// reproducer): the middle beacon's range circle gives a second minimum across
// the parallel through it, and the linear start led into it (0.62 m off,
// 55x the benchmark's error over the noise property's pings).
TEST(ReferenceThinLayouts, ANoisyPingHalfAMetreFromABeaconEndsInTheBetterFit) {
  LblConfig config;
  config.sound_speed_mps = 1535;
  const double y_m[7] = {0.74755301719910183, 0.75832119330343373,  -0.66894036006614588,
                         0.64246758987406749, -0.82263370158463633, 0.22892183149640211,
                         -0.99929861040426626};
  for (int i = 0; i < 7; ++i) {
    config.beacons.push_back({"B" + std::to_string(i + 1), Vec3(100.0 * i / 6, y_m[i], 10)});
  }
  const Vec3 truth(33.69836131745442, -0.99075237631264834, 10);
  Ping ping;
  ping.depth_m = 10;
  ping.twtt_s = {0.043963691608825281, 0.022288150726506081, 0.00063404706842351295,
                 0.021334269212387659, 0.0429558515469129,   0.064657036415542393,
                 0.086399028720159213};
  EXPECT_LT(benchmark_error_if_same_fix_m(config, ping, truth), 0.02);
}

TEST(ReferenceThinLayouts, ExactPingsOnBothSidesOfTheLineFixExactly) {
  const LblConfig config = near_line_layout();
  for (const Vec3& truth : {Vec3(40, 3, 10), Vec3(40, -3, 10), Vec3(90, 0.5, 10),
                            Vec3(10, -0.9, 10), Vec3(60, 30, 10)}) {
    auto client = open_estimator("builtin:reference", {});
    client->configure(config);
    const FixOutcome fix = client->fix(conformance::exact_ping(config, truth));
    ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
    EXPECT_LT((position_or_nan(fix) - truth).norm(), 1e-6) << truth.transpose();
  }
}

}  // namespace
}  // namespace lblcheck
