// Gaussian ray tracing for one source in a range-independent waveguide,
// using its symmetry: a ray's path depends only on its declination, so one
// ray per fan row is traced (in the range-depth plane) and reused for every
// azimuth of that row and every receiver. For a receiver, the eigen-rays are
// found by interpolating the fan (where a row's unfolded depth at the
// receiver's range crosses an image of the receiver), and every fan ray
// within the circle of reach of an eigen-ray contributes an Arrival:
//   amplitude = B_i W(q_i) (dOmega_i / Omega_0) A,   delay = T,
// q_i its angle from the eigen-ray at the source, dOmega_i the solid angle
// of its fan cell, Omega_0 = pi C / a (see docs/grt.md), A and T the
// eigen-ray's ray-tube amplitude and travel time (1 / R and R / c in
// isovelocity water, where every ray's closest approach plus its spherical
// wavefront-curvature correction gives the same time). Each
// eigen-ray is refined on the traced ray (Newton on the launch angle) and
// dropped when no ray of its branch reaches the receiver (a shadow zone, or
// a fan interval spanning a turning and a reflecting ray). Signal and
// trigger are the oracle's.
#pragma once

#include <deque>
#include <vector>

#include "acoustics/arrival.h"
#include "acoustics/grt_options.h"
#include "acoustics/ray_fan.h"
#include "acoustics/ray_trace.h"
#include "acoustics/signal.h"
#include "core/geometry.h"
#include "core/waveguide.h"

namespace lblcheck {

struct EigenRay {
  double declination_rad = 0.0;  // launch declination of the traced ray through the image
  double z_image_m = 0.0;        // the receiver image it reaches (unfolded depth)
  int copy = 0;                  // that image's copy index (|copy| reflections)
  double time_s = 0.0;           // travel time along the traced ray
  double path_m = 0.0;           // its length
  double spreading = 0.0;        // ray-tube amplitude A, without reflection coefficients
  double reflection = 1.0;       // B: product of the reflection coefficients
  int surface_bounces = 0, bottom_bounces = 0;
  int turns = 0;  // refraction turning points passed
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

  // Eigen-rays to the receiver up to max_bounces reflections, by time (none
  // in a shadow zone).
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
  // A fan interval (or a row and the vertical) bracketing an image, with an
  // interpolated launch angle and travel time: cheap, for ordering and the
  // trigger's window; refine() turns it into an EigenRay or rejects it.
  struct Candidate {
    double guess_rad = 0.0, lo_rad = 0.0, hi_rad = 0.0;
    double f_lo_m = 0.0;  // unfolded depth at lo minus the image's (sign of the bracket)
    size_t image = 0;
    double time_s = 0.0;
  };
  // A ray of the fan (or between two rows) at the receiver's range.
  struct Sample {
    double theta_rad = 0.0;
    const RayPath* ray = nullptr;
    double z_m = 0.0;  // unfolded depth at the range (NaN: not reached)
  };
  View view(const Vec3& receiver_end_m) const;
  // The rows with the extremum of every fold of the ray family inserted
  // (traced rays kept in `extra`).
  std::vector<Sample> resolve_folds(std::vector<Sample> rows, double range_m,
                                    std::deque<RayPath>& extra) const;
  std::vector<Candidate> find_candidates(const View& v) const;
  bool refine(const View& v, const Candidate& c, EigenRay& out) const;
  void add_bundle(const View& v, const EigenRay& eigen, Arrivals& out) const;

  LayeredWater water_;
  Vec3 source_;
  double max_range_m_;
  GrtOptions options_;
  bool isovelocity_ = false;
  RayFan fan_;
  std::vector<RayPath> rays_;  // rays_[k]: declination of fan_.rows[k]
  RayPath vertical_[2];        // straight up, straight down (receivers at range 0)
  RayLimits limits_;
};

}  // namespace lblcheck
