#include "core/ping.h"

#include <cmath>

namespace lblcheck {

std::vector<double> beacon_turnarounds_s(const LblConfig& config) {
  std::vector<double> out(config.beacons.size());
  for (size_t b = 0; b < out.size(); ++b) out[b] = turnaround_of(config, b);
  return out;
}

bool turnarounds_agree(const LblConfig& config) {
  for (size_t b = 0; b < config.beacons.size(); ++b)
    if (turnaround_of(config, b) != config.turnaround_s) return false;
  return true;
}

std::optional<size_t> first_bad_turnaround(const LblConfig& config) {
  for (size_t b = 0; b < config.beacons.size(); ++b) {
    const std::optional<double>& own = config.beacons[b].turnaround_s;
    if (own && !(std::isfinite(*own) && *own >= 0.0)) return b;
  }
  return std::nullopt;
}

Ping with_common_turnaround(const LblConfig& config, const Ping& ping) {
  Ping out = ping;
  for (size_t b = 0; b < out.twtt_s.size() && b < config.beacons.size(); ++b)
    out.twtt_s[b] -= turnaround_of(config, b) - config.turnaround_s;  // NaN stays NaN
  return out;
}

}  // namespace lblcheck
