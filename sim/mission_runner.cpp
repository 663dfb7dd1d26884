#include "sim/mission_runner.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>

#include "core/errors.h"
#include "core/ping.h"
#include "replies/moving_replies.h"
#include "replies/one_way_replies.h"
#include "replies/reply_source_factory.h"
#include "scenarios/lbl_config.h"
#include "sim/internal/lawnmower.h"
#include "sim/internal/realtime_pacer.h"
#include "sim/internal/vehicle_model.h"

namespace lblcheck::sim {
namespace {
constexpr double kMinStep_s = 1e-3;
}

std::string MissionOptions::validate() const {
  // Below a millisecond the vehicle model is no more accurate, and a long
  // mission would take billions of steps.
  if (!(step_s >= kMinStep_s) || step_s > 1.0) {
    return "step_s must be between 0.001 and 1 s";
  }
  if (!(lookahead_m > 0.0)) {
    return "lookahead_m must be > 0 m";
  }
  if (!(max_duration_s >= 0.0)) {
    return "max_duration_s must be >= 0 s";
  }
  if (!(trigger_level >= 0.0)) {
    return "trigger level must be > 0 V (0 = the scenario's)";
  }
  if (helm == Helm::kVehicle && loop != LoopMode::kClosed) {
    return "the vehicle software steers only in closed loop (--loop closed)";
  }
  if (max_consecutive_timeouts < 1) {
    return "max_consecutive_timeouts must be >= 1";
  }
  return {};
}

LoopMode parse_loop_mode(const std::string& text) {
  if (text == "open") {
    return LoopMode::kOpen;
  }
  if (text == "closed") {
    return LoopMode::kClosed;
  }
  throw InputError::option("loop", "expected open or closed, got '" + text + "'");
}

namespace {

// How the vehicle moves while this ping's replies are timed: its velocity
// over the ground (through the water along the heading, plus the current)
// and heading, held over the round trip (a fraction of a second).
VehicleMotion ping_motion(const VehicleState& vehicle, const Vec3& current_mps,
                          const Vec3& lever_arm_frd_m) {
  const double h_rad = vehicle.heading_deg * std::numbers::pi / 180.0;
  VehicleMotion m;
  m.velocity_end_mps =
      Vec3(std::sin(h_rad), std::cos(h_rad), 0.0) * vehicle.speed_mps + current_mps;
  m.heading_deg = vehicle.heading_deg;
  m.lever_arm_frd_m = lever_arm_frd_m;
  return m;
}

// "12.3" rather than std::to_string's "12.300000", for stop reasons.
std::string time_text(double t_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", t_s);
  return text;
}

// Compass degrees in [0, 360) from the model's (-180, 180].
double compass_deg(double heading_deg) {
  const double h = std::fmod(heading_deg, 360.0);
  return h < 0.0 ? h + 360.0 : h;
}

}  // namespace

MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
                          EstimatorClient& client, const MissionControl& control) {
  if (!scenario.mission) {
    throw InputError(scenario.source, "mission", "the scenario has no mission");
  }
  if (const std::string why = options.validate(); !why.empty()) {
    throw InputError("mission", why);
  }
  const MissionSpec& spec = *scenario.mission;
  const VehicleLimits limits{spec.max_turn_rate_dps, spec.max_speed_mps, 0.5};
  if (const std::string why = limits.validate(); !why.empty()) {
    throw InputError("mission", why);
  }
  if (!(spec.ping_interval_s > 0.0)) {
    throw InputError("mission", "ping_interval_s", "must be > 0 s");
  }
  const double trigger =
      options.trigger_level > 0.0
          ? options.trigger_level
          : (scenario.trigger_levels.empty() ? 0.005 : scenario.trigger_levels.front());
  const std::unique_ptr<ReplySource> source = make_reply_source(options.times, scenario, trigger);

  MissionResult result;
  result.waypoints_end_m = lawnmower_waypoints(spec);
  std::unique_ptr<Autopilot> own_autopilot;
  Autopilot* autopilot = control.autopilot;
  if (autopilot == nullptr) {
    own_autopilot = make_plan_autopilot(result.waypoints_end_m, spec.speed_mps, options.lookahead_m,
                                        options.loop);
    autopilot = own_autopilot.get();
  }
  result.steered_by = autopilot->describe();
  const double planned_s = path_length_m(result.waypoints_end_m) / spec.speed_mps;
  // A closed-loop vehicle lost by its navigation must still end: 3x the plan.
  const double limit_s =
      options.max_duration_s > 0.0 ? options.max_duration_s : 3.0 * planned_s + 60.0;
  const Vec3 current_mps(spec.current_east_mps, spec.current_north_mps, 0.0);
  const std::vector<double> turnarounds_s = beacon_turnarounds_s(make_lbl_config(scenario));
  const OneWayClocks clocks{scenario.ranging.vehicle_clock, scenario.ranging.beacon_clocks};

  VehicleState vehicle;
  vehicle.pos_end_m = result.waypoints_end_m.front();
  vehicle.heading_deg = bearing_deg(result.waypoints_end_m[0], result.waypoints_end_m[1]);
  vehicle.speed_mps = std::min(spec.speed_mps, spec.max_speed_mps);
  Vec3 nav_pos_end_m = vehicle.pos_end_m;  // the vehicle's own estimate (closed loop)
  HelmCommand command{vehicle.heading_deg, vehicle.speed_mps, false};

  const RealtimePacer pacer(options.realtime);
  // Integer step counters keep the schedule free of accumulated rounding.
  const long steps_per_record = std::max(1L, std::lround(1.0 / options.step_s));
  long step = 0;
  long ping_index = 0;
  int consecutive_failures = 0;
  std::string first_failure;
  int consecutive_helm_failures = 0;
  for (;;) {
    const double t_s = static_cast<double>(step) * options.step_s;
    if (step % steps_per_record == 0) {
      result.true_path_end_m.push_back(vehicle.pos_end_m);
    }
    const double next_ping_t_s = static_cast<double>(ping_index) * spec.ping_interval_s;
    const FixOutcome* fix_now = nullptr;
    // Realtime: every model step waits for its wall-clock time, so the
    // vehicle software sees pings and sensor readings (NAV) at their times.
    pacer.wait_until(t_s);
    if (control.stop && control.stop->load()) {
      result.stop_reason = "interrupted";
      break;
    }
    if (t_s + 1e-9 >= next_ping_t_s) {
      PingRow row;
      row.t_s = t_s;
      row.wall_s = pacer.wall_elapsed_s();
      row.true_pos_end_m = vehicle.pos_end_m;
      // The truth is the reference point at the interrogation; the replies
      // are timed as the vehicle moves on.
      const VehicleMotion motion = ping_motion(vehicle, current_mps, spec.lever_arm_frd_m);
      row.twtt_s = moving_twtt_s(
          scenario.ranging.one_way
              ? one_way_replies(*source, vehicle.pos_end_m, motion, t_s, turnarounds_s, clocks)
              : moving_replies(*source, vehicle.pos_end_m, motion, turnarounds_s),
          turnarounds_s);
      Ping ping;
      ping.t_s = t_s;
      ping.twtt_s = row.twtt_s;
      if (options.give_depth) {
        ping.depth_m = vehicle.pos_end_m.z();
      }
      ping.prior_pos_end_m = nav_pos_end_m;
      row.fix = client.fix(ping);
      ++ping_index;
      if (row.fix.has_position()) {
        nav_pos_end_m = *row.fix.pos_end_m;
      }
      result.pings.push_back(row);
      fix_now = &result.pings.back().fix;
      if (control.on_ping) {
        control.on_ping(result.pings.back());
      }
      if (row.fix.kind == FixKind::kCrash || row.fix.kind == FixKind::kSandboxViolation) {
        result.stop_reason =
            "the estimator disconnected or died at t = " + time_text(t_s) + " s: " + row.fix.reason;
        break;
      }
      // An estimator that stops answering, answers garbage or drops the link
      // for good ends the mission: going on would only repeat the failure.
      if (!link_failed(row.fix)) {
        consecutive_failures = 0;
      } else if (++consecutive_failures == 1) {
        first_failure = "at t = " + time_text(t_s) + " s: " + row.fix.reason;
      }
      if (consecutive_failures >= options.max_consecutive_timeouts) {
        result.stop_reason = "the estimator stopped answering or sent unusable messages (" +
                             std::to_string(consecutive_failures) +
                             " failed pings in a row; first " + first_failure +
                             (consecutive_failures > 1 ? "; last: " + row.fix.reason : "") + ")";
        break;
      }
    }
    SteerInputs in;
    in.sensors.t_s = t_s;
    if (options.give_depth) {
      in.sensors.depth_m = vehicle.pos_end_m.z();
    }
    in.sensors.heading_deg = compass_deg(vehicle.heading_deg);
    in.sensors.speed_mps = vehicle.speed_mps;
    in.fix = fix_now;
    in.nav_pos_end_m = nav_pos_end_m;
    in.true_pos_end_m = vehicle.pos_end_m;
    const SteerOutcome steered = autopilot->steer(in);
    if (steered.kind == FixKind::kOk) {
      command = steered.command;
      consecutive_helm_failures = 0;
    } else {
      // A real autopilot holds its last command through a missed message.
      ++result.helm_failures;
      ++consecutive_helm_failures;
      if (steered.kind == FixKind::kCrash ||
          consecutive_helm_failures >= options.max_consecutive_timeouts) {
        result.stop_reason =
            "no usable set-points from " + result.steered_by + " at t = " + time_text(t_s) +
            " s (" + std::to_string(consecutive_helm_failures) + " in a row): " + steered.reason;
        break;
      }
    }
    if (command.done) {
      result.complete = true;
      break;
    }
    if (t_s >= limit_s) {
      result.complete = options.max_duration_s > 0.0;
      if (!result.complete) {
        result.stop_reason = "the vehicle did not finish the plan in time";
      }
      break;
    }
    vehicle = step_vehicle(vehicle, command.heading_deg, command.speed_mps, options.step_s, limits);
    // The current carries the vehicle; its sensors do not see it.
    vehicle.pos_end_m += current_mps * options.step_s;
    vehicle.pos_end_m.z() = spec.depth_m;
    // Dead reckoning from heading and speed through the water.
    const double h_rad = vehicle.heading_deg * std::numbers::pi / 180.0;
    nav_pos_end_m +=
        Vec3(std::sin(h_rad), std::cos(h_rad), 0.0) * (vehicle.speed_mps * options.step_s);
    ++step;
  }
  result.sim_duration_s = static_cast<double>(step) * options.step_s;
  return result;
}

}  // namespace lblcheck::sim
