// The method of images for a flat-bottom isovelocity waveguide (the paper's
// exact reference): every eigen-ray between a source and a receiver, up to a
// number of boundary reflections, each seen as a straight ray from an image
// source above the surface or below the bottom.
#pragma once

#include "acoustics/arrival.h"
#include "core/geometry.h"
#include "core/waveguide.h"

namespace lblcheck {

// Every eigen-ray with 0..max_bounces reflections, both families (the ray
// leaving upwards, surface-first, and downwards, bottom-first), so 2 N + 1
// arrivals, sorted by path length (= by time); ties are ordered by bounce
// count, then surface bounces. Amplitude = B_i / S_i with B_i the product of
// the reflection coefficients met. Any depths in [0, depth_m].
// With a sloping bottom (water.has_sloping_bottom()) the images are the
// wedge's (acoustics/wedge_images.h), in 3-D, and only the valid ones are
// arrivals (at most 2 N + 1); points must lie between the surface and the
// bottom plane under them. A flat bathymetry is the flat bottom exactly.
// Throws InputError when: the sound speed is not constant (the image method
// needs isovelocity water), a point is non-finite or outside the water column,
// source and receiver coincide, or max_bounces is outside [0, 100000].
Arrivals image_arrivals(const Waveguide& water, const Vec3& source_end_m,
                        const Vec3& receiver_end_m, int max_bounces);

// Same, writing into `out` (cleared first) so that a caller looping over many
// pairs reuses one allocation.
void image_arrivals_into(const Waveguide& water, const Vec3& source_end_m,
                         const Vec3& receiver_end_m, int max_bounces, Arrivals& out);

// Vertical extent of the unfolded (image) ray, in metres: the distance in
// depth between the receiver and the image source of the ray with `bounces`
// reflections of the given family. bounces == 0 is the direct path.
// Exposed so that tests can check the closed forms.
double image_vertical_extent_m(double depth_m, double source_z_m, double receiver_z_m, int bounces,
                               bool surface_first);

}  // namespace lblcheck
