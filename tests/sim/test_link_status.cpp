// The mission reads the transport's typed link status, never its reason
// text, to tell a failed link from an estimator's answer; and it reaches a
// steering estimator through EstimatorClient::steering(), whatever the
// client's class.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/errors.h"
#include "scenarios/scenario.h"
#include "sim/internal/lawnmower.h"
#include "sim/mission_runner.h"
#include "sim/internal/wire_autopilot.h"
#include "transport/estimator_client.h"
#include "transport/vehicle_helm.h"

namespace lblcheck::sim {
namespace {

// Answers NO_FIX for the first four pings, then `late` on every one.
class FailsAfterFour : public EstimatorClient {
 public:
  explicit FailsAfterFour(FixOutcome late) : late_(std::move(late)) {}
  void configure(const LblConfig&) override {}
  void reset() override {}
  FixOutcome fix(const Ping&) override {
    if (++n_ > 4) return late_;
    FixOutcome f;
    f.kind = FixKind::kNoFix;
    return f;
  }
  std::string describe() const override { return "fails after four"; }

 private:
  FixOutcome late_;
  int n_ = 0;
};

FixOutcome error_outcome(LinkStatus link, const std::string& reason) {
  FixOutcome f;
  f.kind = FixKind::kError;
  f.link = link;
  f.reason = reason;
  return f;
}

MissionResult fly_for_a_minute(EstimatorClient& client) {
  MissionOptions options;
  options.max_duration_s = 60.0;
  return run_mission(load_scenario("paper"), options, client);
}

TEST(LinkStatus, AGarbledOrUnreachableLinkEndsTheMissionAfterThreeFailuresInARow) {
  for (const LinkStatus link : {LinkStatus::kGarbled, LinkStatus::kUnreachable}) {
    // The reason says nothing of links: the status alone decides.
    FailsAfterFour client(error_outcome(link, "something went wrong"));
    const MissionResult r = fly_for_a_minute(client);
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.pings.size(), 7u);  // 4 answered, then 3 failures
    EXPECT_NE(r.stop_reason.find("stopped answering or sent unusable messages"), std::string::npos)
        << r.stop_reason;
  }
}

TEST(LinkStatus, AnEstimatorsOwnErrorIsAnAnswerWhateverItsTextSays) {
  // An estimator may word its own ERROR like a transport's: it is still an
  // answer, and the mission flies on.
  for (const std::string reason :
       {"protocol error: not mine", "reconnect failed: neither", "restart failed: nor this"}) {
    FailsAfterFour client(error_outcome(LinkStatus::kUp, reason));
    const MissionResult r = fly_for_a_minute(client);
    EXPECT_TRUE(r.complete) << reason << ": " << r.stop_reason;
    EXPECT_EQ(r.pings.size(), 31u);  // a ping every 2 s over 60 s, both ends
  }
}

TEST(LinkStatus, LinkFailedCountsTimeoutsAndBrokenLinksButNotAnswersOrCrashes) {
  FixOutcome f;
  for (const FixKind kind :
       {FixKind::kOk, FixKind::kNoFix, FixKind::kInvalidInput, FixKind::kError, FixKind::kCrash}) {
    f.kind = kind;
    f.link = LinkStatus::kUp;
    EXPECT_FALSE(link_failed(f)) << to_string(kind);
  }
  f.kind = FixKind::kTimeout;
  EXPECT_TRUE(link_failed(f));
  f.kind = FixKind::kError;
  f.link = LinkStatus::kGarbled;
  EXPECT_TRUE(link_failed(f));
  f.link = LinkStatus::kUnreachable;
  EXPECT_TRUE(link_failed(f));
}

// Vehicle software that is not a WireClient: it takes any plan and steers
// due east until t = 20 s.
class FakeVehicle final : public EstimatorClient, public wire::VehicleHelm {
 public:
  void configure(const LblConfig&) override {}
  void reset() override {}
  FixOutcome fix(const Ping&) override { return {}; }
  std::string describe() const override { return "fake vehicle"; }
  wire::VehicleHelm* steering() override { return this; }

  void send_plan(const wire::PlanHeader& header, const std::vector<Vec3>& waypoints) override {
    plan_speed_mps = header.speed_mps;
    plan = waypoints;
  }
  wire::HelmAnswer helm(const wire::NavRequest& sensors) override {
    wire::HelmAnswer answer;
    answer.kind = FixKind::kOk;
    answer.setpoint.heading_deg = 90.0;
    answer.setpoint.speed_mps = 1.0;
    answer.setpoint.done = sensors.t_s >= 20.0;
    ++helm_calls;
    return answer;
  }

  double plan_speed_mps = 0.0;
  std::vector<Vec3> plan;
  int helm_calls = 0;
};

TEST(Steering, AnyClientThatHandsOutAHelmSteersWithTheScenariosPlan) {
  const Scenario scenario = load_scenario("paper");
  FakeVehicle vehicle;
  const std::unique_ptr<Autopilot> helm = make_vehicle_autopilot(vehicle, *scenario.mission);
  EXPECT_EQ(vehicle.plan, lawnmower_waypoints(*scenario.mission));
  EXPECT_DOUBLE_EQ(vehicle.plan_speed_mps, scenario.mission->speed_mps);
  EXPECT_EQ(helm->describe(), "vehicle software (fake vehicle)");
  SteerInputs in;
  in.sensors.t_s = 25.0;
  const SteerOutcome out = helm->steer(in);
  EXPECT_EQ(out.kind, FixKind::kOk);
  EXPECT_DOUBLE_EQ(out.command.heading_deg, 90.0);
  EXPECT_TRUE(out.command.done);
  EXPECT_EQ(vehicle.helm_calls, 1);
}

TEST(Steering, AClientWithoutAHelmIsRefusedWithAWayOut) {
  const Scenario scenario = load_scenario("paper");
  FailsAfterFour fixes_only(FixOutcome{});
  EXPECT_EQ(fixes_only.steering(), nullptr);
  try {
    make_vehicle_autopilot(fixes_only, *scenario.mission);
    FAIL() << "a client that cannot steer was given the helm";
  } catch (const SetupError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("fails after four cannot steer"), std::string::npos) << why;
    EXPECT_NE(why.find("--helm simulator"), std::string::npos) << why;
  }
}

}  // namespace
}  // namespace lblcheck::sim
