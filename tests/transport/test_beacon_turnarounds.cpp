// Transponders with their own turnaround delays, through every transport: an
// estimator that reads each beacon's delay is told it (ABI config,
// wire protocol 3), one that reads a single delay (an older plugin, a peer
// of protocol 1 or 2) gets reply times moved to that delay. Either way the
// fix of exact replies is the truth. An estimator that was told each delay
// and uses one for all is wrong by what the hand calculation below says.
#include <gtest/gtest.h>

#include <cmath>

#include "core/straight_line_times.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/in_process_options.h"
#include "tests/transport/transport_test_support.h"
#include "transport/out_of_process.h"

namespace lblcheck {
namespace {

using transport_test::kExamplePlugin;
using transport_test::kExampleVehicleClient;
using transport_test::options_with_timeout;

constexpr double kSoundSpeedMps = 1535.0;
constexpr double kB2TurnaroundS = 0.010;

// Three beacons in the plane z = 10 m; beacon B2's transponder waits 10 ms
// longer than the scenario-wide delay (0). The vehicle is 20 m below them.
LblConfig three_beacons() {
  LblConfig config;
  config.sound_speed_mps = kSoundSpeedMps;
  config.beacons = {Beacon{"B1", Vec3(0, 0, 10)}, Beacon{"B2", Vec3(100, 0, 10)},
                    Beacon{"B3", Vec3(0, 100, 10)}};
  config.beacons[1].turnaround_s = kB2TurnaroundS;
  config.beacons[2].reply_channel = 3;
  return config;
}
const Vec3 kTruth(40, 30, 30);

Ping exact(const LblConfig& config, bool with_depth) {
  Ping ping;
  ping.twtt_s = straight_line_twtt_s(config, kTruth);
  if (with_depth) ping.depth_m = kTruth.z();
  return ping;
}

using test_support::in_process;

TEST(BeaconTurnarounds, TheRoundTripOfEachBeaconHoldsItsOwnDelay) {
  const LblConfig config = three_beacons();
  const Ping ping = exact(config, true);
  EXPECT_NEAR(ping.twtt_s[0], 2 * std::sqrt(2900.0) / kSoundSpeedMps, 1e-15);
  EXPECT_NEAR(ping.twtt_s[1], 2 * 70.0 / kSoundSpeedMps + kB2TurnaroundS, 1e-15);
  EXPECT_FALSE(turnarounds_agree(config));
  const Ping common = with_common_turnaround(config, ping);
  EXPECT_NEAR(common.twtt_s[1], 2 * 70.0 / kSoundSpeedMps, 1e-15);
  EXPECT_EQ(common.twtt_s[0], ping.twtt_s[0]);
}

struct Transport {
  const char* name;
  std::string spec;
  EstimatorOptions options;
};

std::vector<Transport> transports() {
  return {
      {"builtin:reference", "builtin:reference", {}},
      {"reference plugin, isolated host", test_plugins::kReferencePlugin, options_with_timeout(5)},
      {"careful_lm, in process", test_plugins::kCarefulLm, in_process()},
      {"the C example plugin", kExamplePlugin, in_process()},
      {"a plugin built against the previous header, in process", test_plugins::kAbiOldHeader,
       in_process()},
      {"the same, isolated", test_plugins::kAbiOldHeader, options_with_timeout(5)},
      {"the C vehicle client (wire protocol 1)", "exec:" + kExampleVehicleClient + " --stdio",
       options_with_timeout(5)},
      {"the Python example (wire protocol 2)",
       "exec:python3 " LBLCHECK_SOURCE_DIR "/estimators/examples/python_estimator.py",
       options_with_timeout(5)},
  };
}

TEST(BeaconTurnarounds, EveryTransportRangesEachBeaconWithItsOwnDelay) {
  const LblConfig config = three_beacons();
  for (const Transport& t : transports()) {
    SCOPED_TRACE(t.name);
    auto client = open_estimator(t.spec, t.options);
    client->configure(config);
    const FixOutcome fix = client->fix(exact(config, true));
    ASSERT_TRUE(fix.has_position()) << fix.reason;
    EXPECT_LT((*fix.pos_end_m - kTruth).norm(), 1e-6) << fix.pos_end_m->transpose();
  }
}

// Told each delay, ranging with one: B2's range reads c d / 2 = 7.675 m long.
// Three spheres meet in one point (and its mirror above the beacons' plane,
// which is above the surface), so a least-squares solver finds it exactly:
// differencing the sphere equations, x = (r1^2 - r2^2 + 100^2) / 200,
// y = (r1^2 - r3^2 + 100^2) / 200, z = 10 + sqrt(r1^2 - x^2 - y^2).
TEST(BeaconTurnarounds, AnEstimatorUsingOneDelayForAllMovesAsComputedByHand) {
  const LblConfig config = three_beacons();
  const double r1 = std::sqrt(2900.0), r3 = std::sqrt(6900.0);
  const double r2_read = 70.0 + kSoundSpeedMps * kB2TurnaroundS / 2.0;
  const double x = (r1 * r1 - r2_read * r2_read + 1e4) / 200.0;
  const double y = (r1 * r1 - r3 * r3 + 1e4) / 200.0;
  const Vec3 by_hand(x, y, 10.0 + std::sqrt(r1 * r1 - x * x - y * y));
  EXPECT_NEAR(by_hand.x(), 34.333, 1e-3);  // 5.67 m west of the truth,
  EXPECT_NEAR(by_hand.y(), 30.0, 1e-12);   // not north or south,
  EXPECT_NEAR(by_hand.z(), 38.658, 1e-3);  // 8.66 m deeper
  for (const bool isolated : {false, true}) {
    SCOPED_TRACE(isolated ? "isolated" : "in process");
    auto broken = open_estimator(test_plugins::kSingleTurnaround,
                                 isolated ? options_with_timeout(5) : in_process());
    broken->configure(config);
    const FixOutcome fix = broken->fix(exact(config, false));
    ASSERT_TRUE(fix.has_position()) << fix.reason;
    EXPECT_LT((*fix.pos_end_m - by_hand).norm(), 1e-6) << fix.pos_end_m->transpose();
  }
  auto reference = open_estimator("builtin:reference", {});
  reference->configure(config);
  const FixOutcome right = reference->fix(exact(config, false));
  ASSERT_TRUE(right.has_position()) << right.reason;
  EXPECT_LT((*right.pos_end_m - kTruth).norm(), 1e-6);
}

}  // namespace
}  // namespace lblcheck
