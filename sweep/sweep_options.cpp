#include "sweep/sweep_options.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/run_control.h"
#include "scenarios/lbl_config.h"
#include "scenarios/scenario.h"

namespace lblcheck::sweep {

std::string SweepOptions::validate() const {
  if (times.empty()) return "times: must name a reply-time source";
  if (trigger_level && (!std::isfinite(*trigger_level) || *trigger_level <= 0.0)) {
    return "trigger_level: must be a finite level > 0 (volts)";
  }
  if (!std::isfinite(spacing_m) || spacing_m <= 0.0) return "spacing_m: must be > 0";
  if (threads < 0 || threads > kMaxThreads)
    return "threads: must be 0 (one per core) .. " + std::to_string(kMaxThreads);
  if (refine_levels < 0 || refine_levels > 6) return "refine_levels: must be 0..6";
  if (stop_after_cells && *stop_after_cells == 0) return "stop_after_cells: must be > 0";
  if (prior_offset_m && !prior_offset_m->allFinite()) return "prior_offset_m: must be finite";
  if (!std::isfinite(ping_time_s) || ping_time_s < 0.0) return "ping_time_s: must be >= 0";
  if (!velocity_end_mps.allFinite() || velocity_end_mps.norm() > kMaxVehicleSpeedMps)
    return "velocity_end_mps: must be finite, at most " +
           std::to_string(static_cast<int>(kMaxVehicleSpeedMps)) + " m/s";
  if (const std::string bad = resources.validate(); !bad.empty()) return bad;
  return tolerance.validate();
}

std::array<double, 4> sweep_area(const Scenario& scenario, const SweepOptions& options) {
  if (options.area) return *options.area;
  if (scenario.beacons.empty()) return {0, 0, 100, 100};
  double x0 = scenario.beacons[0].pos_end_m.x(), x1 = x0;
  double y0 = scenario.beacons[0].pos_end_m.y(), y1 = y0;
  for (const Beacon& b : scenario.beacons) {
    x0 = std::min(x0, b.pos_end_m.x()), x1 = std::max(x1, b.pos_end_m.x());
    y0 = std::min(y0, b.pos_end_m.y()), y1 = std::max(y1, b.pos_end_m.y());
  }
  if (x1 - x0 < options.spacing_m) x0 -= options.spacing_m, x1 += options.spacing_m;
  if (y1 - y0 < options.spacing_m) y0 -= options.spacing_m, y1 += options.spacing_m;
  return {x0, y0, x1, y1};
}

double trigger_level_for(const Scenario& scenario, const SweepOptions& options) {
  if (options.trigger_level) return *options.trigger_level;
  return scenario.trigger_levels.empty() ? 0.005 : scenario.trigger_levels.front();
}

int thread_count(const SweepOptions& options) {
  if (options.threads > 0) return options.threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

PingSettings ping_settings_for(const Scenario& scenario, const SweepOptions& options) {
  PingSettings settings;
  settings.noise_sigma_s = options.tolerance.noise_sigma_s;
  settings.seed = options.seed;
  settings.give_depth = options.give_depth;
  settings.turnaround_s = beacon_turnarounds_s(make_lbl_config(scenario));
  settings.prior_offset_m = options.prior_offset_m;
  settings.t_s = options.ping_time_s;
  if (!options.velocity_end_mps.isZero(0.0))
    settings.motion = motion_along(options.velocity_end_mps);
  if (scenario.ranging.one_way)
    settings.one_way = OneWayClocks{scenario.ranging.vehicle_clock, scenario.ranging.beacon_clocks};
  return settings;
}

}  // namespace lblcheck::sweep
