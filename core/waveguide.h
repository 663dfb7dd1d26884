// Physical description of the water column and of the emitted signal, the
// part of a scenario that the acoustic models need. Kept apart from the
// scenario file format so that oracles depend on physics, not on YAML.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/bathymetry.h"

namespace lblcheck {

// Sound speed as a function of depth: one sample = constant; otherwise
// piecewise linear between samples with strictly increasing depths that cover
// [0, water depth].
struct SoundSpeedProfile {
  std::vector<double> depth_m{0.0};
  std::vector<double> speed_mps{1535.0};

  bool is_constant() const { return speed_mps.size() == 1; }
  // Speed at depth z (clamped to the end samples).
  double at(double z_m) const {
    if (is_constant() || z_m <= depth_m.front()) return speed_mps.front();
    for (size_t i = 1; i < depth_m.size(); ++i) {
      if (z_m <= depth_m[i]) {
        const double f = (z_m - depth_m[i - 1]) / (depth_m[i] - depth_m[i - 1]);
        return speed_mps[i - 1] + f * (speed_mps[i] - speed_mps[i - 1]);
      }
    }
    return speed_mps.back();
  }
};

// The waveguide: surface at z = 0, bottom at z = depth_m (flat) or, with a
// bathymetry, the plane fitted through it (depth_m then holds the deepest
// surveyed point, the depth a profile must reach).
struct Waveguide {
  double depth_m = 20.0;
  SoundSpeedProfile sound_speed;
  double surface_reflection = -1.0;  // pressure-release surface
  double bottom_reflection = 1.0;    // rigid bottom
  // Last, so that brace-initialised waveguides keep their meaning.
  std::optional<Bathymetry> bathymetry;

  // The bottom as a plane (flat at depth_m without a bathymetry).
  BottomPlane bottom_plane() const {
    return bathymetry ? bathymetry->plane : BottomPlane{depth_m, 0.0, 0.0};
  }
  // Set when the bottom is a tilted plane (a flat bathymetry is not).
  bool has_sloping_bottom() const { return bathymetry && !bathymetry->plane.is_flat(); }
};

// The emitted signal: a tone burst with Hann-ramped ends.
struct ToneBurst {
  double frequency_hz = 12000.0;
  double duration_s = 0.01;
  int ramp_cycles = 3;                // Hann ramp length at each end, in carrier cycles
  double sample_rate_hz = 192000.0;   // for sampled output and trigger search
  double source_level = 1.0;          // Q
  double receiver_sensitivity = 1.0;  // R
};

}  // namespace lblcheck
