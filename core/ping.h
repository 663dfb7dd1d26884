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
  // The transponders' turnaround delay inside each round trip: the
  // scenario-wide value, for every beacon that has none of its own
  // (Beacon::turnaround_s).
  double turnaround_s = 0.0;
  // One-way timing noise the harness puts on the replies, told to the
  // estimator (range sigma = sound_speed_mps * it); 0: not stated.
  double timing_sigma_s = 0.0;
  // The replies were timed one way, by synchronised clocks: each twtt_s is
  // then 2 x the measured one-way time + the beacon's turnaround delay (its
  // transmit slot), the round trip a two-way estimator ranges right from.
  bool one_way = false;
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

// Beacon b's turnaround delay: its own, else the configuration's.
inline double turnaround_of(const LblConfig& config, size_t b) {
  return config.beacons[b].turnaround_s.value_or(config.turnaround_s);
}
// Every beacon's turnaround delay, in beacon order.
std::vector<double> beacon_turnarounds_s(const LblConfig& config);
// True when every beacon's delay is the configuration's: a reader of
// turnaround_s alone (an older plugin) then sees the whole truth.
bool turnarounds_agree(const LblConfig& config);
// The first beacon whose own delay is negative or not finite, if any.
std::optional<size_t> first_bad_turnaround(const LblConfig& config);
// The ping as an estimator that knows only the configuration's single
// turnaround must see it to range right: each reply moved by the difference
// between its beacon's delay and that one.
Ping with_common_turnaround(const LblConfig& config, const Ping& ping);

// Round-trip time for a one-way travel time (the paper's reciprocity assumption).
inline double round_trip_s(double one_way_s, double turnaround_s) {
  return 2.0 * one_way_s + turnaround_s;
}
// One-way range implied by a round-trip time.
inline double range_from_twtt_m(double twtt_s, double sound_speed_mps, double turnaround_s) {
  return 0.5 * (twtt_s - turnaround_s) * sound_speed_mps;
}

}  // namespace lblcheck
