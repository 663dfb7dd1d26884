// The HIL mission: a kinematic vehicle flies the scenario's lawnmower plan;
// every ping interval the simulator computes each beacon's reply time at the
// vehicle's true position (from the chosen reply source) and hands the
// estimator those round trips plus the depth; the estimator's fix is
// recorded. Who steers is an Autopilot (sim/autopilot.h): by default the
// simulator's guidance, from the true position in open loop (the vehicle
// follows the plan) or from the navigation estimate in closed loop (the last
// fix carried forward by dead reckoning, so navigation errors change the
// path); in closed-loop HIL, the vehicle software's own set-points.
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "scenarios/scenario.h"
#include "sim/autopilot.h"
#include "transport/estimator_client.h"

namespace lblcheck::sim {

struct MissionOptions {
  std::string times = "exact";  // exact | image | grt | table:FILE | arr:FILE
  double trigger_level = 0.0;   // volts, for image/grt; 0 = the scenario's first
  LoopMode loop = LoopMode::kOpen;
  // kVehicle (closed loop only): the estimator is vehicle software that steers
  // over the wire; fly_mission_with_client() hands it the plan.
  Helm helm = Helm::kSimulator;
  bool realtime = false;        // pace pings to wall-clock time
  bool give_depth = true;       // the estimator gets the depth-sensor reading
  uint64_t seed = 1;            // estimator create() seed
  double step_s = 0.1;          // vehicle model integration step (s)
  double lookahead_m = 8.0;     // guidance look-ahead distance (m)
  double max_duration_s = 0.0;  // stop after this simulated time (s); 0 = when the plan is flown
  // The mission ends when the estimator times out, or sends malformed
  // messages, this many times in a row (and likewise for the helm).
  int max_consecutive_timeouts = 3;
  // Empty when usable, else why not.
  std::string validate() const;
};

LoopMode parse_loop_mode(const std::string& text);  // "open" | "closed"; InputError otherwise

struct PingRow {
  double t_s = 0.0;
  double wall_s = 0.0;  // wall-clock seconds since the mission started when this ping was sent
  Vec3 true_pos_end_m = Vec3::Zero();
  std::vector<double> twtt_s;  // per beacon, NaN = no reply
  FixOutcome fix;
};

struct MissionResult {
  std::vector<PingRow> pings;
  std::vector<Vec3> true_path_end_m;  // the vehicle's true positions, one per second of sim time
  std::vector<Vec3> waypoints_end_m;
  bool complete = false;  // false: stopped early (estimator gone, not answering, interrupted)
  std::string stop_reason;
  double sim_duration_s = 0.0;
  std::string steered_by;  // the autopilot's description
  int helm_failures = 0;   // steps without a usable set-point (the last one was held)
};

struct MissionControl {
  std::function<void(const PingRow&)> on_ping;  // called as each ping completes (stream it)
  const std::atomic<bool>* stop = nullptr;      // set to interrupt
  Autopilot* autopilot = nullptr;  // null: the simulator's own guidance, per options.loop
};

// Flies the mission with `client` (already configured for make_lbl_config(scenario)).
// Throws InputError when the scenario has no mission or options are unusable.
// Estimator failures are statuses in the result, not exceptions.
MissionResult run_mission(const Scenario& scenario, const MissionOptions& options,
                          EstimatorClient& client, const MissionControl& control = {});

}  // namespace lblcheck::sim
