#include "acoustics/ray_fan.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/errors.h"

namespace lblcheck {

size_t RayFan::ray_count() const {
  size_t n = 0;
  for (const auto& r : rows) n += static_cast<size_t>(r.azimuth_count);
  return n;
}

void RayFan::rows_between(double lo_rad, double hi_rad, int& first, int& last) const {
  const double half_pi = 0.5 * std::numbers::pi;
  const int n = static_cast<int>(rows.size());
  // Row k sits at -pi/2 + (k + 0.5) step.
  first = std::max(0, static_cast<int>(std::ceil((lo_rad + half_pi) / declination_step_rad - 0.5)));
  last = std::min(
      n, static_cast<int>(std::floor((hi_rad + half_pi) / declination_step_rad - 0.5)) + 1);
  if (last < first) last = first;
}

RayFan make_fan(FanKind kind, double spacing_rad) {
  const double pi = std::numbers::pi;
  // Below 1e-4 rad (0.006 deg) a fan would hold billions of rays.
  if (!std::isfinite(spacing_rad) || spacing_rad < 1e-4 || spacing_rad > 0.5 * pi)
    throw InputError("ray fan", "spacing_rad",
                     "the ray spacing must be finite and in [1e-4, pi/2] rad, got " +
                         std::to_string(spacing_rad));
  RayFan fan;
  fan.kind = kind;
  const int n_rows = std::max(2, static_cast<int>(std::lround(pi / spacing_rad)));
  fan.declination_step_rad = pi / n_rows;
  const double d = fan.declination_step_rad;
  const int n_uniform = std::max(3, static_cast<int>(std::lround(2.0 * pi / spacing_rad)));
  fan.rows.reserve(static_cast<size_t>(n_rows));
  for (int k = 0; k < n_rows; ++k) {
    FanRow row;
    row.declination_rad = -0.5 * pi + (k + 0.5) * d;
    // Solid angle of the whole ring between declinations theta -+ d/2.
    const double ring_sr = 4.0 * pi * std::cos(row.declination_rad) * std::sin(0.5 * d);
    if (kind == FanKind::kUniform) {
      row.azimuth_count = n_uniform;
    } else {
      row.azimuth_count = std::max(1, static_cast<int>(std::lround(ring_sr / (d * d))));
    }
    row.azimuth_step_rad = 2.0 * pi / row.azimuth_count;
    row.cell_solid_angle_sr = ring_sr / row.azimuth_count;
    fan.rows.push_back(row);
  }
  return fan;
}

}  // namespace lblcheck
