// One source depth of a Bellhop arrivals file as eigen-rays anywhere on its
// receiver grid (depth x range). Between receivers each eigen-ray is carried
// over from the receivers around the vehicle and interpolated, not the
// arrival lists blended: a ray is one family (its surface and bottom bounce
// counts, its launch direction when those two are equal, its rank by delay
// among rays of the same counts), and a family's delay and amplitude vary
// smoothly with the receiver's position. Delay^2 and 1/amplitude^2 are
// interpolated linearly in range^2 (and in depth, with a straight ray's
// curvature, at(...)): a straight ray
// in isovelocity water -- every image-method ray -- has delay^2 = (r^2 +
// h^2) / c^2 and 1/amplitude^2 = (r^2 + h^2) / B^2, both linear in r^2, so
// between two ranges the interpolation is exact; in refracting water it is
// second order. A family missing at one of the receivers around (a shadow
// edge, or a ray Bellhop dropped beyond its maximum count) is taken from
// the nearest of them when it is there, and left out when not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "acoustics/arrival.h"
#include "replies/bellhop_arrivals.h"

namespace lblcheck {

// Ends of the grid: a vehicle this close beyond the first or last range or
// depth (the precision the file's numbers are written to) is on it.
inline constexpr double kArrivalsGridToleranceM = 1e-3;
// Phases within this of a multiple of 180 degrees are a sign (Bellhop
// writes single precision: 10 bounces of 180 degrees are 1800.0001).
inline constexpr double kArrivalsPhaseToleranceDeg = 0.01;

class ArrivalsGrid {
 public:
  // A phase that is a multiple of 180 degrees becomes the ray's sign, any
  // other (a caustic's -90) its carrier phase, taken between receivers from
  // the nearest (a family keeps its phase across a cell unless a caustic
  // crosses it). Attenuation (the delay's imaginary part) scales the amplitude by
  // exp(2 pi f Im(delay)) at the file's frequency f, as Bellhop's coherent
  // sum A exp(-i omega delay) does.
  ArrivalsGrid(const BellhopArrivals& file, std::size_t source_index);

  // The eigen-rays at horizontal range `range_m` and depth `depth_m`, sorted
  // by time; nullopt when the point is outside the receiver grid (beyond
  // kArrivalsGridToleranceM of its ranges or depths). path_m is 0: the file
  // gives no path length, and the synthesis needs none. Between receiver
  // depths, `sound_speed_mps` (the water's speed at depth_m) gives the
  // curvature in depth a straight ray has: delay^2 = (r^2 + (z - a)^2) / c^2
  // is quadratic in z, so the linear interpolation overestimates it by
  // (z - z0)(z1 - z) / c^2 (and 1/amplitude^2 by (z - z0)(z1 - z) / B^2),
  // which is taken off: exact in isovelocity water, second order in
  // refracting water. NaN: linear in depth.
  std::optional<Arrivals> at(
      double range_m, double depth_m,
      double sound_speed_mps = std::numeric_limits<double>::quiet_NaN()) const;

  double source_depth_m() const { return source_depth_m_; }

 private:
  struct Ray {
    std::uint64_t family = 0;
    double time_s = 0.0;
    double amplitude = 0.0;  // signed: a phase of 0 or 180 degrees, and the attenuation applied
    double phase_rad = 0.0;  // any other phase: the carrier's (Arrival::phase_rad)
    int surface_bounces = 0;
    int bottom_bounces = 0;
  };
  const std::vector<Ray>& rays(std::size_t depth, std::size_t range) const {
    return rays_[depth * ranges_m_.size() + range];
  }

  double source_depth_m_ = 0.0;
  std::vector<double> depths_m_;  // sorted
  std::vector<double> ranges_m_;  // sorted
  // rays_[depth * n_ranges + range] in sorted order, each list sorted by time.
  std::vector<std::vector<Ray>> rays_;
};

}  // namespace lblcheck
