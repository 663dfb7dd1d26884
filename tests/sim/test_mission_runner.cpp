// The mission runner with the built-in estimators: exact times + reference
// fix every ping; paper-like loses the fixes near the centre (Figure 12).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "core/errors.h"
#include "hil_test_support.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sim/mission_report.h"
#include "sim/mission_runner.h"
#include "transport/estimator_client.h"

namespace lblcheck::sim {
namespace {

MissionResult fly(const std::string& estimator, const MissionOptions& options,
                  const Scenario& scenario = load_scenario("paper")) {
  auto client = open_estimator(estimator, EstimatorOptions{});
  client->configure(make_lbl_config(scenario));
  return run_mission(scenario, options, *client);
}

TEST(MissionRunner, ExactTimesAndReferenceFixEveryPingWithinTheMotionsError) {
  const MissionResult r = fly("builtin:reference", MissionOptions{});
  EXPECT_TRUE(r.complete);
  ASSERT_GT(r.pings.size(), 250u);  // ~533 s at a ping every 2 s
  double largest_m = 0.0;
  for (const PingRow& p : r.pings) {
    ASSERT_TRUE(p.fix.has_position()) << "t=" << p.t_s << " " << to_string(p.fix.kind);
    // The replies are a moving vehicle's (1.5 m/s) and the reference
    // estimator ignores the motion: it lands about half-way along the
    // ~0.15 m the vehicle covers in a round trip (docs/timing.md).
    const double err_m = (*p.fix.pos_end_m - p.true_pos_end_m).head<2>().norm();
    EXPECT_LT(err_m, 0.12) << "t=" << p.t_s;
    largest_m = std::max(largest_m, err_m);
  }
  EXPECT_GT(largest_m, 0.03) << "the motion shows";
  const MissionStats s = mission_stats(r.pings);
  EXPECT_EQ(s.fixes, s.pings);
  EXPECT_TRUE(missing_intervals(r.pings).empty());
}

TEST(MissionRunner, PaperLikeLosesFixesOnlyNearTheCentreLane) {
  const MissionResult r = fly("builtin:paper-like", MissionOptions{});
  EXPECT_TRUE(r.complete);
  int missing = 0;
  for (const PingRow& p : r.pings) {
    if (p.fix.has_position()) continue;
    ++missing;
    const double from_centre_m = (p.true_pos_end_m.head<2>() - Eigen::Vector2d(50, 50)).norm();
    EXPECT_LT(from_centre_m, 6.0) << "t=" << p.t_s << " at " << p.true_pos_end_m.transpose();
    EXPECT_NEAR(p.true_pos_end_m.x(), 50.0, 1.0);  // the x = 50 lane
  }
  EXPECT_GE(missing, 1);
  const std::vector<MissingInterval> gaps = missing_intervals(r.pings);
  ASSERT_EQ(gaps.size(), 1u);  // one hole, crossed once
}

TEST(MissionRunner, ClosedLoopWithReferenceStaysOnPlanAndMatchesOpenLoop) {
  MissionOptions closed;
  closed.loop = LoopMode::kClosed;
  const MissionResult c = fly("builtin:reference", closed);
  const MissionResult o = fly("builtin:reference", MissionOptions{});
  EXPECT_TRUE(c.complete);
  // The fixes lag the moving vehicle by ~7 cm (the motion the reference
  // estimator ignores), so the closed loop may finish a ping or two apart,
  // and in the turns that lag steers it off the open-loop path by up to
  // about twice as much.
  ASSERT_NEAR(static_cast<double>(c.pings.size()), static_cast<double>(o.pings.size()), 3.0);
  std::vector<std::pair<double, double>> open_path;
  for (const PingRow& p : o.pings)
    open_path.emplace_back(p.true_pos_end_m.x(), p.true_pos_end_m.y());
  for (const PingRow& p : c.pings) {
    EXPECT_LT(
        test_support::distance_to_path_m(p.true_pos_end_m.x(), p.true_pos_end_m.y(), open_path),
        0.2)
        << "t=" << p.t_s;
  }
}

TEST(MissionRunner, ClosedLoopNavigationErrorsChangeThePath) {
  // A biased estimator (fixes shifted 3 m east) must drag the closed-loop
  // vehicle off its lanes; the open-loop vehicle stays on them.
  class Biased : public EstimatorClient {
   public:
    void configure(const LblConfig& c) override { inner_->configure(c); }
    void reset() override {}
    FixOutcome fix(const Ping& p) override {
      FixOutcome f = inner_->fix(p);
      if (f.pos_end_m) f.pos_end_m->x() += 3.0;
      return f;
    }
    std::string describe() const override { return "biased"; }

   private:
    std::unique_ptr<EstimatorClient> inner_ = open_estimator("builtin:reference", {});
  };
  const Scenario scenario = load_scenario("paper");
  Biased est;
  est.configure(make_lbl_config(scenario));
  MissionOptions closed;
  closed.loop = LoopMode::kClosed;
  const MissionResult c = run_mission(scenario, closed, est);
  double max_west_shift_m = 0.0;
  for (const PingRow& p : c.pings) {
    if (p.true_pos_end_m.y() > 30 && p.true_pos_end_m.y() < 70) {
      const double lane_x = 10.0 * std::round(p.true_pos_end_m.x() / 10.0);
      max_west_shift_m = std::max(max_west_shift_m, lane_x - p.true_pos_end_m.x());
    }
  }
  EXPECT_GT(max_west_shift_m, 2.0);
}

TEST(MissionRunner, RealtimePacingKeepsPingsWithinAQuarterSecondOfWallClock) {
  // A 2.5 s mission, a ping every 0.5 s. Tolerance 0.25 s (generous: the
  // machine is shared); pacing never runs ahead of the simulated clock.
  Scenario scenario = load_scenario("paper");
  scenario.mission->ping_interval_s = 0.5;
  MissionOptions options;
  options.realtime = true;
  options.max_duration_s = 2.5;
  const MissionResult r = fly("builtin:reference", options, scenario);
  ASSERT_EQ(r.pings.size(), 6u);
  for (const PingRow& p : r.pings) {
    EXPECT_GE(p.wall_s, p.t_s - 1e-3) << "ran ahead at t=" << p.t_s;
    EXPECT_LE(p.wall_s, p.t_s + 0.25) << "fell behind at t=" << p.t_s;
  }
}

TEST(MissionRunner, StopFlagEndsTheMissionIncomplete) {
  const Scenario scenario = load_scenario("paper");
  auto client = open_estimator("builtin:reference", {});
  client->configure(make_lbl_config(scenario));
  std::atomic<bool> stop{false};
  MissionControl control;
  control.stop = &stop;
  int seen = 0;
  control.on_ping = [&](const PingRow&) {
    if (++seen == 5) stop = true;
  };
  const MissionResult r = run_mission(scenario, MissionOptions{}, *client, control);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.pings.size(), 5u);
  EXPECT_EQ(r.stop_reason, "interrupted");
}

TEST(MissionRunner, ACrashedEstimatorStopsTheMissionWithItsPingsKept) {
  class DiesAtTen : public EstimatorClient {
   public:
    void configure(const LblConfig&) override {}
    void reset() override {}
    FixOutcome fix(const Ping&) override {
      FixOutcome f;
      f.kind = ++n_ >= 10 ? FixKind::kCrash : FixKind::kNoFix;
      f.reason = "peer closed the connection";
      return f;
    }
    std::string describe() const override { return "dies"; }

   private:
    int n_ = 0;
  };
  DiesAtTen est;
  const MissionResult r = run_mission(load_scenario("paper"), MissionOptions{}, est);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.pings.size(), 10u);
  EXPECT_NE(r.stop_reason.find("disconnected"), std::string::npos);
}

