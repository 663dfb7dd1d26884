#include "acoustics/ray_segment.h"

#include <cmath>

namespace lblcheck {
namespace {

// 1 / (logarithmic mean of c0 and c1): the mean slowness of a straight path
// along which c varies linearly.
double mean_slowness(double c0, double c1) {
  const double x = (c1 - c0) / c0;
  if (std::abs(x) < 1e-6) return (1.0 - 0.5 * x + x * x / 3.0) / c0;
  return std::log1p(x) / (c1 - c0);
}

// Arc length from the chord: sigma = chord * (dtheta/2) / sin(dtheta/2).
double arc_from_chord(double chord_m, double d_theta_rad) {
  const double h = 0.5 * std::abs(d_theta_rad);
  if (h < 1e-4) return chord_m * (1.0 + h * h / 6.0);
  return chord_m * h / std::sin(h);
}

}  // namespace

double segment_time_s(const SegmentStart& a, double sin1, double cos1, double c1_mps,
                      double sigma_m, double d_theta_rad) {
  if (std::abs(d_theta_rad) < 1e-6) return sigma_m * mean_slowness(a.c_mps, c1_mps);
  // atanh(s0) - atanh(s1) = atanh((s0 - s1) / (1 - s0 s1)), the denominator
  // written without cancellation for steep rays.
  const double ds = a.sin_t - sin1;
  const double denom = 0.5 * (a.cos_t * a.cos_t + cos1 * cos1 + ds * ds);
  return std::atanh(ds / denom) / a.g_per_s;
}

SegmentDisplacement displacement_at_arclength(const SegmentStart& a, double sigma_m) {
  SegmentDisplacement d;
  if (a.kappa_per_m == 0.0) {
    d.d_rho_m = sigma_m * a.cos_t;
    d.d_z_m = sigma_m * a.sin_t;
  } else {
    const double half = 0.5 * a.kappa_per_m * sigma_m;
    const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
    const double mid = a.theta_rad + half;
    d.d_rho_m = sigma_m * sinc * std::cos(mid);
    d.d_z_m = sigma_m * sinc * std::sin(mid);
  }
  return d;
}

SegmentPoint point_at_arclength(const SegmentStart& a, double sigma_m) {
  SegmentPoint p;
  p.sigma_m = sigma_m;
  const SegmentDisplacement d = displacement_at_arclength(a, sigma_m);
  p.d_rho_m = d.d_rho_m;
  p.d_z_m = d.d_z_m;
  if (a.kappa_per_m == 0.0) {
    p.theta_rad = a.theta_rad;
    p.sin_t = a.sin_t;
    p.cos_t = a.cos_t;
  } else {
    p.theta_rad = a.theta_rad + 2.0 * (0.5 * a.kappa_per_m * sigma_m);
    p.sin_t = std::sin(p.theta_rad);
    p.cos_t = std::cos(p.theta_rad);
  }
  p.c_mps = a.c_mps + a.g_per_s * p.d_z_m;
  p.dt_s = segment_time_s(a, p.sin_t, p.cos_t, p.c_mps, sigma_m, p.theta_rad - a.theta_rad);
  return p;
}

double cos_after_range(const SegmentStart& a, double d_rho_m) {
  if (a.kappa_per_m == 0.0) return a.cos_t;
  const double k = a.kappa_per_m * d_rho_m;
  return std::sqrt(std::fmax(0.0, a.cos_t * a.cos_t - k * (2.0 * a.sin_t + k)));
}

SegmentPoint point_at_range(const SegmentStart& a, double d_rho_m) {
  SegmentPoint p;
  p.d_rho_m = d_rho_m;
  p.sin_t = std::fmax(-1.0, std::fmin(1.0, a.sin_t + a.kappa_per_m * d_rho_m));
  p.cos_t = cos_after_range(a, d_rho_m);
  p.theta_rad = a.kappa_per_m == 0.0 ? a.theta_rad : std::atan2(p.sin_t, p.cos_t);
  // dz = drho * tan(mean angle): tan((t0 + t1)/2) = (s0 + s1) / (c0 + c1).
  p.d_z_m = d_rho_m * (a.sin_t + p.sin_t) / (a.cos_t + p.cos_t);
  p.c_mps = a.c_mps + a.g_per_s * p.d_z_m;
  const double d_theta = p.theta_rad - a.theta_rad;
  p.sigma_m = arc_from_chord(std::hypot(d_rho_m, p.d_z_m), d_theta);
  p.dt_s = segment_time_s(a, p.sin_t, p.cos_t, p.c_mps, p.sigma_m, d_theta);
  return p;
}

SegmentPoint point_at_boundary(const SegmentStart& a, double d_z_m, double sin1, double cos1) {
  SegmentPoint p;
  p.d_z_m = d_z_m;
  p.sin_t = sin1;
  p.cos_t = cos1;
  p.theta_rad = a.kappa_per_m == 0.0 ? a.theta_rad : std::atan2(sin1, cos1);
  const bool same_side = (a.sin_t > 0.0 && sin1 > 0.0) || (a.sin_t < 0.0 && sin1 < 0.0);
  if (same_side || a.kappa_per_m == 0.0) {
    p.d_rho_m = d_z_m * (a.cos_t + cos1) / (a.sin_t + sin1);
  } else {
    // The ray turned inside the layer: range from the change of sin(theta).
    p.d_rho_m = (sin1 - a.sin_t) / a.kappa_per_m;
  }
  p.c_mps = a.c_mps + a.g_per_s * d_z_m;
  const double d_theta = p.theta_rad - a.theta_rad;
  p.sigma_m = arc_from_chord(std::hypot(p.d_rho_m, d_z_m), d_theta);
  p.dt_s = segment_time_s(a, sin1, cos1, p.c_mps, p.sigma_m, d_theta);
  return p;
}

}  // namespace lblcheck
