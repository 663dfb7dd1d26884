// The reply times of isovelocity water without boundaries: straight lines
// at the configuration's sound speed. The exact times every hand-built ping
// (conformance cases, oracle tests, benchmarks) starts from, in one place so
// that a case and the check judging it cannot disagree about them.
#pragma once

#include <vector>

#include "core/ping.h"

namespace lblcheck {

// One-way travel time (s) from pos_end_m to each beacon, in config order.
inline std::vector<double> straight_line_one_way_s(const LblConfig& config, const Vec3& pos_end_m) {
  std::vector<double> out;
  out.reserve(config.beacons.size());
  for (const Beacon& b : config.beacons) {
    out.push_back((b.pos_end_m - pos_end_m).norm() / config.sound_speed_mps);
  }
  return out;
}

// Round-trip time (s) to each beacon, its turnaround included.
inline std::vector<double> straight_line_twtt_s(const LblConfig& config, const Vec3& pos_end_m) {
  std::vector<double> out = straight_line_one_way_s(config, pos_end_m);
  for (size_t b = 0; b < out.size(); ++b) out[b] = round_trip_s(out[b], turnaround_of(config, b));
  return out;
}

}  // namespace lblcheck
