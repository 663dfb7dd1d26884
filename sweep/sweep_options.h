// Everything that defines a sweep's results (and so its resume fingerprint),
// validated in one place.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "sweep/cell_ping.h"
#include "sweep/verdict.h"
#include "transport/resource_meter.h"

namespace lblcheck {
struct Scenario;
}

namespace lblcheck::sweep {

struct SweepOptions {
  std::string times = "exact";          // exact | image | grt | table:FILE | arr:FILE
  std::optional<double> trigger_level;  // volts; default: the scenario's first trigger level
  double spacing_m = 2.0;               // base grid spacing (adjusted to divide the area evenly)
  std::optional<std::array<double, 4>> area;  // x0, y0, x1, y1 (m); default: beacon bounding box
  bool give_depth = true;      // the estimator and the oracle are told the vehicle depth
  int threads = 0;             // 0 = one per core
  int refine_levels = 3;       // 3 x 3 splits where neighbouring verdicts differ; 3 = spacing / 27
  ToleranceOptions tolerance;  // includes the timing noise sigma actually added
  uint64_t seed = 1;           // noise seed (and the estimator's create() seed)
  // Stimuli real estimators depend on: a dead-reckoning prior at the truth
  // plus this offset (unset: no prior), and the pings' time.
  std::optional<Vec3> prior_offset_m;
  double ping_time_s = 0.0;
  // The vehicle's velocity (END, m/s; z 0) while each cell's replies are
  // timed, heading where it moves; zero: the static timing. The truth is the
  // reference point at the interrogation.
  Vec3 velocity_end_mps = Vec3::Zero();
  bool resume = false;
  // DEADLINE_MISS and LEAK: judged from timing, so they never change a cell
  // and are left out of the fingerprint.
  ResourceLimits resources;
  // Test hook: compute at most this many new cells, then stop as if interrupted.
  std::optional<uint64_t> stop_after_cells;

  std::string validate() const;  // empty when valid
};

// The sweep's area: options.area, or the beacons' bounding box (padded by
// the spacing when the beacons lie on a line).
std::array<double, 4> sweep_area(const Scenario& scenario, const SweepOptions& options);
double trigger_level_for(const Scenario& scenario, const SweepOptions& options);
int thread_count(const SweepOptions& options);
// How each cell's ping is made (noise, depth, prior, time) for these options.
PingSettings ping_settings_for(const Scenario& scenario, const SweepOptions& options);

}  // namespace lblcheck::sweep
