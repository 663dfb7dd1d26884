#include "scenarios/bellhop_env.h"

#include <algorithm>
#include <string>

#include "core/errors.h"
#include "core/number_text.h"
#include "scenarios/internal/bellhop3d_env.h"
#include "scenarios/internal/bellhop_env_text.h"

namespace lblcheck {
namespace {

const Beacon& source_beacon(const Scenario& s, const std::string& beacon_id) {
  const auto beacon = std::find_if(s.beacons.begin(), s.beacons.end(),
                                   [&](const Beacon& b) { return b.id == beacon_id; });
  if (beacon == s.beacons.end()) {
    std::string ids;
    for (const Beacon& b : s.beacons) ids += (ids.empty() ? "" : ", ") + b.id;
    throw InputError(s.source, "--beacon",
                     "no beacon '" + beacon_id + "' in the scenario; its beacons: " + ids);
  }
  return *beacon;
}

// BELLHOP (2-D): the water is the same on every bearing, so a receiver is
// its horizontal range alone.
BellhopEnvironment range_symmetric_environment(const Scenario& s, const Beacon& beacon) {
  BellhopEnvironment env;
  env.receivers = bellhop_text::grid_receivers(s, beacon);
  for (const BellhopReceiver& r : env.receivers) env.ranges_km.push_back(r.range_km);
  std::sort(env.ranges_km.begin(), env.ranges_km.end());
  env.ranges_km.erase(std::unique(env.ranges_km.begin(), env.ranges_km.end()), env.ranges_km.end());

  std::string t = bellhop_text::header(s, beacon, "");
  t += bellhop_text::sound_speed(s.water.sound_speed, s.water.depth_m);
  t += std::string("'") + bellhop_text::bottom_option(s) + "' 0.0 ! Bottom option, sigma\n";
  t += "1 ! NSz\n  " + format_g9(beacon.pos_end_m.z()) + " / ! Sz (m)\n";
  t += "1 ! NRz\n  " + format_g9(s.grid.depth_m) + " / ! Rz (m)\n";
  t += bellhop_text::counted_list(env.ranges_km, "Rr", "km");
  t += "'A' ! Run type: arrivals, ASCII (the .arr file)\n";
  t += bellhop_text::elevation_fan();
  const double box_r_km = 1.1 * env.ranges_km.back() + 0.001;
  t += "0.0 " + format_g9(s.water.depth_m + 1.0) + " " + format_g9(box_r_km) +
       " ! step (m, 0: automatic), box depth (m), box range (km)\n";
  env.env_text = std::move(t);
  return env;
}

}  // namespace

BellhopEnvironment bellhop_environment(const Scenario& s, const std::string& beacon_id) {
  const Beacon& beacon = source_beacon(s, beacon_id);
  if (s.water.has_sloping_bottom()) return bellhop3d_environment(s, beacon);
  return range_symmetric_environment(s, beacon);
}

}  // namespace lblcheck
