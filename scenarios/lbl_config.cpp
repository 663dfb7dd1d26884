#include "scenarios/lbl_config.h"

#include <algorithm>
#include <cmath>

namespace lblcheck {

double nominal_sound_speed_mps(const Waveguide& water) {
  const SoundSpeedProfile& p = water.sound_speed;
  if (p.is_constant() || water.depth_m <= 0.0) {
    return p.speed_mps.front();
  }
  // Integral of dz / c(z) over [0, depth], exact for a piecewise-linear c(z).
  double slowness_integral_s = 0.0;
  double covered_m = 0.0;
  for (size_t i = 1; i < p.depth_m.size() && covered_m < water.depth_m; ++i) {
    const double z0 = p.depth_m[i - 1];
    const double z1 = std::min(p.depth_m[i], water.depth_m);
    if (z1 <= z0) {
      continue;
    }
    const double c0 = p.at(z0);
    const double c1 = p.at(z1);
    const double dz = z1 - z0;
    slowness_integral_s +=
        std::abs(c1 - c0) < 1e-12 * c0 ? dz / c0 : dz * std::log(c1 / c0) / (c1 - c0);
    covered_m = z1;
  }
  return slowness_integral_s > 0.0 ? covered_m / slowness_integral_s : p.speed_mps.front();
}

LblConfig make_lbl_config(const Scenario& scenario) {
  LblConfig config;
  config.beacons = scenario.beacons;
  config.sound_speed_mps = nominal_sound_speed_mps(scenario.water);
  config.turnaround_s = scenario.turnaround_s;
  config.one_way = scenario.ranging.one_way;
  return config;
}

Ping to_ping(const PingRecord& record) {
  Ping ping;
  ping.t_s = record.t_s;
  ping.twtt_s = record.twtt_s;
  ping.depth_m = record.depth_m;
  ping.prior_pos_end_m = record.prior_pos_end_m;
  if (record.velocity_end_mps) ping.motion = motion_along(*record.velocity_end_mps);
  return ping;
}

}  // namespace lblcheck
