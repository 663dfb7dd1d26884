// The ping a sweep sends for one vehicle position: reply times from the
// source, Gaussian timing noise seeded by the position itself (so a cell's
// ping never depends on thread count, order, or refinement history), the
// round trip 2 x one-way + turnaround (a moving vehicle: out leg +
// turnaround + back leg, the same noise on each leg), and the depth-sensor
// reading.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/ping.h"
#include "replies/one_way_replies.h"
#include "replies/reply_source.h"
#include "scenarios/scenario.h"

namespace lblcheck::sweep {

struct PingSettings {
  double noise_sigma_s = 0.0;  // one-way timing noise (seconds, 1 sigma)
  uint64_t seed = 1;
  bool give_depth = true;  // the estimator has a depth sensor
  // Each beacon's turnaround delay (beacon_turnarounds_s), or one for all.
  std::vector<double> turnaround_s{0.0};
  double turnaround_for(size_t b) const { return turnaround_at(turnaround_s, b); }
  // A dead-reckoning prior at the truth plus this offset (END, m); none when unset.
  std::optional<Vec3> prior_offset_m;
  double t_s = 0.0;  // the ping's time (long uptimes: where time counters wrap)
  // The vehicle's motion over the ping (unset or at rest: the static
  // timing). The replies are the moving vehicle's; the truth is the
  // reference point at the interrogation; the ping carries the motion so the
  // oracle solves with it (estimators are not told).
  std::optional<VehicleMotion> motion;
  // One-way ranging (synchronised clocks): the replies are the one-way times
  // these clocks measure, given as 2 x one-way + the beacon's delay. The
  // ping then carries no motion: the oracle's motion model is two-way.
  std::optional<OneWayClocks> one_way;
};

struct CellPing {
  Ping ping;
  Vec3 truth_end_m = Vec3::Zero();
  std::vector<bool> direct;         // per beacon: the direct path triggered
  std::vector<std::string> labels;  // per beacon: direct | bounce:K | none
};

CellPing make_cell_ping(const ReplySource& source, const PingSettings& settings,
                        const Vec3& vehicle_end_m);

// Deterministic standard normal from a seed and a stream index (splitmix64 +
// Box-Muller): portable, unlike std::normal_distribution.
double seeded_normal(uint64_t seed, uint64_t stream);

}  // namespace lblcheck::sweep
