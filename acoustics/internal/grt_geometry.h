// Source-receiver geometry shared by both GRT paths: the receiver seen from
// the source (horizontal range, azimuth, depth) and its images in the
// unfolded depth, one per number of reflections up to max_bounces.
#pragma once

#include <string>
#include <vector>

#include "acoustics/ray_profile.h"
#include "core/geometry.h"

namespace lblcheck {

struct ReceiverImage {
  int copy = 0;          // the water-column copy it lies in: |copy| reflections, sign = family
  double z_unf_m = 0.0;  // unfolded depth: copy * D + (z or D - z)
};

struct ReceiverView {
  double range_m = 0.0;  // horizontal
  double azimuth_rad = 0.0;
  double z_m = 0.0;
  std::vector<ReceiverImage> images;  // by increasing unfolded depth
};

// How far (horizontally) the fan must be traced for receivers up to
// max_range_m: a ray of a bundle reaches its closest approach up to its miss,
// q_max times the eigen-ray's length, beyond the receiver's range (steep
// many-bounce eigen-rays have long paths at short range).
double trace_range_m(double max_range_m, double depth_m, int max_bounces, double q_max_rad);

// Images with copy in [-max_bounces, max_bounces].
std::vector<ReceiverImage> receiver_images(double depth_m, double z_m, int max_bounces);

// Throws InputError(where, field, ...) for a non-finite point or one outside [0, depth].
void require_in_water(const LayeredWater& water, const Vec3& p, const std::string& where,
                      const std::string& field);

// Validates the receiver (in the water, not on the source, within
// max_range_m horizontally) and describes it.
ReceiverView view_receiver(const LayeredWater& water, const Vec3& source_end_m,
                           const Vec3& receiver_end_m, double max_range_m, int max_bounces,
                           const std::string& where);

}  // namespace lblcheck
