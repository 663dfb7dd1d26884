// Ray arrivals over a sloping plane bottom in a layered profile: the
// eigen-rays of every reflection sequence the wedge's image method admits
// (acoustics/wedge_images.h), each found by Newton on the launch
// declination and azimuth of a ray traced in 3-D (acoustics/slope_ray.h)
// from the isovelocity image's launch direction, with the ray-tube
// amplitude from the Jacobian of the miss at the receiver (vertical rays,
// which do not meet the bottom, from the flat-bottom tracer). GRT's
// normalised beams sum to exactly this (one arrival per eigen-ray,
// amplitude B A at the eigen-ray's time: docs/grt.md), so this is the
// `grt` model over a tilted bottom. What is exact and what approximate:
// docs/grt.md, "A sloping bottom".
#pragma once

#include <vector>

#include "acoustics/arrival.h"
#include "acoustics/grt_model.h"
#include "acoustics/signal.h"
#include "acoustics/slope_ray.h"
#include "core/geometry.h"
#include "core/waveguide.h"

namespace lblcheck {

struct SlopeEigenRay {
  double time_s = 0.0, path_m = 0.0;
  double spreading = 0.0;   // ray-tube amplitude A
  double reflection = 1.0;  // B
  int surface_bounces = 0, bottom_bounces = 0;
  double declination_rad = 0.0, azimuth_rad = 0.0;
};

class SlopeGrtModel {
 public:
  // `water` with a sloping bathymetry. Throws InputError for a bad profile,
  // waveguide or max_bounces, or a source outside the water.
  SlopeGrtModel(const Waveguide& water, const Vec3& source_end_m, double max_range_m,
                int max_bounces);

  // Every eigen-ray found, by time. Throws InputError for a receiver
  // outside the water or on the source.
  std::vector<SlopeEigenRay> eigen_rays(const Vec3& receiver_end_m) const;
  Arrivals arrivals(const Vec3& receiver_end_m) const;
  // detect_trigger on the arrivals, refining only the sequences that can
  // sound before the first eigen-ray's ramp is over (their straight image
  // path at the fastest speed is a lower bound on their time), then, while
  // the level is not reached, one window of sequences more at a time: the
  // same answer, bit for bit.
  TriggerResult trigger(const Vec3& receiver_end_m, const ToneBurst& tone, double level) const;

 private:
  struct Candidate {
    std::vector<int> surface_per_leg;
    Vec3 first_point_end_m;
    double earliest_s = 0.0;
    int surface_bounces = 0, bottom_bounces = 0;
  };
  std::vector<Candidate> candidates(const Vec3& receiver_end_m) const;
  bool refine(const Candidate& c, const Vec3& receiver_end_m, SlopeEigenRay& out) const;
  Arrival arrival(const SlopeEigenRay& e) const;

  Waveguide water_;
  SlopeRayTracer tracer_;
  // For a receiver straight above or below the source, whose direct and
  // surface-reflected rays are vertical (no azimuth to solve for) and never
  // meet the bottom: the flat tracer over the bottom's depth at the source.
  GrtModel vertical_;
  int max_bounces_;
  double c_max_mps_;
};

}  // namespace lblcheck
