#include "sim/mission_runner.h"

#include <cmath>
#include <limits>
#include <memory>

#include "acoustics/reply_source.h"
#include "core/errors.h"
#include "core/ping.h"
#include "scenarios/lbl_config.h"
#include "sim/lawnmower.h"
#include "sim/realtime_pacer.h"
#include "sim/vehicle_model.h"

namespace lblcheck::sim {

std::string MissionOptions::validate() const {
  if (!(step_s > 0.0) || step_s > 1.0) return "step_s must be in (0, 1] s";
  if (!(lookahead_m > 0.0)) return "lookahead_m must be > 0 m";
  if (!(max_duration_s >= 0.0)) return "max_duration_s must be >= 0 s";
  if (!(trigger_level >= 0.0)) return "trigger level must be > 0 V (0 = the scenario's)";
  if (max_consecutive_timeouts < 1) return "max_consecutive_timeouts must be >= 1";
  return {};
}

LoopMode parse_loop_mode(const std::string& text) {
  if (text == "open") return LoopMode::kOpen;
  if (text == "closed") return LoopMode::kClosed;
  throw InputError("--loop", "expected open or closed, got '" + text + "'");
}

namespace {

std::vector<double> round_trips_s(const ReplySource& source, const Vec3& pos_end_m,
                                  double turnaround_s) {
  std::vector<double> out;
  for (const BeaconReply& r : source.replies(pos_end_m)) {
    out.push_back(r.replied ? round_trip_s(r.one_way_s, turnaround_s)
                            : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace

MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
                          EstimatorClient& client, const MissionControl& control) {
  if (!scenario.mission)
    throw InputError(scenario.source, "mission", "the scenario has no mission");
  if (const std::string why = options.validate(); !why.empty()) throw InputError("mission", why);
  const MissionSpec& spec = *scenario.mission;
  const VehicleLimits limits{spec.max_turn_rate_dps, spec.max_speed_mps, 0.5};
  if (const std::string why = limits.validate(); !why.empty()) throw InputError("mission", why);
  if (!(spec.ping_interval_s > 0.0))
    throw InputError("mission", "ping_interval_s", "must be > 0 s");
  const double trigger =
      options.trigger_level > 0.0
          ? options.trigger_level
          : (scenario.trigger_levels.empty() ? 0.005 : scenario.trigger_levels.front());
  const std::unique_ptr<ReplySource> source = make_reply_source(options.times, scenario, trigger);

  MissionResult result;
  result.waypoints_end_m = lawnmower_waypoints(spec);
  WaypointGuide guide(result.waypoints_end_m, options.lookahead_m);
  const double planned_s = path_length_m(result.waypoints_end_m) / spec.speed_mps;
  // A closed-loop vehicle lost by its navigation must still end: 3x the plan.
  const double limit_s =
      options.max_duration_s > 0.0 ? options.max_duration_s : 3.0 * planned_s + 60.0;

  VehicleState vehicle;
  vehicle.pos_end_m = result.waypoints_end_m.front();
  vehicle.heading_deg = bearing_deg(result.waypoints_end_m[0], result.waypoints_end_m[1]);
  vehicle.speed_mps = std::min(spec.speed_mps, spec.max_speed_mps);
  Vec3 nav_pos_end_m = vehicle.pos_end_m;  // the vehicle's own estimate (closed loop)

  const RealtimePacer pacer(options.realtime);
  // Integer step counters keep the schedule free of accumulated rounding.
  const long steps_per_record = std::max(1L, std::lround(1.0 / options.step_s));
  long step = 0;
  long ping_index = 0;
  int consecutive_timeouts = 0;
  for (;;) {
    const double t_s = step * options.step_s;
    if (step % steps_per_record == 0) result.true_path_end_m.push_back(vehicle.pos_end_m);
    const double next_ping_t_s = ping_index * spec.ping_interval_s;
    if (t_s + 1e-9 >= next_ping_t_s) {
      if (control.stop && control.stop->load()) {
        result.stop_reason = "interrupted";
        break;
      }
      pacer.wait_until(t_s);
      PingRow row;
      row.t_s = t_s;
      row.wall_s = pacer.wall_elapsed_s();
      row.true_pos_end_m = vehicle.pos_end_m;
      row.twtt_s = round_trips_s(*source, vehicle.pos_end_m, scenario.turnaround_s);
      Ping ping;
      ping.t_s = t_s;
      ping.twtt_s = row.twtt_s;
      if (options.give_depth) ping.depth_m = vehicle.pos_end_m.z();
      ping.prior_pos_end_m = nav_pos_end_m;
      row.fix = client.fix(ping);
      ++ping_index;
      if (row.fix.valid && row.fix.pos_end_m.allFinite()) nav_pos_end_m = row.fix.pos_end_m;
      result.pings.push_back(row);
      if (control.on_ping) control.on_ping(result.pings.back());
      if (row.fix.kind == FixKind::kCrash) {
        result.stop_reason = "the estimator disconnected or died at t = " + std::to_string(t_s) +
                             " s: " + row.fix.reason;
        break;
      }
      consecutive_timeouts = row.fix.kind == FixKind::kTimeout ? consecutive_timeouts + 1 : 0;
      if (consecutive_timeouts >= options.max_consecutive_timeouts) {
        result.stop_reason = "the estimator stopped answering (" +
                             std::to_string(consecutive_timeouts) +
                             " timeouts in a row) at t = " + std::to_string(t_s) + " s";
        break;
      }
    }
    const Vec3& guide_pos = options.loop == LoopMode::kClosed ? nav_pos_end_m : vehicle.pos_end_m;
    const double heading_sp = guide.heading_setpoint_deg(guide_pos);
    if (guide.finished()) {
      result.complete = true;
      break;
    }
    if (t_s >= limit_s) {
      result.complete = options.max_duration_s > 0.0;
      if (!result.complete) result.stop_reason = "the vehicle did not finish the plan in time";
      break;
    }
    const VehicleState before = vehicle;
    vehicle = step_vehicle(vehicle, heading_sp, spec.speed_mps, options.step_s, limits);
    vehicle.pos_end_m.z() = spec.depth_m;
    // Dead reckoning: the vehicle knows its heading and speed, not its drift.
    nav_pos_end_m += vehicle.pos_end_m - before.pos_end_m;
    ++step;
  }
  result.sim_duration_s = step * options.step_s;
  return result;
}

}  // namespace lblcheck::sim
