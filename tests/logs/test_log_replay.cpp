// The oracle's outlier screen and the replay of a log, on pings made from
// exact geometry.
#include <gtest/gtest.h>

#include <cmath>

#include "logs/log_replay.h"
#include "logs/log_report.h"
#include "scenarios/lbl_config.h"
#include "tests/support/paper_scenario.h"

namespace lblcheck::logs {
namespace {

using test_support::paper;

// Exact round trips from `truth` to the paper's beacons.
std::vector<double> exact_twtt(const Vec3& truth) {
  std::vector<double> twtt;
  for (const Beacon& b : paper().beacons) {
    twtt.push_back(2.0 * (b.pos_end_m - truth).norm() / 1535.0);
  }
  return twtt;
}

TEST(OracleScreen, RejectsTheOneLateReplyAndFixesFromTheRest) {
  const LblConfig config = make_lbl_config(paper());
  Ping ping;
  ping.twtt_s = exact_twtt({30, 60, 10});
  ping.depth_m = 10.0;
  ping.twtt_s[2] += 0.004;  // 3.07 m too long a range
  const ScreenedOracle screened = solve_screened(config, ping, {}, 0.25);
  ASSERT_TRUE(screened.outlier_beacon.has_value());
  EXPECT_EQ(*screened.outlier_beacon, 2u);
  EXPECT_GT(screened.rms_all_m, 0.25);
  EXPECT_NEAR((screened.fix.pos_end_m - Vec3(30, 60, 10)).head<2>().norm(), 0.0, 1e-6);
  // Consistent replies are left alone.
  ping.twtt_s = exact_twtt({30, 60, 10});
  const ScreenedOracle clean = solve_screened(config, ping, {}, 0.25);
  EXPECT_FALSE(clean.outlier_beacon.has_value());
  EXPECT_FALSE(clean.inconsistent);
}

TEST(OracleScreen, ThreeRepliesCannotIdentifyAnOutlier) {
  // At known depth, three replies leave one redundant: any two fit exactly,
  // so no subset proves anything and the ping is only marked inconsistent.
  const LblConfig config = make_lbl_config(paper());
  Ping ping;
  ping.twtt_s = exact_twtt({30, 60, 10});
  ping.twtt_s[3] = std::nan("");
  ping.twtt_s[0] += 0.004;
  ping.depth_m = 10.0;
  const ScreenedOracle screened = solve_screened(config, ping, {}, 0.25);
  EXPECT_FALSE(screened.outlier_beacon.has_value());
  EXPECT_TRUE(screened.inconsistent);
}

PingLog straight_run() {
  PingLog log;
  log.source = "made.csv";
  for (int i = 0; i < 30; ++i) {
    LoggedPing p;
    p.line = static_cast<std::size_t>(i + 2);
    p.t_s = 2.0 * i;
    const Vec3 truth(20 + 2.0 * i, 50, 10);
    p.twtt_s = exact_twtt(truth);
    p.depth_m = 10.0;
    p.truth_end_m = truth.head<2>();
    log.pings.push_back(p);
  }
  return log;
}

TEST(LogReplay, ACorrectEstimatorPassesAndThePaperLikeHoleIsFound) {
  LogReplayOptions options;
  options.tolerance.noise_sigma_s = 0.0;
  EstimatorUnderTest reference{"builtin:reference", {}};
  const PingLog log = straight_run();
  const LogReplayResult good = replay_log(log, paper(), reference, options);
  ASSERT_EQ(good.pings.size(), log.pings.size());
  EXPECT_EQ(good.estimator_failures(), 0);
  const LogStats s = log_stats(log, good);
  EXPECT_EQ(s.estimator_fixes, 30);
  EXPECT_LT(s.estimator_vs_truth->p95_m, 1e-6);
  // The paper-like estimator declines near the centre of the square, where
  // the oracle fixes: each such ping is the estimator's failure.
  EstimatorUnderTest paper_like{"builtin:paper-like", {}};
  const LogReplayResult bad = replay_log(log, paper(), paper_like, options);
  EXPECT_GT(bad.estimator_failures(), 0);
  for (const ReplayedLogPing& p : bad.pings) {
    if (p.estimator_failure) {
      EXPECT_NEAR(log.pings[p.log_index].truth_end_m->x(), 50.0, 15.0);
    }
  }
}

}  // namespace
}  // namespace lblcheck::logs
