#include "acoustics/internal/ray_tube.h"
#include "core/nan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lblcheck {
namespace {

struct AtRange {
  double dz_dtheta0 = kNaN;  // unfolded, at fixed range
  double cos_t = 0.0;        // direction there
};

// d(range)/dp of one segment between fixed depths (p the ray parameter),
// times sin(theta) at its start. From delta rho = (s_a - s_b) / (p g) and
// s^2 = 1 - p^2 c^2: D = (1 / (p^2 g)) (1/s_b - 1/s_a); without turning,
// s_a - s_b = p^2 g dz (c_a + c_b) / (s_a + s_b) removes the 1/g, so the
// same form holds for straight segments (g = 0).
double range_derivative_times_sin_start(double s_a, double s_b, double c_a, double c_b, double g,
                                        double p, double dz) {
  const bool turning = (s_a > 0.0 && s_b < 0.0) || (s_a < 0.0 && s_b > 0.0);
  if (turning) return (s_a / s_b - 1.0) / (p * p * g);
  return dz * (c_a + c_b) / ((s_a + s_b) * s_b);
}

// Integral over [0, L] of (sigma0 + sigma1 x) / (1 - S(x)^2)^(3/2) with
// S = s_a + kappa x: d(depth change)/d theta0 of the last, partial segment
// at fixed range (d tan(theta) / dS = 1 / cos^3(theta)).
double partial_depth_derivative(double s_a, double cos_a, double s_b, double cos_b, double kappa,
                                double sigma0, double sigma1, double length_m) {
  if (std::abs(kappa * length_m) > 1e-6) {
    // Closed form: the integrals of (1 - S^2)^(-3/2) and S (1 - S^2)^(-3/2)
    // are tan(theta) and 1 / cos(theta).
    const double tan_diff = s_b / cos_b - s_a / cos_a;
    const double sec_diff = 1.0 / cos_b - 1.0 / cos_a;
    return ((sigma0 - sigma1 * s_a / kappa) * tan_diff + sigma1 / kappa * sec_diff) / kappa;
  }
  // Nearly straight: 8-point Gauss-Legendre (exact for a straight segment).
  static constexpr std::array<double, 4> kX = {0.1834346424956498, 0.5255324099163290,
                                               0.7966664774136267, 0.9602898564975363};
  static constexpr std::array<double, 4> kW = {0.3626837833783620, 0.3137066458778873,
                                               0.2223810344533745, 0.1012285362903763};
  double sum = 0.0;
  for (size_t i = 0; i < kX.size(); ++i) {
    for (const double sign : {-1.0, 1.0}) {
      const double x = 0.5 * length_m * (1.0 + sign * kX[i]);
      // cos^2 without the cancellation of 1 - S^2 for a steep ray.
      const double c2 = cos_a * cos_a - kappa * x * (2.0 * s_a + kappa * x);
      sum += kW[i] * (sigma0 + sigma1 * x) / (c2 * std::sqrt(c2));
    }
  }
  return 0.5 * length_m * sum;
}

AtRange at_range(const RayPath& ray, double rho_m) {
  AtRange out;
  const auto& n = ray.nodes;
  if (n.size() < 2 || !(rho_m >= 0.0) || rho_m > n.back().rho_m) return out;
  const size_t lo = segment_at_range(ray, rho_m);
  const RayNode& a = n[lo];
  if (a.seg.cos_t <= 0.0) return out;
  const double sin0 = std::sin(ray.declination_rad), cos0 = std::cos(ray.declination_rad);
  const double c_s = n.front().seg.c_mps, p = ray.p_s_per_m;
  const double dp_dtheta0 = -sin0 / c_s;
  // The launch direction itself (flipped when the source sits on a
  // boundary and reflects at once).
  const auto from_source = [&](const RayNode& u) { return &u == &n.front(); };
  double drho = 0.0;  // d(range of node lo) / d theta0: its depth is fixed
  for (size_t i = 0; i < lo; ++i) {
    const RayNode& u = n[i];
    const RayNode& w = n[i + 1];
    // Direction on arrival at w: a reflecting node stores the reflected one.
    const double s_b = w.bounces() > u.bounces() ? -w.seg.sin_t : w.seg.sin_t;
    const double d_sa = range_derivative_times_sin_start(u.seg.sin_t, s_b, u.seg.c_mps, w.seg.c_mps,
                                                         u.seg.g_per_s, p, w.z_m - u.z_m);
    // At the source s_a = +-sin(theta0) cancels dp/dtheta0's sin(theta0),
    // which keeps a ray launched level finite.
    drho += from_source(u) ? -d_sa * u.unf_sign / c_s : d_sa / u.seg.sin_t * dp_dtheta0;
  }
  const double length_m = rho_m - a.rho_m;
  const SegmentPoint b = point_at_range(a.seg, length_m);
  const double sigma0 = from_source(a) ? cos0 * a.unf_sign
                                       : p * a.seg.c_mps * a.seg.c_mps * sin0 / (a.seg.sin_t * c_s);
  const double sigma1 = a.seg.g_per_s * sin0 / c_s;
  const double j = partial_depth_derivative(a.seg.sin_t, a.seg.cos_t, b.sin_t, b.cos_t,
                                            a.seg.kappa_per_m, sigma0, sigma1, length_m);
  out.dz_dtheta0 = a.unf_sign * (j - b.sin_t / b.cos_t * drho);
  out.cos_t = b.cos_t;
  return out;
}

// Integral of c over physical depth from 0 to z.
double c_integral_from_surface(const LayeredWater& water, double z_m) {
  double sum = 0.0;
  for (const SoundSpeedLayer& l : water.layers) {
    if (z_m <= l.z_top_m) break;
    const double bottom = std::min(z_m, l.z_bottom_m);
    sum += (bottom - l.z_top_m) * 0.5 * (l.c_top_mps + l.c_at(bottom));
  }
  return sum;
}

double fold(double depth_m, double z_unf_m, int& copy) {
  copy = static_cast<int>(std::floor(z_unf_m / depth_m));
  const double in = z_unf_m - copy * depth_m;
  return (copy & 1) != 0 ? depth_m - in : in;
}

}  // namespace

