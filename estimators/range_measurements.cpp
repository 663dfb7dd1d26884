#include "estimators/range_measurements.h"

#include <cmath>
#include <cstdio>

namespace lblcheck::estimators {
namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0) {
  char text[LBLCHECK_REASON_LEN];
  std::snprintf(text, sizeof(text), fmt, a, b, c);
  return text;
}

}  // namespace

std::string read_beacons(const lblcheck_config& config, BeaconArray& out) {
  if (config.num_beacons < 1 || config.num_beacons > LBLCHECK_MAX_BEACONS)
    return "num_beacons " + std::to_string(config.num_beacons) + " is outside 1.." +
           std::to_string(LBLCHECK_MAX_BEACONS);
  if (!std::isfinite(config.sound_speed_mps) || config.sound_speed_mps <= 0.0)
    return format("sound speed %g m/s is not a positive finite number", config.sound_speed_mps);
  if (!std::isfinite(config.turnaround_s) || config.turnaround_s < 0.0)
    return format("turnaround %g s is not a non-negative finite number", config.turnaround_s);
  out.count = static_cast<int>(config.num_beacons);
  out.sound_speed_mps = config.sound_speed_mps;
  for (int i = 0; i < out.count; ++i) {
    out.turnaround_s[i] = config.beacon_turnaround_s[i];
    if (!std::isfinite(out.turnaround_s[i]) || out.turnaround_s[i] < 0.0)
      return format("beacon %.0f: turnaround %g s is not a non-negative finite number", i + 1.0,
                    out.turnaround_s[i]);
    const lblcheck_beacon& b = config.beacons[i];
    if (!std::isfinite(b.x_m) || !std::isfinite(b.y_m) || !std::isfinite(b.z_m))
      return "beacon " + std::to_string(i + 1) + " has a non-finite coordinate";
    out.pos_end_m[i] = Vec3(b.x_m, b.y_m, b.z_m);
    out.coincides_with[i] = -1;
    for (int j = 0; j < i; ++j)
      if ((out.pos_end_m[i] - out.pos_end_m[j]).norm() < kCoincidentM) {
        out.coincides_with[i] = j;
        break;
      }
  }
  return {};
}

lblcheck_status read_ranges(const BeaconArray& beacons, const lblcheck_ping& ping,
                            double max_range_m, RangeSet& out, std::string& reason) {
  if (static_cast<int>(ping.num_beacons) != beacons.count) {
    reason = "ping has " + std::to_string(ping.num_beacons) + " reply times, config has " +
             std::to_string(beacons.count) + " beacons";
    return LBLCHECK_INVALID_INPUT;
  }
  out.count = 0;
  std::array<bool, LBLCHECK_MAX_BEACONS> replied{};
  for (int i = 0; i < beacons.count; ++i) {
    const double twtt_s = ping.twtt_s[i];
    if (std::isnan(twtt_s)) continue;  // no reply
    const double range_m = 0.5 * (twtt_s - beacons.turnaround_s[i]) * beacons.sound_speed_mps;
    // !(range > 0) also catches -inf; a range over the limit catches +inf.
    if (!(range_m > 0.0)) {
      reason = format("beacon %.0f: reply time %g s is not after the turnaround %g s", i + 1.0,
                      twtt_s, beacons.turnaround_s[i]);
      return LBLCHECK_INVALID_INPUT;
    }
    if (!(range_m <= max_range_m)) {
      reason = format("beacon %.0f: reply time %g s implies a range over max_range_m %g m", i + 1.0,
                      twtt_s, max_range_m);
      return LBLCHECK_INVALID_INPUT;
    }
    const int twin = beacons.coincides_with[i];
    if (twin >= 0 && replied[twin]) {
      reason = "beacons " + std::to_string(twin + 1) + " and " + std::to_string(i + 1) +
               " are at the same place (config error)";
      return LBLCHECK_INVALID_INPUT;
    }
    replied[i] = true;
    out.beacon[out.count] = i;
    out.beacon_end_m[out.count] = beacons.pos_end_m[i];
    out.range_m[out.count] = range_m;
    ++out.count;
  }
  out.has_depth = ping.has_depth != 0;
  out.depth_m = ping.depth_m;
  if (out.has_depth && !std::isfinite(out.depth_m)) {
    reason = format("depth %g m is not finite", out.depth_m);
    return LBLCHECK_INVALID_INPUT;
  }
  out.has_prior = ping.has_prior != 0;
  out.prior_end_m = Vec3(ping.prior_x_m, ping.prior_y_m, ping.prior_z_m);
  if (out.has_prior && !out.prior_end_m.allFinite()) {
    reason = "prior position is not finite";
    return LBLCHECK_INVALID_INPUT;
  }
  return LBLCHECK_OK;
}

RangeSet without_reply(const RangeSet& set, int k) {
  RangeSet out = set;
  out.count = 0;
  for (int i = 0; i < set.count; ++i) {
    if (i == k) continue;
    out.beacon[out.count] = set.beacon[i];
    out.beacon_end_m[out.count] = set.beacon_end_m[i];
    out.range_m[out.count] = set.range_m[i];
    ++out.count;
  }
  return out;
}

}  // namespace lblcheck::estimators
