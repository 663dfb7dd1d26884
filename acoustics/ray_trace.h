// The ray tracer: one ray from a source, traced exactly layer by layer
// through a piecewise-linear sound-speed profile (circular arcs by Snell's
// law, straight lines where the speed is constant), reflected at the surface
// and the bottom with their coefficients. A ray lives in the vertical plane
// of its azimuth, so it is described in (range, depth); it is also tracked
// in the unfolded depth Z, in which each reflection is a crossing into a
// mirror copy of the water column (for flat boundaries the exact equivalent of
// the reflection), so that a ray passing a receiver after n reflections passes
// the receiver's n-th image in Z.
#pragma once

#include <vector>

#include "acoustics/ray_profile.h"
#include "acoustics/ray_segment.h"

namespace lblcheck {

// A point on the ray where a segment starts (or the ray ends): a reflection,
// a layer boundary, or the start/end of the ray.
struct RayNode {
  double s_m = 0.0;    // path length from the source
  double t_s = 0.0;    // travel time from the source
  double rho_m = 0.0;  // horizontal range from the source
  double z_m = 0.0;    // physical depth
  double z_unf_m = 0.0;
  SegmentStart seg;      // direction, speed and curvature of the segment leaving this node
  double amplitude = 1;  // B: product of the reflection coefficients met so far
  int unf_sign = 1;      // dZ/dz on the leaving segment (flips at every reflection)
  int surface_bounces = 0, bottom_bounces = 0;
  // Refraction turning points passed (the ray levelled off and came back):
  // unlike reflections these reverse the ray in the unfolded plane too, so
  // rays with different counts are on different branches of the ray family.
  int turns = 0;
  int layer = 0;

  int bounces() const { return surface_bounces + bottom_bounces; }
};

enum class RayEnd { kReflections, kAmplitude, kRange };

struct RayPath {
  double declination_rad = 0.0;
  double p_s_per_m = 0.0;      // ray parameter cos(theta) / c, constant along the ray
  std::vector<RayNode> nodes;  // nodes[i] .. nodes[i+1] is one arc or line in one layer
  RayEnd end = RayEnd::kRange;
};

struct RayLimits {
  // The ray is followed up to its (max_reflections + 1)-th meeting with a
  // boundary, where it stops without reflecting.
  int max_reflections = 10;
  double min_amplitude_fraction = 0.0;  // stop once |B| falls below this
  double max_range_m = 1000.0;          // stop at this horizontal range
};

// Traces one ray leaving depth source_z_m (inside [0, depth]) at the given
// declination (radians from horizontal, positive down, in [-pi/2, pi/2]).
// `water` must come from make_layered_water (validated).
RayPath trace_ray(const LayeredWater& water, double source_z_m, double declination_rad,
                  const RayLimits& limits);
// The same ray written into `ray` (its node storage reused): for callers
// that trace many rays in a loop and would otherwise allocate for each.
void trace_ray_into(const LayeredWater& water, double source_z_m, double declination_rad,
                    const RayLimits& limits, RayPath& ray);

// Where a ray is at a given range: unfolded depth, time, path length. A ray
// that stopped (reflections, amplitude) before that range is continued in a
// straight line in the unfolded plane from its end (`extrapolated`): only to
// bracket eigen-rays, whose steep neighbours in the fan may stop after their
// last reflection well short of a receiver that the eigen-ray itself reaches.
struct RayAtRange {
  bool reached = false;
  bool extrapolated = false;
  double z_unf_m = 0.0, t_s = 0.0, s_m = 0.0;
  int turns = 0;
};
RayAtRange ray_at_range(const RayPath& ray, double rho_m);
// Index of the node starting the segment that holds range rho_m (range never
// decreases along a ray); rho_m within [0, the last node's range], a ray with nodes.
size_t segment_at_range(const RayPath& ray, double rho_m);
// Only the unfolded depth of ray_at_range (NaN when not reached): the cheap
// query the eigen-ray search makes for every fan row.
double ray_depth_at_range(const RayPath& ray, double rho_m);

// The ray's closest approach, in its own vertical plane, to the point
// (rho_m, z_unf_m) of the unfolded plane. `found` is false when the ray is
// still approaching at its end, or already receding at its start.
struct RayApproach {
  bool found = false;
  double s_m = 0.0, t_s = 0.0;
  double miss_m = 0.0;  // in-plane distance at the closest approach
  double rho_m = 0.0;   // range of the closest point
  double c_mps = 0.0;   // sound speed there
  double amplitude = 1.0;
  int surface_bounces = 0, bottom_bounces = 0;
  int turns = 0;
  size_t segment = 0;  // index of the node starting the segment of the closest point
};
RayApproach closest_approach(const RayPath& ray, double rho_m, double z_unf_m);

// The node whose leaving segment lies in water-column copy `copy` (unfolded
// depths [copy D, (copy + 1) D]), searched outward from node `from`; null
// when the ray never travels in that copy. Its amplitude and bounce counts
// are the ray's while it passes that copy's image of a receiver, even when
// the ray's closest point to the image lies just across the boundary.
const RayNode* node_in_copy(const RayPath& ray, size_t from, int copy, double depth_m);

}  // namespace lblcheck
