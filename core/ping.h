// What an LBL estimator is given: the fixed configuration (beacons, sound
// speed, turnaround) and, per ping, the round-trip reply times. Shared by the
// oracle, the estimator transports and the sweeps, so that every party sees
// exactly the same ping.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "core/geometry.h"
#include "core/vehicle_motion.h"

namespace lblcheck {

struct LblConfig {
  std::vector<Beacon> beacons;
  double sound_speed_mps = 1535.0;
  double turnaround_s = 0.0;  // transponder turn-around delay inside each round trip
  // One-way timing noise the harness puts on the replies, told to the
  // estimator (range sigma = sound_speed_mps * it); 0: not stated.
  double timing_sigma_s = 0.0;
};

struct Ping {
  double t_s = 0.0;
  std::vector<double> twtt_s;           // round-trip time per beacon (config order); NaN = no reply
  std::optional<double> depth_m;        // depth-sensor reading: solve in 2-D at this depth
  std::optional<Vec3> prior_pos_end_m;  // dead-reckoning prior, for estimators that want one
  // How the vehicle moved while the replies were timed (core/vehicle_motion.h),
  // when the harness modelled it: positions then mean the reference point at
  // the interrogation (t_s). The oracle solves with it; estimators are not
  // told it (the plugin ABI carries no velocity), so one that ignores motion
  // shows the error motion makes.
  std::optional<VehicleMotion> motion;

  static bool is_reply(double twtt_s) { return std::isfinite(twtt_s); }
};

// Round-trip time for a one-way travel time (the paper's reciprocity assumption).
inline double round_trip_s(double one_way_s, double turnaround_s) {
  return 2.0 * one_way_s + turnaround_s;
}
// One-way range implied by a round-trip time.
inline double range_from_twtt_m(double twtt_s, double sound_speed_mps, double turnaround_s) {
  return 0.5 * (twtt_s - turnaround_s) * sound_speed_mps;
}

}  // namespace lblcheck
