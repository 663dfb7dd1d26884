// The images of a source in a wedge: the flat surface z = 0 and a tilted
// bottom plane (core/bathymetry.h), in 3-D. A path meeting the boundaries
// in the order A1, A2, ..., An (alternating) is the straight line from the
// image M_An(...M_A1(source)) to the receiver, M_A the mirror across A. It is
// an eigen-ray only when that line, folded back plane by plane, meets each
// boundary on its physical part (the surface where there is water under it,
// the bottom below the surface) in that order: near the wedge's apex some
// images are not.
#pragma once

#include <vector>

#include "core/bathymetry.h"
#include "core/geometry.h"

namespace lblcheck {

struct WedgeImage {
  Vec3 image_end_m = Vec3::Zero();
  int surface_bounces = 0, bottom_bounces = 0;
  bool valid = false;   // the unfolded line meets every boundary in order, on its physical part
  double path_m = 0.0;  // |image - receiver|: the eigen-ray's length when valid
  // Where the path first meets a boundary (the receiver for the direct path),
  // when valid: the source's launch direction is toward it.
  Vec3 first_point_end_m = Vec3::Zero();
};

// The direct path and, for n = 1..max_bounces, the surface-first and the
// bottom-first image with n reflections (2 max_bounces + 1 entries, in that
// order), into `out` (cleared first). Points inside the wedge, the bottom
// not vertical (the caller checks).
void wedge_images_into(const BottomPlane& bottom, const Vec3& source_end_m,
                       const Vec3& receiver_end_m, int max_bounces, std::vector<WedgeImage>& out);

}  // namespace lblcheck
