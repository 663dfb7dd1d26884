// builtin:reference on thin layouts: beacons nearly on a line (depth known)
// have a second, mirror minimum across that line, and noisy ranges can lead
// the linear start into it. The estimator must end in the better fit, as the
// least-squares benchmark does. The first case is a fuzzer reproducer (noise
// property, 82x the benchmark's error before the fix).
#include <gtest/gtest.h>

#include "oracle/multilateration.h"
#include "tests/estimators/conformance_battery.h"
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

TEST(ReferenceThinLayouts, ANoisyPingNearTheBeaconLineEndsInTheBetterOfTheMirrorFits) {
  const LblConfig config = near_line_layout();
  const Vec3 truth(3.438182141926549, -0.7818529017560077, 10);
  Ping ping;
  ping.depth_m = 10;
  ping.twtt_s = {0.004695288502460137, 0.02815674883243484, 0.06069664651616767,
                 0.09324158107943634, 0.12579157712639824};
  auto client = open_estimator("builtin:reference", {});
  client->configure(config);
  const FixOutcome fix = client->fix(ping);
  ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
  const OracleFix benchmark = solve_fix(config, ping);
  ASSERT_TRUE(benchmark.usable) << benchmark.message;
  const double benchmark_err_m = (benchmark.pos_end_m - truth).head<2>().norm();
  const double err_m = (fix.pos_end_m - truth).head<2>().norm();
  EXPECT_LE(err_m, 1.5 * benchmark_err_m + 0.01)
      << "fix " << fix.pos_end_m.transpose() << ", benchmark " << benchmark.pos_end_m.transpose();
  EXPECT_LT((fix.pos_end_m - benchmark.pos_end_m).head<2>().norm(), 0.01);
}

TEST(ReferenceThinLayouts, ExactPingsOnBothSidesOfTheLineFixExactly) {
  const LblConfig config = near_line_layout();
  for (const Vec3& truth : {Vec3(40, 3, 10), Vec3(40, -3, 10), Vec3(90, 0.5, 10),
                            Vec3(10, -0.9, 10), Vec3(60, 30, 10)}) {
    auto client = open_estimator("builtin:reference", {});
    client->configure(config);
    const FixOutcome fix = client->fix(conformance::exact_ping(config, truth));
    ASSERT_EQ(fix.kind, FixKind::kOk) << fix.reason;
    EXPECT_LT((fix.pos_end_m - truth).norm(), 1e-6) << truth.transpose();
  }
}

}  // namespace
}  // namespace lblcheck
