// Shared set-ups of the GRT tests: the paper's waveguide and grid, and a
// linear-gradient waveguide with its closed-form travel time.
#pragma once

#include <cmath>
#include <vector>

#include "core/geometry.h"
#include "core/waveguide.h"

namespace lblcheck::test {

inline std::vector<Beacon> paper_beacons() {
  return {{"B1", Vec3(0, 0, 10)},
          {"B2", Vec3(100, 0, 10)},
          {"B3", Vec3(100, 100, 10)},
          {"B4", Vec3(0, 100, 10)}};
}

// The paper's 80 receivers: a cell-centred 10 x 8 grid at mid-water, column-wise.
inline std::vector<Vec3> paper_receivers() {
  std::vector<Vec3> out;
  for (int ix = 0; ix < 10; ++ix)
    for (int iy = 0; iy < 8; ++iy) out.push_back(Vec3(5.0 + 10.0 * ix, 6.25 + 12.5 * iy, 10.0));
  return out;
}

// c(z) = c0 + g z sampled at 0, D/2 and D (two collinear layers).
inline Waveguide gradient_water(double depth_m, double c0_mps, double g_per_s) {
  Waveguide w;
  w.depth_m = depth_m;
  w.sound_speed.depth_m = {0.0, 0.5 * depth_m, depth_m};
  w.sound_speed.speed_mps = {c0_mps, c0_mps + 0.5 * depth_m * g_per_s, c0_mps + depth_m * g_per_s};
  return w;
}

// Travel time between two points in an unbounded medium with c = c0 + g z,
// independent of the ray tracer: rays are circles centred on the depth where
// c = 0, and the travel time is a distance of hyperbolic geometry,
//   t = (1/|g|) acosh(1 + g^2 |x2 - x1|^2 / (2 c1 c2)).
inline double linear_gradient_time_s(double g_per_s, double c1_mps, double c2_mps,
                                     double horizontal_m, double vertical_m) {
  const double d2 = horizontal_m * horizontal_m + vertical_m * vertical_m;
  return std::acosh(1.0 + g_per_s * g_per_s * d2 / (2.0 * c1_mps * c2_mps)) / std::abs(g_per_s);
}

// Ray-tube amplitude of the direct path in c = c0 + g z (unbounded), in a
// form that uses none of the tracer's: rays are circles centred on the depth
// zeta = 0 where c = g zeta would vanish. The one through both points has its
// centre x_c = (r^2 + zeta_r^2 - zeta_s^2) / (2 r) from the source and
// radius R = |zeta_s| / cos(theta0). On it x = zeta_s tan(theta0) +- W,
// W = sqrt(R^2 - zeta^2) and |sin(theta_r)| = W / R, which makes
// |dr/dtheta0|_z |sin(theta_r)| = r / cos(theta0), so that A^2 = c_r
// cos(theta0) / (c_s r |dr/dtheta0| |sin(theta_r)|) reduces to
//   A = cos(theta0) sqrt(c_r / c_s) / r   (1 / R as g -> 0).
inline double linear_gradient_amplitude(double g_per_s, double c1_mps, double c2_mps,
                                        double horizontal_m) {
  const double zeta1 = c1_mps / g_per_s, zeta2 = c2_mps / g_per_s;
  const double r = horizontal_m;
  const double x_c = (r * r + zeta2 * zeta2 - zeta1 * zeta1) / (2.0 * r);
  const double cos0 = std::abs(zeta1) / std::hypot(x_c, zeta1);
  return cos0 * std::sqrt(c2_mps / c1_mps) / r;
}

}  // namespace lblcheck::test