TEST(MissionRunner, AnEstimatorThatStopsAnsweringEndsTheMissionAfterThreeTimeouts) {
  class GoesQuiet : public EstimatorClient {
   public:
    void configure(const LblConfig&) override {}
    void reset() override {}
    FixOutcome fix(const Ping& p) override {
      FixOutcome f;
      f.kind = ++n_ > 4 ? FixKind::kTimeout : FixKind::kNoFix;
      return f;
    }
    std::string describe() const override { return "quiet"; }

   private:
    int n_ = 0;
  };
  GoesQuiet est;
  const MissionResult r = run_mission(load_scenario("paper"), MissionOptions{}, est);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.pings.size(), 7u);  // 4 answered, then 3 timeouts
  EXPECT_NE(r.stop_reason.find("stopped answering"), std::string::npos);
}

// Hand-made pings: errors (3, 4), (0, 1) and (0, 0) m, and one ping without a fix.
TEST(MissionStats, TheErrorStatisticsOfTheFixesAsComputedByHand) {
  std::vector<PingRow> pings(4);
  const Vec3 errors[] = {{3, 4, 0}, {0, 1, 0}, {0, 0, 0}};
  for (int i = 0; i < 3; ++i) {
    pings[i].true_pos_end_m = Vec3(10.0 * i, 20, 10);
    pings[i].fix.kind = FixKind::kOk;
    pings[i].fix.pos_end_m = pings[i].true_pos_end_m + errors[i];
  }
  pings[3].fix.kind = FixKind::kNoFix;
  const MissionStats s = mission_stats(pings);
  EXPECT_EQ(s.fixes, 3);
  EXPECT_EQ(s.errors.count, 3);
  EXPECT_DOUBLE_EQ(s.errors.median_m, 1.0);  // of |e| = 5, 1, 0
  EXPECT_DOUBLE_EQ(s.errors.drms2_m, 2.0 * std::sqrt(26.0 / 3.0));
  EXPECT_NEAR(s.errors.p95_m, 1.0 + 0.9 * 4.0, 1e-12);  // between 1 and 5 at rank 1.9 of 0..2
  EXPECT_GT(s.errors.cep95_m, s.errors.cep50_m);
}

