#include "scenarios/internal/bellhop_env_text.h"

#include <cmath>
#include <cstddef>
#include <numbers>

#include "core/errors.h"
#include "core/number_text.h"

namespace lblcheck::bellhop_text {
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

std::string header(const Scenario& s, const Beacon& source, const char* model) {
  const char top = boundary_option(s.water.surface_reflection, "surface_reflection", s.source);
  std::string t = "'lblcheck " + s.name + ", source " + source.id + model + "' ! Title\n";
  t += format_g9(s.signal.frequency_hz) + " ! Frequency (Hz)\n";
  t += "1 ! NMedia\n";
  // C: C-linear sound speed between samples (as lblcheck interpolates);
  // W: attenuation in dB per wavelength (none is given).
  t += std::string("'C") + top + "W' ! Top option: SSP interpolation, surface, attenuation units\n";
  return t;
}

std::string sound_speed(const SoundSpeedProfile& ssp, double depth_m) {
  std::string t = "0 0.0 " + format_g9(depth_m) + " ! NMesh sigma depth (m)\n";
  if (ssp.is_constant()) {
    t += "  0 " + format_g9(ssp.speed_mps[0]) + " / ! z (m) c (m/s)\n";
    t += "  " + format_g9(depth_m) + " " + format_g9(ssp.speed_mps[0]) + " /\n";
    return t;
  }
  // Bellhop's profile ends at the bottom: samples below it are cut, and the
  // speed there closes the list (held constant below the last sample, as
  // lblcheck's profile is).
  double last_m = -1.0;
  for (std::size_t i = 0; i < ssp.depth_m.size() && ssp.depth_m[i] <= depth_m; ++i) {
    t += "  " + format_g9(ssp.depth_m[i]) + " " + format_g9(ssp.speed_mps[i]) + " /\n";
    last_m = ssp.depth_m[i];
  }
  if (last_m < depth_m) t += "  " + format_g9(depth_m) + " " + format_g9(ssp.at(depth_m)) + " /\n";
  return t;
}

char bottom_option(const Scenario& s) {
  return boundary_option(s.water.bottom_reflection, "bottom_reflection", s.source);
}

std::string elevation_fan() {
  return "0 ! NBeams (0: Bellhop chooses)\n-89 89 / ! launch angles (degrees)\n";
}

std::string counted_list(const std::vector<double>& values, const char* name, const char* unit) {
  std::string t = std::to_string(values.size()) + " ! N" + name + "\n ";
  for (const double v : values) t += " " + format_g9(v);
  return t + " / ! " + name + " (" + unit + ")\n";
}

std::vector<BellhopReceiver> grid_receivers(const Scenario& s, const Beacon& source) {
  std::vector<BellhopReceiver> receivers;
  receivers.reserve(s.grid.size());
  for (int i = 0; i < s.grid.size(); ++i) {
    const Vec3 p = s.grid.point(i);
    const double dx = p.x() - source.pos_end_m.x(), dy = p.y() - source.pos_end_m.y();
    const double r_m = std::hypot(dx, dy);
    BellhopReceiver r;
    r.index = i;
    r.x_m = p.x();
    r.y_m = p.y();
    r.range_km = r_m / 1000.0;
    if (r_m > 0.0) {
      const double deg = std::atan2(dy, dx) * 180.0 / std::numbers::pi;
      r.bearing_deg = deg < 0.0 ? deg + 360.0 : deg;
    }
    receivers.push_back(r);
  }
  return receivers;
}

}  // namespace lblcheck::bellhop_text
