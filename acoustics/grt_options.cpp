#include "acoustics/grt_options.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/errors.h"
#include "core/number_text.h"

namespace lblcheck {
namespace {

// Below this the fans reach tens of millions of rays; above it the Gaussian
// (1/e half-width 1/sqrt(a)) is no longer resolved by the fan.
constexpr double kMinSpacingDeg = 0.05;
constexpr double kMaxSpacingDeg = 10.0;
constexpr int kMaxBounces = 1000;

}  // namespace

const char* to_string(FanKind kind) {
  return kind == FanKind::kUniform ? "uniform" : "equal-solid-angle";
}

FanKind parse_fan_kind(const std::string& text, const std::string& where) {
  if (text == "uniform") return FanKind::kUniform;
  if (text == "equal-solid-angle") return FanKind::kEqualSolidAngle;
  throw InputError(where, "fan",
                   "unknown fan '" + text + "' (expected uniform or equal-solid-angle)");
}

double implied_ray_spacing_rad(double c_weight, double a_per_rad2) {
  return std::sqrt(std::numbers::pi * c_weight / a_per_rad2);
}

std::string GrtOptions::problem() const {
  if (!std::isfinite(c_weight) || c_weight <= 0.0)
    return "c: the weight constant C must be finite and > 0, got " + format_g9(c_weight);
  if (!std::isfinite(a_per_rad2) || a_per_rad2 <= 0.0)
    return "a: the weight exponent a must be finite and > 0 (rad^-2), got " + format_g9(a_per_rad2);
  if (!std::isfinite(ray_spacing_deg) || ray_spacing_deg < 0.0)
    return "ray_spacing_deg: must be 0 (derived from C and a) or a spacing in degrees, got " +
           format_g9(ray_spacing_deg);
  const double spacing_deg = spacing_rad() * 180.0 / std::numbers::pi;
  if (spacing_deg < kMinSpacingDeg || spacing_deg > kMaxSpacingDeg)
    return "ray_spacing_deg: the ray spacing must lie in [" + format_g9(kMinSpacingDeg) + ", " +
           format_g9(kMaxSpacingDeg) + "] degrees, got " + format_g9(spacing_deg) +
           (ray_spacing_deg == 0.0 ? " (derived from C and a)" : "");
  if (!std::isfinite(min_weight) || min_weight <= 0.0 || min_weight >= c_weight)
    return "min_weight: must be finite, > 0 and below C, got " + format_g9(min_weight);
  if (!std::isfinite(min_amplitude_fraction) || min_amplitude_fraction < 0.0 ||
      min_amplitude_fraction >= 1.0)
    return "min_amplitude_fraction: must be finite and in [0, 1), got " +
           format_g9(min_amplitude_fraction);
  if (max_bounces < 0 || max_bounces > kMaxBounces)
    return "max_bounces: must be in [0, " + std::to_string(kMaxBounces) + "], got " +
           std::to_string(max_bounces);
  if (!std::isfinite(coalesce_tolerance_s) || coalesce_tolerance_s < 0.0 ||
      coalesce_tolerance_s > 1e-5)
    return "coalesce_tolerance_s: must be finite and in [0, 1e-5] s, got " +
           format_g9(coalesce_tolerance_s);
  return {};
}

void GrtOptions::require_valid(const std::string& where) const {
  const std::string p = problem();
  if (p.empty()) return;
  const size_t colon = p.find(':');
  throw InputError(where, p.substr(0, colon), p.substr(colon + 2));
}

double GrtOptions::spacing_rad() const {
  if (ray_spacing_deg > 0.0) return ray_spacing_deg * std::numbers::pi / 180.0;
  return implied_ray_spacing_rad(c_weight, a_per_rad2);
}

double GrtOptions::solid_angle_per_ray_sr() const {
  return std::numbers::pi * c_weight / a_per_rad2;
}

double GrtOptions::weight(double q_rad) const {
  return c_weight * std::exp(-a_per_rad2 * q_rad * q_rad);
}

double GrtOptions::q_max_rad() const {
  return std::sqrt(std::log(c_weight / min_weight) / a_per_rad2);
}

}  // namespace lblcheck