double unfolded_depth_derivative(const RayPath& ray, double rho_m) {
  return at_range(ray, rho_m).dz_dtheta0;
}

double ray_tube_margin_m(double rho_m) {
  return 1e-4 * rho_m + 1e-9;
}

RayTube ray_tube_at_range(const RayPath& ray, double rho_m) {
  RayTube out;
  const AtRange here = at_range(ray, rho_m);
  const RayAtRange where = ray_at_range(ray, rho_m);
  if (!std::isfinite(here.dz_dtheta0) || here.dz_dtheta0 == 0.0 || rho_m <= 0.0 || !where.reached ||
      where.extrapolated)
    return out;
  out.valid = true;
  out.amplitude = 1.0 / std::sqrt(rho_m * std::abs(here.dz_dtheta0));
  out.s_m = where.s_m;
  // The tube's width per radian, q = |dZ/dtheta0|_r cos(theta); the in-plane
  // curvature of the wavefront is d ln q / ds = (dq/drho) cos(theta) / q.
  const double h = ray_tube_margin_m(rho_m);
  const auto width = [&](double rho) {
    const AtRange a = at_range(ray, rho);
    return std::abs(a.dz_dtheta0) * a.cos_t;
  };
  const double q = std::abs(here.dz_dtheta0) * here.cos_t;
  const double q_after = width(rho_m + h);
  const double q_before = width(rho_m - h);
  const double dq_drho =
      std::isfinite(q_after) ? (q_after - q_before) / (2.0 * h) : (q - q_before) / h;
  if (std::isfinite(dq_drho) && q > 0.0) out.mu_in_plane = dq_drho * here.cos_t / q * out.s_m;
  out.mu_across = here.cos_t * out.s_m / rho_m;
  return out;
}

double vertical_ray_amplitude(const LayeredWater& water, double source_z_m, double z_unf_m) {
  const double depth = water.depth_m;
  double integral = 0.0;
  const double lo = std::min(source_z_m, z_unf_m), hi = std::max(source_z_m, z_unf_m);
  // Copy by copy: within one the unfolded depth maps linearly onto the column.
  double from = lo;
  while (from < hi) {
    int copy = 0;
    fold(depth, from, copy);
    const double to = std::min(hi, (copy + 1) * depth);
    int unused = 0;
    const double z_from = fold(depth, from, unused);
    const double z_to = (copy & 1) != 0 ? depth - (to - copy * depth) : to - copy * depth;
    integral +=
        std::abs(c_integral_from_surface(water, z_to) - c_integral_from_surface(water, z_from));
    from = to;
  }
  int copy = 0;
  const double z_r = fold(depth, z_unf_m, copy);
  return std::sqrt(water.c_at(source_z_m) * water.c_at(z_r)) / integral;
}

double wavefront_delay_s(double s_m, double c_mps, double mu_in_plane, double d_plane_m,
                         double mu_across, double d_across_m, double& path_m) {
  path_m = s_m;
  if (!(s_m > 0.0)) return 0.0;
  const double x =
      (mu_in_plane * d_plane_m * d_plane_m + mu_across * d_across_m * d_across_m) / s_m;
  const double ratio = x / s_m;
  if (ratio <= -1.0) return x / (2.0 * c_mps);
  const double root = std::sqrt(1.0 + ratio);
  path_m = s_m * root;
  return x / (c_mps * (1.0 + root));
}

}  // namespace lblcheck
