#include "acoustics/ray_profile.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/errors.h"
#include "core/number_text.h"

namespace lblcheck {
namespace {

constexpr const char* kProfile = "sound-speed profile";

void check_waveguide(const Waveguide& water) {
  if (!std::isfinite(water.depth_m) || water.depth_m <= 0.0)
    throw InputError("waveguide", "depth_m",
                     "water depth must be finite and > 0, got " + format_g9(water.depth_m));
  const auto check_r = [](double r, const char* field) {
    if (!std::isfinite(r) || std::abs(r) > 1.0)
      throw InputError("waveguide", field,
                       "reflection coefficient must be finite and in [-1, 1], got " + format_g9(r));
  };
  check_r(water.surface_reflection, "surface_reflection");
  check_r(water.bottom_reflection, "bottom_reflection");
  // A flat-bottom tracer's rays stay in one vertical plane, which a tilted
  // bottom would turn them out of: tracing them off a flat bottom instead
  // would give plausible, wrong reply times (SlopeGrtModel reflects them in
  // 3-D). A flat bathymetry is depth_m.
  if (water.has_sloping_bottom())
    throw InputError("waveguide", "water.bathymetry",
                     "this ray tracer reflects off a flat bottom only; a sloping bottom needs "
                     "SlopeGrtModel (acoustics/slope_grt.h)");
}

void check_samples(const SoundSpeedProfile& p, double depth_m) {
  if (p.speed_mps.empty()) throw InputError(kProfile, "speed_mps", "the profile is empty");
  if (p.depth_m.size() != p.speed_mps.size())
    throw InputError(kProfile, "depth_m",
                     "needs one depth per speed sample (" + std::to_string(p.depth_m.size()) +
                         " depths, " + std::to_string(p.speed_mps.size()) + " speeds)");
  for (size_t i = 0; i < p.speed_mps.size(); ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(p.speed_mps[i]) || p.speed_mps[i] <= 0.0)
      throw InputError(kProfile, "speed_mps" + at,
                       "sound speed must be finite and > 0, got " + format_g9(p.speed_mps[i]));
    if (!std::isfinite(p.depth_m[i]))
      throw InputError(kProfile, "depth_m" + at, "depth must be finite");
    if (i > 0 && !(p.depth_m[i] > p.depth_m[i - 1]))
      throw InputError(kProfile, "depth_m" + at,
                       "depths must be strictly increasing (" + format_g9(p.depth_m[i - 1]) +
                           " then " + format_g9(p.depth_m[i]) + ")");
  }
  if (p.is_constant()) return;
  if (p.depth_m.front() > 0.0 || p.depth_m.back() < depth_m)
    throw InputError(kProfile, "depth_m",
                     "the profile covers [" + format_g9(p.depth_m.front()) + ", " +
                         format_g9(p.depth_m.back()) + "] m but must cover the water column [0, " +
                         format_g9(depth_m) + "] m");
}

}  // namespace

int LayeredWater::layer_at(double z_m, bool heading_down) const {
  const int n = static_cast<int>(layers.size());
  for (int i = 0; i < n; ++i) {
    const SoundSpeedLayer& l = layers[static_cast<size_t>(i)];
    if (z_m < l.z_bottom_m || (z_m == l.z_bottom_m && !heading_down)) return i;
  }
  return n - 1;
}

double LayeredWater::c_at(double z_m) const {
  return layers[static_cast<size_t>(layer_at(z_m, true))].c_at(z_m);
}

bool LayeredWater::is_isovelocity() const {
  for (const auto& l : layers)
    if (l.gradient_per_s != 0.0 || l.c_top_mps != layers.front().c_top_mps) return false;
  return true;
}

LayeredWater make_layered_water(const Waveguide& water) {
  check_waveguide(water);
  const SoundSpeedProfile& p = water.sound_speed;
  check_samples(p, water.depth_m);
  LayeredWater out;
  out.depth_m = water.depth_m;
  out.surface_reflection = water.surface_reflection;
  out.bottom_reflection = water.bottom_reflection;
  if (p.is_constant()) {
    out.layers.push_back({0.0, water.depth_m, p.speed_mps.front(), 0.0});
    return out;
  }
  // Each pair of samples is one linear piece; clip it to the water column.
  for (size_t i = 1; i < p.depth_m.size(); ++i) {
    const double z0 = p.depth_m[i - 1], z1 = p.depth_m[i];
    const double top = std::max(z0, 0.0), bottom = std::min(z1, water.depth_m);
    if (!(bottom > top)) continue;
    const double g = (p.speed_mps[i] - p.speed_mps[i - 1]) / (z1 - z0);
    out.layers.push_back({top, bottom, p.speed_mps[i - 1] + g * (top - z0), g});
  }
  return out;
}

}  // namespace lblcheck
