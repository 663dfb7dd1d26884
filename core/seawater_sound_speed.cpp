#include "core/seawater_sound_speed.h"

#include <cmath>
#include <numbers>
#include <sstream>

namespace lblcheck {
namespace {

// c0 + c1 t + c2 t^2 + ..., by Horner's rule.
template <std::size_t N>
double poly(const double (&c)[N], double t) {
  double v = 0.0;
  for (std::size_t i = N; i-- > 0;) v = v * t + c[i];
  return v;
}

std::string range_text(const char* what, double value, double lo, double hi, const char* unit,
                       const char* equation) {
  std::ostringstream s;
  s << what << " " << value << " " << unit << " is outside " << lo << " .. " << hi << " " << unit
    << ", where the " << equation << " equation holds";
  return s.str();
}

}  // namespace

double unesco_sound_speed_mps(double s, double t, double p) {
  // Wong and Zhu (1995), Table I: Cw(T,P), A(T,P), B(T,P), D(T,P).
  static constexpr double c0[] = {1402.388,  5.03830,     -5.81090e-2,
                                  3.3432e-4, -1.47797e-6, 3.1419e-9};
  static constexpr double c1[] = {0.153563, 6.8999e-4, -8.1829e-6, 1.3632e-7, -6.1260e-10};
  static constexpr double c2[] = {3.1260e-5, -1.7111e-6, 2.5986e-8, -2.5353e-10, 1.0415e-12};
  static constexpr double c3[] = {-9.7729e-9, 3.8513e-10, -2.3654e-12};
  static constexpr double a0[] = {1.389, -1.262e-2, 7.166e-5, 2.008e-6, -3.21e-8};
  static constexpr double a1[] = {9.4742e-5, -1.2583e-5, -6.4928e-8, 1.0515e-8, -2.0142e-10};
  static constexpr double a2[] = {-3.9064e-7, 9.1061e-9, -1.6009e-10, 7.994e-12};
  static constexpr double a3[] = {1.100e-10, 6.651e-12, -3.391e-13};
  const double cw = poly(c0, t) + (poly(c1, t) + (poly(c2, t) + poly(c3, t) * p) * p) * p;
  const double a = poly(a0, t) + (poly(a1, t) + (poly(a2, t) + poly(a3, t) * p) * p) * p;
  const double b = -1.922e-2 - 4.42e-5 * t + (7.3637e-5 + 1.7950e-7 * t) * p;
  const double d = 1.727e-3 - 7.9836e-6 * p;
  return cw + a * s + b * s * std::sqrt(s) + d * s * s;
}

double mackenzie_sound_speed_mps(double t, double s, double d) {
  return 1448.96 + 4.591 * t - 5.304e-2 * t * t + 2.374e-4 * t * t * t + 1.340 * (s - 35.0) +
         1.630e-2 * d + 1.675e-7 * d * d - 1.025e-2 * t * (s - 35.0) - 7.139e-13 * t * d * d * d;
}

double pressure_dbar_at_depth(double depth_m, double latitude_deg) {
  const double sin_lat = std::sin(latitude_deg * std::numbers::pi / 180.0);
  const double c1 = (5.92 + 5.25 * sin_lat * sin_lat) * 1e-3;
  return ((1.0 - c1) - std::sqrt((1.0 - c1) * (1.0 - c1) - 8.84e-6 * depth_m)) / 4.42e-6;
}

std::optional<std::string> ctd_sample_problem(const CtdSample& x, SoundSpeedEquation equation,
                                              double latitude_deg) {
  if (equation == SoundSpeedEquation::kUnesco) {
    const double p_bar = pressure_dbar_at_depth(x.depth_m, latitude_deg) / 10.0;
    if (!(x.temperature_c >= 0.0 && x.temperature_c <= 40.0))
      return range_text("temperature_c", x.temperature_c, 0, 40, "degC", "UNESCO");
    if (!(x.salinity_psu >= 0.0 && x.salinity_psu <= 40.0))
      return range_text("salinity_psu", x.salinity_psu, 0, 40, "psu", "UNESCO");
    if (!(x.depth_m >= 0.0 && p_bar <= 1000.0))
      return range_text("depth_m", x.depth_m, 0, 9900, "m", "UNESCO");
    return std::nullopt;
  }
  if (!(x.temperature_c >= 2.0 && x.temperature_c <= 30.0))
    return range_text("temperature_c", x.temperature_c, 2, 30, "degC", "Mackenzie");
  if (!(x.salinity_psu >= 25.0 && x.salinity_psu <= 40.0))
    return range_text("salinity_psu", x.salinity_psu, 25, 40, "psu", "Mackenzie");
  if (!(x.depth_m >= 0.0 && x.depth_m <= 8000.0))
    return range_text("depth_m", x.depth_m, 0, 8000, "m", "Mackenzie");
  return std::nullopt;
}

SoundSpeedProfile profile_from_ctd(const std::vector<CtdSample>& cast, SoundSpeedEquation equation,
                                   double latitude_deg, double bottom_m) {
  SoundSpeedProfile profile;
  profile.depth_m.clear();
  profile.speed_mps.clear();
  for (const CtdSample& x : cast) {
    const double c =
        equation == SoundSpeedEquation::kUnesco
            ? unesco_sound_speed_mps(x.salinity_psu, x.temperature_c,
                                     pressure_dbar_at_depth(x.depth_m, latitude_deg) / 10.0)
            : mackenzie_sound_speed_mps(x.temperature_c, x.salinity_psu, x.depth_m);
    profile.depth_m.push_back(x.depth_m);
    profile.speed_mps.push_back(c);
  }
  if (profile.depth_m.empty()) return profile;
  if (profile.depth_m.front() > 0.0) {
    profile.depth_m.insert(profile.depth_m.begin(), 0.0);
    profile.speed_mps.insert(profile.speed_mps.begin(), profile.speed_mps.front());
  }
  if (profile.depth_m.back() < bottom_m) {
    profile.depth_m.push_back(bottom_m);
    profile.speed_mps.push_back(profile.speed_mps.back());
  }
  return profile;
}

}  // namespace lblcheck
