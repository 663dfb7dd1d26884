// Who steers: the mission runner obeys any Autopilot's set-points, holds the
// last one through a missed answer, and ends the mission (pings kept) when
// the helm stays silent or dies. A water current carries the vehicle but not
// its dead reckoning, so navigation drift bends a closed-loop path.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "core/errors.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"
#include "sim/autopilot.h"
#include "sim/internal/lawnmower.h"
#include "sim/mission_report.h"
#include "sim/mission_runner.h"
#include "transport/estimator_client.h"

namespace lblcheck::sim {
namespace {

// Never fixes: the navigation estimate is dead reckoning alone.
class NeverFixes final : public EstimatorClient {
 public:
  void configure(const LblConfig&) override {}
  void reset() override {}
  FixOutcome fix(const Ping&) override {
    FixOutcome f;
    f.kind = FixKind::kNoFix;
    return f;
  }
  std::string describe() const override { return "never-fixes"; }
};

// Steers due east at 1 m/s, says done at t >= done_at_s, and fails the steps
// whose index is in `fail_steps` with `fail_kind`. Records what it was told.
class ScriptedHelm final : public Autopilot {
 public:
  double done_at_s = 20.0;
  std::vector<int> fail_steps;
  FixKind fail_kind = FixKind::kTimeout;
  std::vector<SteerInputs> seen;
  std::vector<std::chrono::steady_clock::time_point> seen_at;
  int fixes_seen = 0;

