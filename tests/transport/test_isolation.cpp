// A plugin that segfaults, aborts, exits or hangs on one ping is contained:
// that ping's outcome is CRASH or TIMEOUT with a reason naming the signal or
// the deadline, the host is restarted, the other pings are answered, and no
// child process is left behind. Same for exec:.
#include <gtest/gtest.h>

#include <chrono>

#include "core/errors.h"
#include "core/sanitizer_build.h"
#include "lblcheck/conformance/battery.h"
#include "lblcheck_test_plugins.h"
#include "tests/support/text_file.h"
#include "tests/transport/transport_test_support.h"
#include "transport/out_of_process.h"

namespace lblcheck::transport_test {
namespace {

using conformance::exact_ping;
using conformance::standard_config;

#if defined(LBLCHECK_ADDRESS_SANITIZER)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

using test_support::contains;

// Pings at t_s = 0, 1, 2, ...: the misbehaving plugin's trigger is t_s = 3.
std::vector<Ping> timed_pings(int count) {
  std::vector<Ping> pings;
  for (int i = 0; i < count; ++i) {
    Ping ping = exact_ping(standard_config(), Vec3(20 + i, 40, 10));
    ping.t_s = i;
    pings.push_back(ping);
  }
  return pings;
}

std::unique_ptr<EstimatorClient> misbehaving(const std::string& mode, double timeout_s = 5.0) {
  EstimatorOptions options = options_with_timeout(timeout_s);
  options.options["mode"] = mode;
  auto client = open_estimator(kMisbehavingPlugin, options);
  client->configure(standard_config());
  return client;
}

// Pings 0..5 in one batch: 3 misbehaves, every other one is answered.
void expect_contained(EstimatorClient& client, FixKind kind, const std::string& reason_part) {
  const std::vector<FixOutcome> out = client.fix_batch(timed_pings(6));
  ASSERT_EQ(out.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    if (i == 3) {
      EXPECT_EQ(out[i].kind, kind) << out[i].reason;
      EXPECT_FALSE(out[i].pos_end_m.has_value());
      EXPECT_TRUE(contains(out[i].reason, reason_part)) << out[i].reason;
    } else {
      EXPECT_EQ(out[i].kind, FixKind::kOk) << "ping " << i << ": " << out[i].reason;
      EXPECT_EQ(position_or_nan(out[i]).x(), i) << "ping " << i << " answered by the right request";
    }
  }
}

TEST(Isolation, SegfaultAbortAndExitAreCrashOutcomesAndTheRunGoesOn) {
  {
    auto client = misbehaving("segv");
    expect_contained(*client, FixKind::kCrash, "killed by signal 11 (SIGSEGV");
    expect_contained(*client, FixKind::kCrash, "SIGSEGV");  // and again, after the restart
  }
  {
    auto client = misbehaving("abort");
    expect_contained(*client, FixKind::kCrash, "killed by signal 6 (SIGABRT");
  }
  {
    auto client = misbehaving("exit");
    expect_contained(*client, FixKind::kCrash, "plugin host exited with status 3");
  }
  EXPECT_TRUE(no_children_left()) << "every host process was reaped";
}

TEST(Isolation, HangIsATimeoutWithinTheDeadlineAndTheNextFixWorks) {
  auto client = misbehaving("hang", 0.3);
  const auto start = std::chrono::steady_clock::now();
  expect_contained(*client, FixKind::kTimeout, "no answer within 0.3 s");
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(elapsed_s, 20.0) << "one 0.3 s deadline and a restart, not a hang";
  client = nullptr;
  EXPECT_TRUE(no_children_left());
}

TEST(Isolation, OneFixAtATimeTheCrashIsReportedWithItsPing) {
  auto client = misbehaving("segv");
  const std::vector<Ping> pings = timed_pings(5);
  std::vector<FixKind> kinds;
  kinds.reserve(pings.size());
  for (const Ping& ping : pings) {
    kinds.push_back(client->fix(ping).kind);
  }
  EXPECT_EQ(kinds, (std::vector<FixKind>{FixKind::kOk, FixKind::kOk, FixKind::kOk, FixKind::kCrash,
                                         FixKind::kOk}));
}

TEST(Isolation, ChattyPluginCannotCorruptTheProtocolStream) {
  auto client = misbehaving("chatty");
  const std::vector<FixOutcome> out = client->fix_batch(timed_pings(6));
  for (const FixOutcome& f : out) {
    EXPECT_EQ(f.kind, FixKind::kOk) << f.reason;
  }
}

TEST(Isolation, BrokenTestPluginsOfTheEstimatorsFolderAreContained) {
  const LblConfig config = standard_config();
  const std::vector<Ping> pings = {exact_ping(config, Vec3(50, 50, 10)),
                                   exact_ping(config, Vec3(1, 1, 10)),    // within 3 m of beacon 1
                                   exact_ping(config, Vec3(62, 32, 10)),  // in the hang box
                                   exact_ping(config, Vec3(30, 70, 10))};
  auto crash = open_estimator(test_plugins::kCrashNearBeacon, options_with_timeout(5.0));
  crash->configure(config);
  const std::vector<FixOutcome> crashed = crash->fix_batch(pings);
  EXPECT_EQ(crashed[0].kind, FixKind::kOk);
  EXPECT_EQ(crashed[1].kind, FixKind::kCrash);
  // Built with UBSan, that plugin's null write is a sanitizer report and exit(1).
  EXPECT_TRUE(contains(crashed[1].reason, "SIGSEGV") || kSanitized) << crashed[1].reason;
  EXPECT_EQ(crashed[2].kind, FixKind::kOk);
  EXPECT_EQ(crashed[3].kind, FixKind::kOk);

  auto hang = open_estimator(test_plugins::kHangInBox, options_with_timeout(0.3));
  hang->configure(config);
  const std::vector<FixOutcome> hung = hang->fix_batch(pings);
  EXPECT_EQ(hung[1].kind, FixKind::kOk);
  EXPECT_EQ(hung[2].kind, FixKind::kTimeout) << hung[2].reason;
  EXPECT_EQ(hung[3].kind, FixKind::kOk) << hung[3].reason;
  EXPECT_NEAR((position_or_nan(hung[3]) - Vec3(30, 70, 10)).norm(), 0.0, 1e-6);
}

TEST(Isolation, ExecCommandsAreContainedToo) {
  EstimatorOptions options = options_with_timeout(5.0);
  options.options["mode"] = "segv";
  auto client = open_estimator("exec:" + kPluginHost + " " + kMisbehavingPlugin, options);
  client->configure(standard_config());
  expect_contained(*client, FixKind::kCrash, "SIGSEGV");
  // A shell pipeline that dies: the whole process group goes.
  EstimatorOptions hang_options = options_with_timeout(0.3);
  hang_options.options["mode"] = "hang";
  auto hanging =
      open_estimator("exec:" + kPluginHost + " " + kMisbehavingPlugin + " | cat", hang_options);
  hanging->configure(standard_config());
  expect_contained(*hanging, FixKind::kTimeout, "no answer within 0.3 s");
  client = nullptr;
  hanging = nullptr;
  EXPECT_TRUE(no_children_left());
}

TEST(Isolation, RefusedCreateIsASetupErrorWithTheEstimatorsReason) {
  EstimatorOptions options = options_with_timeout(5.0);
  options.options["create"] = "fail";
  auto client = open_estimator(kMisbehavingPlugin, options);
  try {
    client->configure(standard_config());
    FAIL() << "create=fail must refuse";
  } catch (const SetupError& e) {
    EXPECT_TRUE(contains(e.what(), "create=fail was asked for")) << e.what();
  }
  const FixOutcome fix = client->fix(timed_pings(1)[0]);
  EXPECT_EQ(fix.kind, FixKind::kError) << "no estimator after a failed configure";
}

}  // namespace
}  // namespace lblcheck::transport_test