TEST(MissionRunner, ScenarioWithoutMissionIsInputError) {
  Scenario scenario = load_scenario("paper");
  scenario.mission.reset();
  auto client = open_estimator("builtin:reference", {});
  EXPECT_THROW(run_mission(scenario, MissionOptions{}, *client), InputError);
  MissionOptions bad;
  bad.step_s = 0.0;
  EXPECT_THROW(run_mission(load_scenario("paper"), bad, *client), InputError);
}

TEST(MissionRunner, PingsCsvHeaderIsExact) {
  const std::vector<std::string> h = pings_csv_header(4);
  const std::vector<std::string> want{"t_s",      "true_x_m", "true_y_m", "fix_valid",
                                      "fix_x_m",  "fix_y_m",  "twtt_1_s", "twtt_2_s",
                                      "twtt_3_s", "twtt_4_s", "fix_kind"};
  EXPECT_EQ(h, want);
}

TEST(MissionReport, TrajectoryTitlesNameTheEstimatorShortly) {
  MissionOptions options;
  options.times = "table:out/demo/tables/table_0.013.csv";
  options.loop = LoopMode::kClosed;
  EXPECT_EQ(trajectory_title(options, "builtin:paper-like"),
            "paper-like, table_0.013.csv times, closed loop");
  options.times = "exact";
  options.loop = LoopMode::kOpen;
  EXPECT_EQ(trajectory_title(options, "exec:/opt/nav/bin/vehicle_nav --stdio --verbose"),
            "vehicle_nav, exact times, open loop");
  EXPECT_EQ(trajectory_title(options, "/home/me/build/libmynav.so"),
            "libmynav.so, exact times, open loop");
  EXPECT_EQ(trajectory_title(options,
                             "hil:tcp-accept://127.0.0.1:5555 via lblcheck-plugin-host "
                             "0.1.0: paper-like 1.0.0"),
            "HIL paper-like 1.0.0, exact times, open loop");
  EXPECT_EQ(trajectory_title(options, "tcp://nav-computer.example.org:5555"),
            "tcp://nav-computer.exampl..., exact times, open loop");
}

}  // namespace
}  // namespace lblcheck::sim
