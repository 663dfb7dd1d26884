// The kinematic vehicle model and the lawnmower plan: limits hold, the plan
// has the paper's lanes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "core/errors.h"
#include "sim/internal/lawnmower.h"
#include "sim/internal/vehicle_model.h"

namespace lblcheck::sim {
namespace {

TEST(VehicleModel, TurnRateAndSpeedLimitsHoldForAnySetPoints) {
  const VehicleLimits limits{10.0, 2.5, 0.5};
  const double dt_s = 0.1;
  rc::check([&](int heading_sp_i, int speed_sp_i, int heading_i) {
    VehicleState s;
    s.heading_deg = wrap_deg(heading_i % 360);
    s.speed_mps = 1.5;
    const double heading_sp = heading_sp_i % 720;
    const double speed_sp = (speed_sp_i % 100) / 10.0;
    const VehicleState n = step_vehicle(s, heading_sp, speed_sp, dt_s, limits);
    RC_ASSERT(std::abs(wrap_deg(n.heading_deg - s.heading_deg)) <= 10.0 * dt_s + 1e-9);
    RC_ASSERT(n.speed_mps <= 2.5 + 1e-12);
    RC_ASSERT(n.speed_mps >= 0.0);
    RC_ASSERT(std::abs(n.speed_mps - s.speed_mps) <= 0.5 * dt_s + 1e-12);
    const double moved_m = (n.pos_end_m - s.pos_end_m).head<2>().norm();
    RC_ASSERT(std::abs(moved_m - n.speed_mps * dt_s) <= 1e-9);
  });
}

TEST(VehicleModel, HeadsNorthAlongPlusY) {
  VehicleState s;
  s.speed_mps = 1.0;
  const VehicleState n = step_vehicle(s, 0.0, 1.0, 1.0, VehicleLimits{});
  EXPECT_NEAR(n.pos_end_m.y(), 1.0, 1e-12);
  EXPECT_NEAR(n.pos_end_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(bearing_deg(Vec3(0, 0, 0), Vec3(1, 0, 0)), 90.0, 1e-12);
}

TEST(VehicleModel, SpeedSetPointAboveTheLimitIsClamped) {
  VehicleState s;
  s.speed_mps = 2.5;
  const VehicleState n = step_vehicle(s, 0.0, 10.0, 0.1, VehicleLimits{10.0, 2.5, 0.5});
  EXPECT_DOUBLE_EQ(n.speed_mps, 2.5);
}

TEST(Lawnmower, PaperPlanHasNineNorthSouthLanes) {
  MissionSpec spec;  // 10..90, 10 m lanes
  const std::vector<Vec3> w = lawnmower_waypoints(spec);
  ASSERT_EQ(w.size(), 18u);
  EXPECT_DOUBLE_EQ(w[0].x(), 10.0);
  EXPECT_DOUBLE_EQ(w[0].y(), 10.0);
  EXPECT_DOUBLE_EQ(w[1].y(), 90.0);
  EXPECT_DOUBLE_EQ(w[8].x(), 50.0);  // the lane through the centre
  EXPECT_DOUBLE_EQ(w[17].x(), 90.0);
  EXPECT_DOUBLE_EQ(path_length_m(w), 9 * 80.0 + 8 * 10.0);
}

TEST(Lawnmower, BadSpecIsInputError) {
  MissionSpec spec;
  spec.lane_spacing_m = 0.0;
  EXPECT_THROW(lawnmower_waypoints(spec), InputError);
  spec = MissionSpec{};
  spec.x1_m = spec.x0_m;
  EXPECT_THROW(lawnmower_waypoints(spec), InputError);
}

TEST(Lawnmower, GuideFinishesThePlanWithTheTurnLimit) {
  MissionSpec spec;
  WaypointGuide guide(lawnmower_waypoints(spec), 8.0);
  VehicleState v;
  v.pos_end_m = guide.waypoints().front();
  v.speed_mps = spec.speed_mps;
  const VehicleLimits limits{spec.max_turn_rate_dps, spec.max_speed_mps, 0.5};
  int steps = 0;
  double max_lane_error_m = 0.0;
  while (!guide.finished() && steps < 20000) {
    const double sp = guide.heading_setpoint_deg(v.pos_end_m);
    v = step_vehicle(v, sp, spec.speed_mps, 0.1, limits);
    if (v.pos_end_m.y() > 30 && v.pos_end_m.y() < 70) {
      const double lane_x = 10.0 * std::round(v.pos_end_m.x() / 10.0);
      max_lane_error_m = std::max(max_lane_error_m, std::abs(v.pos_end_m.x() - lane_x));
    }
    ++steps;
  }
  EXPECT_TRUE(guide.finished());
  EXPECT_LT(steps, 8000);            // the plan takes ~533 s; no orbiting
  EXPECT_LT(max_lane_error_m, 1.0);  // mid-lane the vehicle is back on its lane
}

}  // namespace
}  // namespace lblcheck::sim
