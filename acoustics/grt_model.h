// Gaussian ray tracing for one source in a range-independent waveguide,
// using its symmetry: a ray's path depends only on its declination, so one
// ray per fan row is traced (in the range-depth plane) and reused for every
// azimuth of that row and every receiver. For a receiver, the eigen-rays are
// found by interpolating the fan (where a row's unfolded depth at the
// receiver's range crosses an image of the receiver), and every fan ray
// within the circle of reach of an eigen-ray contributes an Arrival:
//   amplitude = B_i W(q_i) (dOmega_i / Omega_0) / S_i,
// q_i its angle from the eigen-ray at the source, dOmega_i the solid angle
// of its fan cell, Omega_0 = pi C / a (see docs/grt.md), delay = the time of
// its closest approach to the receiver plus the wavefront-curvature
// correction for its miss distance. Signal and trigger are the oracle's.
#pragma once

#include <vector>

#include "acoustics/grt_options.h"
#include "acoustics/ray_fan.h"
#include "acoustics/ray_trace.h"
#include "core/geometry.h"
#include "core/waveguide.h"
#include "acoustics/arrival.h"
#include "acoustics/signal.h"

namespace lblcheck {

struct EigenRay {
  double declination_rad = 0.0;  // launch declination, interpolated in the fan
  double z_image_m = 0.0;        // the receiver image it reaches (unfolded depth)
  int copy = 0;                  // that image's copy index (|copy| reflections)
  double time_s = 0.0;           // travel time, interpolated (for ordering and windows)
};

class GrtModel {
 public:
  // Traces the fan rows from `source_end_m` out to max_range_m (horizontal).
  // Throws InputError for bad options, a bad profile or a source outside the water.
  GrtModel(const Waveguide& water, const Vec3& source_end_m, double max_range_m,
           const GrtOptions& options);

  const RayFan& fan() const { return fan_; }
  const std::vector<RayPath>& row_rays() const { return rays_; }
  const GrtOptions& options() const { return options_; }
  const Vec3& source() const { return source_; }

  // Eigen-rays to the receiver up to max_bounces reflections, by time.
  // Throws InputError for a receiver outside the water, on the source, or
  // beyond max_range_m.
  std::vector<EigenRay> eigen_rays(const Vec3& receiver_end_m) const;
  // One Arrival per fan ray of every bundle (sorted by time).
  Arrivals contributions(const Vec3& receiver_end_m) const;
  // The contributions merged by coalesce_arrivals (what synthesis should use).
  Arrivals arrivals(const Vec3& receiver_end_m) const;
  // detect_trigger on this model's arrivals. Builds only the bundles of the
  // eigen-rays that can sound before the first one's ramp is over, and falls
  // back to every bundle when the trigger is not found there (same answer).
  TriggerResult trigger(const Vec3& receiver_end_m, const ToneBurst& tone, double level) const;

 private:
  struct View;
  View view(const Vec3& receiver_end_m) const;
  std::vector<EigenRay> find_eigen_rays(const View& v) const;
  void add_bundle(const View& v, const EigenRay& eigen, Arrivals& out) const;

  LayeredWater water_;
  Vec3 source_;
  double max_range_m_;
  GrtOptions options_;
  RayFan fan_;
  std::vector<RayPath> rays_;  // rays_[k]: declination of fan_.rows[k]
};

}  // namespace lblcheck
