// The fan of rays a source emits over the full sphere of directions: rows of
// equal declination (cell-centred, so no ray is exactly vertical), each with
// evenly spaced azimuths. Every ray carries the solid angle of its cell, the
// quadrature weight that makes a sum over rays an integral over directions.
#pragma once

#include <cstddef>
#include <vector>

#include "acoustics/grt_options.h"

namespace lblcheck {

struct FanRow {
  double declination_rad = 0.0;  // from horizontal, positive down
  int azimuth_count = 0;
  double azimuth_step_rad = 0.0;     // 2 pi / azimuth_count; azimuth m is m * step
  double cell_solid_angle_sr = 0.0;  // of each ray of the row
};

struct RayFan {
  FanKind kind = FanKind::kUniform;
  double declination_step_rad = 0.0;
  std::vector<FanRow> rows;  // by increasing declination (up to down)

  size_t ray_count() const;
  // Rows whose declination lies within [lo, hi] (clamped index range [first, last)).
  void rows_between(double lo_rad, double hi_rad, int& first, int& last) const;
};

// Uniform: pi / d rows (rounded), 2 pi / d azimuths (rounded) in every row;
// cell solid angle 2 dphi cos(theta) sin(dtheta / 2), so a ray near the poles
// stands for far less of the sphere than one near the horizontal.
// Equal solid angle: the same rows, round(cell area of a ring / d^2) azimuths
// in each (at least one), so every cell is close to d^2 steradians.
// Throws InputError unless spacing_rad is finite and in [1e-4, pi/2].
RayFan make_fan(FanKind kind, double spacing_rad);

}  // namespace lblcheck
