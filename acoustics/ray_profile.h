// The water column as the ray tracer sees it: the sound-speed profile cut
// into layers of constant gradient (c linear in depth), in which a ray is a
// circular arc (Snell's law) or, for a zero gradient, a straight line. Built
// once per model and validated: the tracer itself never meets bad input.
#pragma once

#include <cstddef>  // before waveguide.h, which uses size_t without it
#include <vector>

#include "core/waveguide.h"

namespace lblcheck {

struct SoundSpeedLayer {
  double z_top_m = 0.0, z_bottom_m = 0.0;
  double c_top_mps = 0.0;
  double gradient_per_s = 0.0;  // dc/dz (1/s); 0 = isovelocity layer

  double c_at(double z_m) const { return c_top_mps + gradient_per_s * (z_m - z_top_m); }
};

struct LayeredWater {
  double depth_m = 0.0;
  std::vector<SoundSpeedLayer> layers;  // top to bottom, contiguous over [0, depth_m]
  double surface_reflection = -1.0;
  double bottom_reflection = 1.0;

  // Layer holding depth z; on a layer boundary, the layer the ray heads into
  // (heading_down: the deeper one).
  int layer_at(double z_m, bool heading_down) const;
  double c_at(double z_m) const;
  bool is_isovelocity() const;
};

// Validates and converts. A one-sample profile is a constant speed. Otherwise
// depths must be finite and strictly increasing and cover [0, water depth];
// speeds finite and > 0; reflection coefficients finite in [-1, 1].
// Throws InputError("sound-speed profile" / "waveguide", field, why).
LayeredWater make_layered_water(const Waveguide& water);

}  // namespace lblcheck
