// One piece of a ray inside one layer of constant sound-speed gradient g:
// a circular arc of curvature kappa = dtheta/ds = -p g (p = cos(theta)/c, the
// ray parameter of Snell's law), or a straight line when g = 0. Angles are
// declinations from the horizontal, positive down. Every formula is written
// so that it stays exact as kappa -> 0 (no 1/kappa): chords through sinc,
// depth changes through tan of the mean angle, times through atanh.
#pragma once

namespace lblcheck {

struct SegmentStart {
  double theta_rad = 0.0, sin_t = 0.0, cos_t = 1.0;  // direction at the start
  double c_mps = 0.0;                                // speed at the start
  double g_per_s = 0.0;                              // layer gradient dc/dz
  double kappa_per_m = 0.0;                          // -p g
};

// A point on the segment, relative to its start.
struct SegmentPoint {
  double d_rho_m = 0.0, d_z_m = 0.0;  // physical displacement (z down)
  double theta_rad = 0.0, sin_t = 0.0, cos_t = 1.0;
  double c_mps = 0.0;
  double sigma_m = 0.0;  // arc length from the start
  double dt_s = 0.0;     // travel time from the start
};

// Travel time along an arc from `a` to a point of direction (sin1, cos1),
// speed c1, arc length sigma: (1/g) [atanh(sin0) - atanh(sin1)] for an arc
// (from dt = ds / c and ds = dtheta / kappa), sigma ln(c1/c0)/(c1 - c0) for a
// straight path through the linear gradient.
double segment_time_s(const SegmentStart& a, double sin1, double cos1, double c1_mps,
                      double sigma_m, double d_theta_rad);

// The point `sigma_m` along the segment.
SegmentPoint point_at_arclength(const SegmentStart& a, double sigma_m);

// Only its displacement (the same bits as point_at_arclength's): the cheap
// query of root searches along a segment, which need no direction or time.
struct SegmentDisplacement {
  double d_rho_m = 0.0, d_z_m = 0.0;
};
SegmentDisplacement displacement_at_arclength(const SegmentStart& a, double sigma_m);

// cos(theta) after the range has grown by d_rho_m: cos^2 = cos0^2 - kappa d
// (2 sin0 + kappa d), exact for a straight segment and without the
// cancellation of sqrt(1 - sin^2) for a steep ray (relative error eps / cos^2).
double cos_after_range(const SegmentStart& a, double d_rho_m);

// The point where the range has grown by d_rho_m (d_rho_m >= 0; sin(theta)
// grows linearly with range: d sin(theta) / d rho = kappa). Requires a
// non-vertical start (cos_t > 0).
SegmentPoint point_at_range(const SegmentStart& a, double d_rho_m);

// The point where the segment meets the boundary at depth z1 with direction
// (sin1, cos1) already known from Snell's law.
SegmentPoint point_at_boundary(const SegmentStart& a, double d_z_m, double sin1, double cos1);

}  // namespace lblcheck
