#include "scenarios/bellhop_env.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/number_text.h"

namespace lblcheck {
namespace {

// Bellhop's boundary letters for lblcheck's two reflection coefficients.
char boundary_option(double reflection, const char* field, const std::string& scenario_source) {
  if (reflection == -1.0) return 'V';  // vacuum above / below: pressure release
  if (reflection == 1.0) return 'R';   // perfectly rigid
  throw InputError(scenario_source, field,
                   "Bellhop's export takes a pressure-release (-1) or rigid (+1) boundary, "
                   "not " +
                       format_g9(reflection) + "; a reflection-coefficient file is not written");
}

}  // namespace

BellhopEnvironment bellhop_environment(const Scenario& s, const std::string& beacon_id) {
  const auto beacon = std::find_if(s.beacons.begin(), s.beacons.end(),
                                   [&](const Beacon& b) { return b.id == beacon_id; });
  if (beacon == s.beacons.end()) {
    std::string ids;
    for (const Beacon& b : s.beacons) ids += (ids.empty() ? "" : ", ") + b.id;
    throw InputError(s.source, "--beacon",
                     "no beacon '" + beacon_id + "' in the scenario; its beacons: " + ids);
  }
  // A flat bathymetry is the flat bottom; a tilted one would need a .bty per
  // receiver bearing, which the export does not write: refusing beats a
  // flat environment that silently drops the slope.
  if (s.water.has_sloping_bottom())
    throw InputError(s.source, "water.bathymetry",
                     "export-bellhop does not write a sloping bottom (.bty) yet; the scenario's "
                     "bottom slopes " +
                         format_g9(s.water.bathymetry->plane.slope_deg()) + " deg");
  const char top = boundary_option(s.water.surface_reflection, "surface_reflection", s.source);
  const char bottom = boundary_option(s.water.bottom_reflection, "bottom_reflection", s.source);

  BellhopEnvironment env;
  for (int i = 0; i < s.grid.size(); ++i) {
    const Vec3 p = s.grid.point(i);
    const double r_m = std::hypot(p.x() - beacon->pos_end_m.x(), p.y() - beacon->pos_end_m.y());
    env.receivers.push_back({i, p.x(), p.y(), r_m / 1000.0});
    env.ranges_km.push_back(r_m / 1000.0);
  }
  std::sort(env.ranges_km.begin(), env.ranges_km.end());
  env.ranges_km.erase(std::unique(env.ranges_km.begin(), env.ranges_km.end()), env.ranges_km.end());

  const SoundSpeedProfile& ssp = s.water.sound_speed;
  std::string t;
  t += "'lblcheck " + s.name + ", source " + beacon->id + "' ! Title\n";
  t += format_g9(s.signal.frequency_hz) + " ! Frequency (Hz)\n";
  t += "1 ! NMedia\n";
  // C: C-linear sound speed between samples (as lblcheck interpolates);
  // W: attenuation in dB per wavelength (none is given).
  t += std::string("'C") + top + "W' ! Top option: SSP interpolation, surface, attenuation units\n";
  t += "0 0.0 " + format_g9(s.water.depth_m) + " ! NMesh sigma depth (m)\n";
  if (ssp.is_constant()) {
    t += "  0 " + format_g9(ssp.speed_mps[0]) + " / ! z (m) c (m/s)\n";
    t += "  " + format_g9(s.water.depth_m) + " " + format_g9(ssp.speed_mps[0]) + " /\n";
  } else {
    // Bellhop's profile ends at the bottom: samples below it are cut, and
    // the speed at the bottom closes the list.
    double last_m = -1.0;
    for (std::size_t i = 0; i < ssp.depth_m.size() && ssp.depth_m[i] <= s.water.depth_m; ++i) {
      t += "  " + format_g9(ssp.depth_m[i]) + " " + format_g9(ssp.speed_mps[i]) + " /\n";
      last_m = ssp.depth_m[i];
    }
    if (last_m < s.water.depth_m)
      t += "  " + format_g9(s.water.depth_m) + " " + format_g9(ssp.at(s.water.depth_m)) + " /\n";
  }
  t += std::string("'") + bottom + "' 0.0 ! Bottom option, sigma\n";
  t += "1 ! NSz\n  " + format_g9(beacon->pos_end_m.z()) + " / ! Sz (m)\n";
  t += "1 ! NRz\n  " + format_g9(s.grid.depth_m) + " / ! Rz (m)\n";
  t += std::to_string(env.ranges_km.size()) + " ! NRr\n ";
  for (const double r : env.ranges_km) t += " " + format_g9(r);
  t += " / ! Rr (km)\n";
  t += "'A' ! Run type: arrivals, ASCII (the .arr file)\n";
  t += "0 ! NBeams (0: Bellhop chooses)\n";
  t += "-89 89 / ! launch angles (degrees)\n";
  const double box_r_km = 1.1 * env.ranges_km.back() + 0.001;
  t += "0.0 " + format_g9(s.water.depth_m + 1.0) + " " + format_g9(box_r_km) +
       " ! step (m, 0: automatic), box depth (m), box range (km)\n";
  env.env_text = std::move(t);
  return env;
}

}  // namespace lblcheck
