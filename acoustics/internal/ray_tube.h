// Geometric spreading of a traced ray (the ray tube), from the exact
// derivative of the ray family with launch angle: in a piecewise-linear
// profile every segment's range is a closed form in the ray parameter, so
// dZ/dtheta0 at a fixed range (Z the unfolded depth) is summed segment by
// segment without finite differences. For a point source in a
// range-independent medium the ray tube's cross-section at range r is
// r dphi * |dZ/dtheta0|_r cos(theta) dtheta0 and its power cos(theta0)
// dtheta0 dphi; with p^2 ~ c I and Snell's p = cos(theta) / c the pressure
// amplitude relative to 1 m from the source reduces to
//   A = 1 / sqrt(r |dZ/dtheta0|_r),
// which is 1 / R in isovelocity water (docs/grt.md).
#pragma once

#include "acoustics/ray_profile.h"
#include "acoustics/ray_trace.h"

namespace lblcheck {

// dZ/dtheta0 (m/rad) at horizontal range rho_m of the ray, holding rho_m
// fixed (Z unfolded depth, theta0 launch declination). NaN where the ray does
// not reach rho_m (extrapolated ends included) or is vertical.
double unfolded_depth_derivative(const RayPath& ray, double rho_m);

// The ray tube at range rho_m: amplitude and the wavefront's curvatures.
struct RayTube {
  bool valid = false;
  double amplitude = 0.0;  // 1 / sqrt(rho |dZ/dtheta0|) (no reflection coefficients)
  double s_m = 0.0;        // arc length there
  // Wavefront curvatures times s: in the ray's plane (d ln q / ds, q the
  // tube's width per radian) and across it (cos(theta) / rho). Both are 1
  // for a spherical wavefront (isovelocity water).
  double mu_in_plane = 1.0;
  double mu_across = 1.0;
};
// The ray must have been traced beyond rho_m by a little (the in-plane
// curvature is a centred difference of the exact width over 1e-4 of the range).
RayTube ray_tube_at_range(const RayPath& ray, double rho_m);
// The range margin ray_tube_at_range needs beyond rho_m.
double ray_tube_margin_m(double rho_m);

// A receiver straight above or below the source (the eigen-ray is vertical):
// the limit of A for r -> 0, sqrt(c_source c_receiver) / integral of c dz over
// the unfolded path from source_z_m to z_unf_m.
double vertical_ray_amplitude(const LayeredWater& water, double source_z_m, double z_unf_m);

// The delay of a receiver off a ray by d_plane (in the ray's plane) and
// d_across (perpendicular to it), the ray's closest point s_m along it at
// speed c_mps: second order in the misses, (mu_p d_p^2 + mu_a d_a^2) / (2 c s),
// written as (sqrt(s^2 + s X) - s) / c so that for a spherical wavefront
// (mu = 1) it is exact at any miss. path_m receives sqrt(s^2 + s X).
double wavefront_delay_s(double s_m, double c_mps, double mu_in_plane, double d_plane_m,
                         double mu_across, double d_across_m, double& path_m);

}  // namespace lblcheck
