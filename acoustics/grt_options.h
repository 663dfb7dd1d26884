// Options of the Gaussian ray tracing model, validating themselves, and the
// Gaussian weight W(q) = C exp(-a q^2) with the quantities it implies.
#pragma once

#include <string>

namespace lblcheck {

enum class FanKind {
  kUniform,          // a declination x azimuth grid, the same spacing in both
  kEqualSolidAngle,  // rings of equal declination step, azimuth count ~ cos(declination)
};
const char* to_string(FanKind kind);
// "uniform" | "equal-solid-angle"; throws InputError(where, "fan", ...) otherwise.
FanKind parse_fan_kind(const std::string& text, const std::string& where);

struct GrtOptions {
  double c_weight = 0.2841;      // C
  double a_per_rad2 = 2930.0;    // a (rad^-2)
  double ray_spacing_deg = 0.0;  // 0 = sqrt(pi C / a) (1.000 deg for the paper's C and a)
  FanKind fan = FanKind::kUniform;
  double min_weight = 6e-6;              // rays with W below this are left out (the paper's circle)
  double min_amplitude_fraction = 1e-6;  // a ray stops once |B| falls below this
  int max_bounces = 10;
  // Divide each eigen-ray's contributions by the sum of the weights
  // W(q_i) dOmega_i / Omega_0 of the fan rays in its circle of reach, so that
  // it is exactly 1 (the paper's statement). false: the raw fan quadrature,
  // whose error near the vertical docs/grt.md describes.
  bool normalize_weights = true;
  // Contributions closer in delay than this (same bounce counts) are merged
  // before synthesis; the signal changes by at most (2 pi f tol)^2 / 2 of
  // their summed amplitude (3e-5 at 12 kHz for 1e-7 s).
  double coalesce_tolerance_s = 1e-7;

  // Empty when usable, else what is wrong (naming the field).
  std::string problem() const;
  // Throws InputError(where, field, ...) when problem() is not empty.
  void require_valid(const std::string& where) const;

  // The ray spacing in radians (derived when ray_spacing_deg is 0).
  double spacing_rad() const;
  // Solid angle that one ray must stand for so that the weights of the rays
  // around an eigen-ray sum to 1: the integral of W over the sphere, pi C / a.
  double solid_angle_per_ray_sr() const;
  double weight(double q_rad) const;
  // Radius of the circle of reach: W(q_max) = min_weight.
  double q_max_rad() const;
};

// The spacing that C and a imply: sqrt(pi C / a) radians.
double implied_ray_spacing_rad(double c_weight, double a_per_rad2);

}  // namespace lblcheck
