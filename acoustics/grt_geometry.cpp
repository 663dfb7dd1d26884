#include "acoustics/internal/grt_geometry.h"

#include <cmath>
#include <cstdio>

#include "core/errors.h"
#include "core/number_text.h"

namespace lblcheck {
namespace {}  // namespace

double trace_range_m(double max_range_m, double depth_m, int max_bounces, double q_max_rad) {
  const double longest_m = std::hypot(max_range_m, (max_bounces + 2.0) * depth_m);
  return max_range_m + std::tan(q_max_rad) * longest_m + 1.0;
}

std::vector<ReceiverImage> receiver_images(double depth_m, double z_m, int max_bounces) {
  std::vector<ReceiverImage> out;
  out.reserve(2 * static_cast<size_t>(max_bounces) + 1);
  for (int m = -max_bounces; m <= max_bounces; ++m) {
    // Even copies hold the column upright, odd copies mirrored.
    const bool mirrored = (m & 1) != 0;
    out.push_back({m, m * depth_m + (mirrored ? depth_m - z_m : z_m)});
  }
  return out;
}

void require_in_water(const LayeredWater& water, const Vec3& p, const std::string& where,
                      const std::string& field) {
  if (!p.allFinite()) throw InputError(where, field, "position must be finite (no NaN or inf)");
  if (p.z() < 0.0 || p.z() > water.depth_m)
    throw InputError(where, field,
                     "depth z = " + format_g9(p.z()) + " m is outside the water column [0, " +
                         format_g9(water.depth_m) + "] m");
}

ReceiverView view_receiver(const LayeredWater& water, const Vec3& source_end_m,
                           const Vec3& receiver_end_m, double max_range_m, int max_bounces,
                           const std::string& where) {
  require_in_water(water, receiver_end_m, where, "receiver_end_m");
  if ((receiver_end_m - source_end_m).norm() < 1e-9)
    throw InputError(where, "receiver_end_m",
                     "source and receiver coincide: the direct path has zero length");
  ReceiverView v;
  const double dx = receiver_end_m.x() - source_end_m.x();
  const double dy = receiver_end_m.y() - source_end_m.y();
  v.range_m = std::hypot(dx, dy);
  v.azimuth_rad = v.range_m > 0.0 ? std::atan2(dy, dx) : 0.0;
  v.z_m = receiver_end_m.z();
  if (v.range_m > max_range_m)
    throw InputError(where, "receiver_end_m",
                     "receiver at " + format_g9(v.range_m) + " m range lies beyond the " +
                         format_g9(max_range_m) + " m the rays were traced to");
  v.images = receiver_images(water.depth_m, v.z_m, max_bounces);
  return v;
}

}  // namespace lblcheck
