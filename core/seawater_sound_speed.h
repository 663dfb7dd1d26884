// The speed of sound in sea water from what a CTD cast measures
// (temperature, salinity, depth), by the two standard equations, and a
// sound-speed profile from a cast. Frame: depth positive down, metres.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/waveguide.h"

namespace lblcheck {

enum class SoundSpeedEquation {
  kUnesco,     // Chen and Millero (1977), coefficients for ITS-90 by Wong and Zhu (1995)
  kMackenzie,  // Mackenzie (1981), nine terms, depth instead of pressure
};

// Chen-Millero / UNESCO, Wong and Zhu's ITS-90 coefficients. Valid for
// 0..40 degC, 0..40 psu, 0..1000 bar (gauge pressure, 1 bar = 10 dbar).
double unesco_sound_speed_mps(double salinity_psu, double temperature_c, double pressure_bar);

// Mackenzie (1981). Valid for 2..30 degC, 25..40 psu, 0..8000 m.
double mackenzie_sound_speed_mps(double temperature_c, double salinity_psu, double depth_m);

// Sea pressure (dbar) at a depth, Saunders (1981), for a latitude.
double pressure_dbar_at_depth(double depth_m, double latitude_deg);

struct CtdSample {
  double depth_m = 0.0;
  double temperature_c = 0.0;
  double salinity_psu = 0.0;
};

// Why the sample lies outside the equation's range of validity, or nullopt.
std::optional<std::string> ctd_sample_problem(const CtdSample& sample, SoundSpeedEquation equation,
                                              double latitude_deg);

// The profile through the cast's samples (depths strictly increasing), the
// shallowest sample's speed held up to the surface and the deepest's down to
// `bottom_m` when the cast stops short of them, as casts do.
SoundSpeedProfile profile_from_ctd(const std::vector<CtdSample>& cast, SoundSpeedEquation equation,
                                   double latitude_deg, double bottom_m);

}  // namespace lblcheck
