// InProcessClient over builtin and dlopen'ed tables: the same fixes either
// way, reconfiguration, and the harness-side refusals.
#include <gtest/gtest.h>

#include <limits>

#include "core/errors.h"
#include "lblcheck/conformance/battery.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/in_process_options.h"
#include "transport/internal/inprocess_client.h"

namespace lblcheck {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

using test_support::in_process;

TEST(InProcessClient, DescribesSpecNameVersionAndTransport) {
  auto client = open_estimator("builtin:reference", {});
  EXPECT_EQ(client->describe(), "builtin:reference (reference 1.0.0, in-process)");
}

TEST(InProcessClient, FixBeforeConfigureIsAnErrorOutcome) {
  auto client = open_estimator("builtin:reference", {});
  const FixOutcome fix = client->fix(exact_ping(standard_config(), Vec3(10, 20, 10)));
  EXPECT_EQ(fix.kind, FixKind::kError);
  EXPECT_NE(fix.reason.find("before configure"), std::string::npos);
}

TEST(InProcessClient, PingWithTheWrongNumberOfTimesIsRefusedBeforeTheEstimator) {
  auto client = open_estimator("builtin:reference", {});
  client->configure(standard_config());
  Ping ping = exact_ping(standard_config(), Vec3(10, 20, 10));
  ping.twtt_s.pop_back();
  const FixOutcome fix = client->fix(ping);
  EXPECT_EQ(fix.kind, FixKind::kInvalidInput);
  EXPECT_NE(fix.reason.find("3 reply times"), std::string::npos) << fix.reason;
}

TEST(InProcessClient, ReconfigureReplacesTheEstimator) {
  auto client = open_estimator("builtin:reference", {});
  LblConfig five = standard_config();
  five.beacons.push_back({"B5", Vec3(50, -30, 15)});
  client->configure(five);
  const Vec3 truth(20, 40, 10);
  EXPECT_EQ(client->fix(exact_ping(five, truth)).kind, FixKind::kOk);
  client->configure(standard_config());
  const FixOutcome fix = client->fix(exact_ping(standard_config(), truth));
  ASSERT_EQ(fix.kind, FixKind::kOk);
  EXPECT_LT((position_or_nan(fix) - truth).norm(), 1e-9);
}

TEST(InProcessClient, RefusedConfigurationThrowsAndLeavesNoInstance) {
  auto client = open_estimator("builtin:reference", {});
  client->configure(standard_config());
  LblConfig bad = standard_config();
  bad.sound_speed_mps = -1;
  try {
    client->configure(bad);
    FAIL() << "accepted a negative sound speed";
  } catch (const SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("builtin:reference"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("sound speed"), std::string::npos) << e.what();
  }
  EXPECT_EQ(client->fix(exact_ping(standard_config(), Vec3(1, 2, 3))).kind, FixKind::kError);
}

// builtin:reference and the same table dlopen'ed from a plugin give
// bit-identical outcomes: the in-process transport adds nothing.
TEST(InProcessClient, DlopenedPluginMatchesTheBuiltinBitForBit) {
  auto builtin = open_estimator("builtin:reference", {});
  auto plugin = open_estimator(test_plugins::kReferencePlugin, in_process());
  EXPECT_NE(plugin->describe().find("in-process"), std::string::npos);
  builtin->configure(standard_config());
  plugin->configure(standard_config());
  for (const Vec3& truth : {Vec3(50, 50, 10), Vec3(-30, 140, 4), Vec3(99, 1, 17)}) {
    Ping ping = exact_ping(standard_config(), truth);
    ping.twtt_s[1] += 1e-4;  // a little inconsistency, so that covariances differ from zero
    const FixOutcome a = builtin->fix(ping), b = plugin->fix(ping);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.reason, b.reason);
    EXPECT_EQ(a.pos_end_m, b.pos_end_m);
    ASSERT_TRUE(a.covariance_m2 && b.covariance_m2);
    EXPECT_EQ(*a.covariance_m2, *b.covariance_m2);
  }
}

// Two plugins each carrying their own copy of the estimators library stay
// apart (RTLD_LOCAL, hidden symbols): the mirror defect does not leak.
TEST(InProcessClient, TwoPluginsLoadedTogetherDoNotInterfere) {
  auto reference = open_estimator(test_plugins::kReferencePlugin, in_process());
  auto mirror = open_estimator(test_plugins::kMirrorPick, in_process());
  reference->configure(standard_config());
  mirror->configure(standard_config());
  const Ping ping = exact_ping(standard_config(), Vec3(30, 80, 10));
  EXPECT_LT((position_or_nan(reference->fix(ping)) - Vec3(30, 80, 10)).norm(), 1e-9);
  EXPECT_LT((position_or_nan(mirror->fix(ping)) - Vec3(30, -80, 10)).norm(), 1e-9);
}

TEST(InProcessClient, SeedAndOptionsReachTheEstimator) {
  EstimatorOptions options;
  options.options = {{"stall_threshold_m", "0"}};
  auto fixed = open_estimator("builtin:paper-like", options);
  fixed->configure(standard_config());
  EXPECT_EQ(fixed->fix(exact_ping(standard_config(), Vec3(50, 50, 10))).kind, FixKind::kOk);
}

}  // namespace
}  // namespace lblcheck
