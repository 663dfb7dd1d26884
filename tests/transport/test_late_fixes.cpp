// The adaptive deadline's parts: the latency window (closed-form percentiles
// and clamps), and a set-aside fix through the isolated plugin host, whose
// outcome is the one a blocking fix() gives (TIMEOUT for a hang, the answer
// for a late but correct fix), with the client restarted for the next ping.
// Whether a fix was set aside depends on the machine's timing and is not
// asserted; the outcomes are.
#include <gtest/gtest.h>

#include <cmath>

#include "core/straight_line_times.h"
#include "lblcheck/conformance/cases.h"
#include "lblcheck_test_plugins.h"
#include "tests/estimators/broken/slow_with_pauses.h"
#include "transport/estimator_client.h"
#include "transport/latency_window.h"
#include "transport/out_of_process.h"
#include "transport_test_support.h"

namespace lblcheck {
namespace {

TEST(LatencyWindow, TheCapIsTheDeadlineUntilEnoughFixesWereSeen) {
  LatencyWindow w;
  for (size_t i = 0; i + 1 < LatencyWindow::kMinObserved; ++i) w.add(0.001);
  EXPECT_EQ(w.deadline_s(1.0), 1.0);
  w.add(0.001);
  EXPECT_DOUBLE_EQ(w.deadline_s(1.0), 0.020);  // 20 x 1 ms = the 20 ms floor
}

TEST(LatencyWindow, NearestRankP99AndClamps) {
  LatencyWindow w;
  // 100 fixes: 1..100 ms. Nearest rank 99 of 100 is 99 ms.
  for (int i = 1; i <= 100; ++i) w.add(0.001 * i);
  ASSERT_TRUE(w.p99_s());
  EXPECT_DOUBLE_EQ(*w.p99_s(), 0.099);
  EXPECT_DOUBLE_EQ(w.deadline_s(10.0), 20 * 0.099);
  EXPECT_DOUBLE_EQ(w.deadline_s(1.0), 1.0);  // never over the cap
  // Not finite or negative: ignored.
  w.add(std::nan(""));
  w.add(-1.0);
  EXPECT_EQ(w.observed(), 100u);
}

TEST(LatencyWindow, OnlyTheLatestFixesCount) {
  LatencyWindow w;
  for (size_t i = 0; i < LatencyWindow::kCapacity; ++i) w.add(1.0);
  for (size_t i = 0; i < LatencyWindow::kCapacity; ++i) w.add(0.002);
  EXPECT_EQ(w.observed(), LatencyWindow::kCapacity);
  EXPECT_DOUBLE_EQ(*w.p99_s(), 0.002);
  EXPECT_DOUBLE_EQ(w.deadline_s(1.0), 0.040);
}

Ping exact_ping_at(const LblConfig& config, const Vec3& truth_end_m) {
  Ping ping;
  ping.twtt_s = straight_line_twtt_s(config, truth_end_m);
  ping.depth_m = truth_end_m.z();
  return ping;
}

FixOutcome decided(FixAttempt attempt) {
  return attempt.late ? attempt.late->wait() : attempt.outcome;
}

TEST(LateFix, AHangIsTimeoutAndTheNextFixIsAnsweredByAFreshHost) {
  const LblConfig config = conformance::standard_config();
  auto client =
      open_isolated_plugin(test_plugins::kHangInBox, transport_test::options_with_timeout(0.5));
  client->configure(config);
  // Enough answered fixes for the adaptive deadline, outside the box.
  for (int i = 0; i < 30; ++i) {
    client->reset();
    const FixOutcome f = decided(client->fix_or_set_aside(exact_ping_at(config, {20, 20, 12})));
    ASSERT_EQ(f.kind, FixKind::kOk) << f.reason;
  }
  client->reset();
  const FixOutcome hung = decided(client->fix_or_set_aside(exact_ping_at(config, {62, 32, 12})));
  EXPECT_EQ(hung.kind, FixKind::kTimeout) << hung.reason;
  EXPECT_NE(hung.reason.find("no answer within 0.5 s"), std::string::npos) << hung.reason;
  client->reset();
  const FixOutcome after = decided(client->fix_or_set_aside(exact_ping_at(config, {20, 20, 12})));
  EXPECT_EQ(after.kind, FixKind::kOk) << after.reason;
}

TEST(LateFix, AStallShorterThanTheCapIsItsAnswer) {
  const LblConfig config = conformance::standard_config();
  auto client = open_isolated_plugin(test_plugins::kSlowWithPauses,
                                     transport_test::options_with_timeout(5.0));
  client->configure(config);
  // Find a stalled and a usual position on a 1 m grid (pause_kind is a
  // function of the position alone).
  std::optional<Vec3> stall, usual;
  for (int x = 1; x < 100 && !(stall && usual); ++x) {
    for (int y = 1; y < 100; ++y) {
      const auto kind = test_plugins::pause_kind(x, y);
      if (kind == test_plugins::SlowPause::kStall && !stall) stall = Vec3(x, y, 12);
      if (kind == test_plugins::SlowPause::kNone && !usual) usual = Vec3(x, y, 12);
    }
  }
  ASSERT_TRUE(stall && usual);
  for (int i = 0; i < 30; ++i) {
    client->reset();
    ASSERT_EQ(decided(client->fix_or_set_aside(exact_ping_at(config, *usual))).kind, FixKind::kOk);
  }
  client->reset();
  const FixOutcome late = decided(client->fix_or_set_aside(exact_ping_at(config, *stall)));
  ASSERT_EQ(late.kind, FixKind::kOk) << late.reason;
  ASSERT_TRUE(late.has_position());
  EXPECT_LT((*late.pos_end_m - *stall).norm(), 1e-6);
  EXPECT_GE(late.latency_s, test_plugins::kStall_s);  // it did sleep; a lower bound only
}

}  // namespace
}  // namespace lblcheck