  std::string describe() const override { return "scripted"; }
  SteerOutcome steer(const SteerInputs& in) override {
    const int step = static_cast<int>(seen.size());
    seen.push_back(in);
    seen_at.push_back(std::chrono::steady_clock::now());
    if (in.fix != nullptr) ++fixes_seen;
    SteerOutcome out;
    for (int s : fail_steps) {
      if (s == step) {
        out.kind = fail_kind;
        out.reason = "scripted failure";
        return out;
      }
    }
    out.command.heading_deg = 90.0;
    out.command.speed_mps = 1.0;
    out.command.done = in.sensors.t_s >= done_at_s;
    return out;
  }
};

Scenario paper_with_current(double east_mps, double north_mps) {
  Scenario s = load_scenario("paper");
  s.mission->current_east_mps = east_mps;
  s.mission->current_north_mps = north_mps;
  return s;
}

TEST(Autopilot, TheVehicleFollowsTheHelmsSetPointsAndStopsWhenItSaysDone) {
  const Scenario scenario = load_scenario("paper");
  auto client = open_estimator("builtin:reference", {});
  client->configure(make_lbl_config(scenario));
  ScriptedHelm helm;
  MissionControl control;
  control.autopilot = &helm;
  const MissionResult r = run_mission(scenario, MissionOptions{}, *client, control);
  EXPECT_TRUE(r.complete) << r.stop_reason;
  EXPECT_EQ(r.steered_by, "scripted");
  EXPECT_NEAR(r.sim_duration_s, 20.0, 1e-9);
  // The plan starts heading north at 1.5 m/s; the helm turns it east (10 deg/s
  // limit: 9 s of turning) and slows it to 1 m/s. It must end well east of the
  // start and heading east.
  const Vec3 start = lawnmower_waypoints(*scenario.mission).front();
  const Vec3 end = r.true_path_end_m.back();
  EXPECT_GT(end.x() - start.x(), 10.0);
  EXPECT_NEAR(helm.seen.back().sensors.heading_deg, 90.0, 1e-9);
  EXPECT_NEAR(helm.seen.back().sensors.speed_mps, 1.0, 1e-9);
  // One steer per 0.1 s model step, and every ping's fix handed over once.
  EXPECT_EQ(helm.seen.size(), 201u);
  EXPECT_EQ(helm.fixes_seen, static_cast<int>(r.pings.size()));
  EXPECT_EQ(r.pings.size(), 11u);  // t = 0, 2, ..., 20
  // Sensors: compass heading in [0, 360) and the depth reading.
  for (const SteerInputs& in : helm.seen) {
    EXPECT_GE(in.sensors.heading_deg, 0.0);
    EXPECT_LT(in.sensors.heading_deg, 360.0);
    ASSERT_TRUE(in.sensors.depth_m.has_value());
    EXPECT_DOUBLE_EQ(*in.sensors.depth_m, scenario.mission->depth_m);
  }
}

TEST(Autopilot, RealtimePacesEverySteerNotOnlyThePings) {
  // A HIL vehicle must get its sensor readings at their times: each 0.1 s
  // step, not a burst after each ping.
  const Scenario scenario = load_scenario("paper");
  NeverFixes est;
  ScriptedHelm helm;
  helm.done_at_s = 1.0;
  MissionControl control;
  control.autopilot = &helm;
  MissionOptions realtime;
  realtime.realtime = true;
  const auto start = std::chrono::steady_clock::now();
  const MissionResult r = run_mission(scenario, realtime, est, control);
  EXPECT_TRUE(r.complete);
  ASSERT_EQ(helm.seen.size(), 11u);
  for (size_t i = 0; i < helm.seen.size(); ++i) {
    const double wall_s = std::chrono::duration<double>(helm.seen_at[i] - start).count();
    EXPECT_GE(wall_s, helm.seen[i].sensors.t_s - 1e-3) << "step " << i;
    EXPECT_LT(wall_s, helm.seen[i].sensors.t_s + 0.25) << "step " << i;  // the stated tolerance
  }
}

TEST(Autopilot, AMissedSetPointIsHeldAndCountedNotFatal) {
  const Scenario scenario = load_scenario("paper");
  NeverFixes est;
  ScriptedHelm helm;
  helm.fail_steps = {50, 51, 120};  // two in a row, then one: under the limit of 3
  MissionControl control;
  control.autopilot = &helm;
  const MissionResult r = run_mission(scenario, MissionOptions{}, est, control);
  EXPECT_TRUE(r.complete) << r.stop_reason;
  EXPECT_EQ(r.helm_failures, 3);
}

TEST(Autopilot, AHelmThatStaysSilentEndsTheMissionWithThePingsKept) {
  const Scenario scenario = load_scenario("paper");
  NeverFixes est;
  ScriptedHelm helm;
  helm.fail_steps = {40, 41, 42, 43};
  MissionControl control;
  control.autopilot = &helm;
  const MissionResult r = run_mission(scenario, MissionOptions{}, est, control);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.helm_failures, 3);
  EXPECT_EQ(r.pings.size(), 3u);  // t = 0, 2, 4; the helm went silent at t = 4.0..4.2 s
  EXPECT_NE(r.stop_reason.find("no usable set-points from scripted"), std::string::npos)
      << r.stop_reason;
  EXPECT_NE(r.stop_reason.find("scripted failure"), std::string::npos) << r.stop_reason;
}

TEST(Autopilot, ADeadHelmEndsTheMissionAtOnce) {
  const Scenario scenario = load_scenario("paper");
  NeverFixes est;
  ScriptedHelm helm;
  helm.fail_steps = {30};
  helm.fail_kind = FixKind::kCrash;
  MissionControl control;
  control.autopilot = &helm;
  const MissionResult r = run_mission(scenario, MissionOptions{}, est, control);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.helm_failures, 1);
  EXPECT_NEAR(r.sim_duration_s, 3.0, 1e-9);
}

