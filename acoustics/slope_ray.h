// Rays over a sloping bottom in a horizontally stratified medium. Between
// two reflections off the tilted plane a ray stays in one vertical plane
// with one ray parameter, so each leg is traced exactly by the layered
// tracer (trace_ray, surface reflections included) in water deep enough
// never to reach its own flat bottom; the leg ends where it meets the
// tilted plane (found on the exact arcs), is reflected there in 3-D (the
// azimuth and the grazing angle change) and the next leg starts.
#pragma once

#include <vector>

#include "acoustics/ray_profile.h"
#include "acoustics/ray_trace.h"
#include "core/bathymetry.h"
#include "core/geometry.h"
#include "core/waveguide.h"

namespace lblcheck {

// One ray shot toward a receiver with a planned reflection sequence:
// surface_per_leg[k] surface reflections on leg k (0 or 1), a bottom
// reflection between consecutive legs.
struct SlopeShot {
  bool valid = false;  // it followed the plan up to the receiver's range
  // The miss at the receiver: its horizontal offset from the last leg's
  // vertical plane, and the ray's depth there (at the receiver's range in
  // that plane, unfolded) minus the receiver's image depth.
  double lateral_m = 0.0, depth_miss_m = 0.0;
  double time_s = 0.0, path_m = 0.0;
  double cos_at_receiver = 0.0;  // cos of the ray's declination at the receiver
  double c_at_receiver_mps = 0.0;
};

class SlopeRayTracer {
 public:
  // `water` with a bathymetry; max_range_m bounds each leg's horizontal run.
  // Throws InputError for a bad profile or waveguide.
  SlopeRayTracer(const Waveguide& water, const Vec3& source_end_m, double max_range_m);

  // declination: radians below the horizontal; azimuth: radians from x (east)
  // toward y (north).
  SlopeShot shoot(double declination_rad, double azimuth_rad,
                  const std::vector<int>& surface_per_leg, const Vec3& receiver_end_m) const;

  double c_at(double z_m) const { return deep_.c_at(z_m); }
  double max_speed_mps() const;
  const BottomPlane& bottom() const { return plane_; }
  const Vec3& source() const { return source_; }

 private:
  LayeredWater deep_;
  BottomPlane plane_;
  Vec3 source_;
  RayLimits limits_;
};

}  // namespace lblcheck