TEST(Autopilot, OpenLoopGuidanceFromTheTruthHoldsTheLanesAgainstACurrent) {
  const double current_mps = 0.3;
  const Scenario scenario = paper_with_current(current_mps, 0.0);
  NeverFixes est;
  const MissionResult r = run_mission(scenario, MissionOptions{}, est);
  EXPECT_TRUE(r.complete) << r.stop_reason;
  // Line-of-sight guidance has no integral action: it settles where the
  // bearing to the look-ahead point gives the crab angle that cancels the
  // current, asin(c / v), i.e. at a cross-track offset L tan(asin(c / v))
  // downstream of the lane: 8 m x tan(11.5 deg) = 1.63 m.
  const MissionOptions defaults;
  const double offset_m =
      defaults.lookahead_m * std::tan(std::asin(current_mps / scenario.mission->speed_mps));
  int checked = 0;
  for (const PingRow& p : r.pings) {
    // The settled part of the first lane (x = 10, flown north from y = 10 to 90).
    if (p.true_pos_end_m.y() > 45.0 && p.true_pos_end_m.y() < 85.0 && p.t_s < 60.0) {
      EXPECT_NEAR(p.true_pos_end_m.x() - 10.0, offset_m, 0.05) << "t=" << p.t_s;
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST(Autopilot, ClosedLoopOnDeadReckoningAloneDriftsWithTheCurrent) {
  // No fixes at all: the closed-loop vehicle believes it flies the lanes while
  // the current carries it east by current x time.
  // 4 m in the 50 s flown: under half the lane spacing, so the nearest lane
  // is still the one being flown.
  const double current_mps = 0.08;
  const Scenario scenario = paper_with_current(current_mps, 0.0);
  NeverFixes est;
  MissionOptions closed;
  closed.loop = LoopMode::kClosed;
  closed.max_duration_s = 50.0;  // the first lane: north along x = 10
  const MissionResult r = run_mission(scenario, closed, est);
  ASSERT_FALSE(r.pings.empty());
  for (const PingRow& p : r.pings) {
    // The dead-reckoned prior stays on the lane (x = 10); the truth drifts.
    ASSERT_TRUE(p.true_pos_end_m.allFinite());
    if (p.t_s >= 10.0) {
      EXPECT_NEAR(p.true_pos_end_m.x() - 10.0, current_mps * p.t_s, 0.5) << "t=" << p.t_s;
    }
  }
  // Line keeping measures the same drift: current x the 50 s flown (the
  // lane runs y 10..90; 50 s at 1.5 m/s stays clear of its end).
  EXPECT_NEAR(max_cross_track_m(r, 8.0), current_mps * 50.0, 0.5);
  // Without the current the same vehicle stays on its lane.
  const MissionResult calm = run_mission(load_scenario("paper"), closed, est);
  for (const PingRow& p : calm.pings) EXPECT_NEAR(p.true_pos_end_m.x(), 10.0, 1e-6);
}

TEST(Autopilot, CrossTrackIsTheDistanceToTheNearestLegAwayFromItsEnds) {
  const std::vector<Vec3> plan{Vec3(0, 0, 10), Vec3(0, 100, 10), Vec3(10, 100, 10)};
  EXPECT_DOUBLE_EQ(*cross_track_m(plan, Vec3(3, 50, 0), 8.0), 3.0);    // beside the first leg
  EXPECT_DOUBLE_EQ(*cross_track_m(plan, Vec3(-4, 20, 99), 8.0), 4.0);  // depth does not count
  EXPECT_FALSE(cross_track_m(plan, Vec3(1, 95, 0), 8.0)) << "in the turn";
  EXPECT_FALSE(cross_track_m(plan, Vec3(0, -5, 0), 8.0)) << "before the start";
  EXPECT_FALSE(cross_track_m(plan, Vec3(5, 103, 0), 8.0)) << "the short leg is all turn";
  EXPECT_DOUBLE_EQ(*cross_track_m(plan, Vec3(5, 103, 0), 0.0), 3.0);
  EXPECT_FALSE(cross_track_m({}, Vec3::Zero(), 0.0));
}

TEST(Autopilot, ACurrentTooStrongToMakeHeadwayIsRefusedByTheScenario) {
  Scenario s = paper_with_current(1.2, 1.0);  // 1.56 m/s > 1.5 m/s survey speed
  EXPECT_THROW(validate_scenario(s), InputError);
  s = paper_with_current(std::nan(""), 0.0);
  EXPECT_THROW(validate_scenario(s), InputError);
}

}  // namespace
}  // namespace lblcheck::sim
