#include "acoustics/wedge_images.h"

namespace lblcheck {
namespace {

// How far outside the water a folded reflection point may fall and still
// count as on the boundary: rounding of the mirror images, not geometry.
constexpr double kBoundaryTolerance_m = 1e-9;

enum class Boundary { kSurface, kBottom };

// Signed distance from the boundary's plane, > 0 on the side away from the water.
double outside_m(const BottomPlane& bottom, Boundary b, const Vec3& p) {
  return b == Boundary::kSurface ? -p.z() : bottom.signed_distance_m(p);
}

Vec3 mirror(const BottomPlane& bottom, Boundary b, const Vec3& p) {
  return b == Boundary::kSurface ? Vec3(p.x(), p.y(), -p.z()) : bottom.mirror(p);
}

// A reflection point lies on the physical part of its boundary: the surface
// over water (not beyond the apex line, where the bottom is above it), the
// bottom under the surface.
bool on_physical_part(const BottomPlane& bottom, Boundary b, const Vec3& p) {
  return b == Boundary::kSurface ? bottom.signed_distance_m(p) <= kBoundaryTolerance_m
                                 : p.z() >= -kBoundaryTolerance_m;
}

Boundary nth_boundary(bool surface_first, int j) {  // j = 1 .. n
  return ((j % 2 == 1) == surface_first) ? Boundary::kSurface : Boundary::kBottom;
}

// Folds the line from the image back onto the water, last reflection first:
// each boundary must separate the current image from the current target and
// be crossed on its physical part; the crossing becomes the next target and
// the image's mirror the next image.
bool path_valid(const BottomPlane& bottom, Vec3 image, const Vec3& receiver, int n,
                bool surface_first, Vec3& first_point) {
  Vec3 target = receiver;
  for (int j = n; j >= 1; --j) {
    const Boundary b = nth_boundary(surface_first, j);
    const double d_image = outside_m(bottom, b, image), d_target = outside_m(bottom, b, target);
    if (d_image < -kBoundaryTolerance_m || d_target > kBoundaryTolerance_m) return false;
    const double denominator = d_image - d_target;
    const Vec3 crossing =
        denominator > 0.0 ? Vec3(image + (d_image / denominator) * (target - image)) : target;
    if (!on_physical_part(bottom, b, crossing)) return false;
    target = crossing;
    image = mirror(bottom, b, image);
  }
  first_point = target;
  return true;
}

}  // namespace

void wedge_images_into(const BottomPlane& bottom, const Vec3& source_end_m,
                       const Vec3& receiver_end_m, int max_bounces, std::vector<WedgeImage>& out) {
  out.clear();
  out.reserve(2 * static_cast<size_t>(max_bounces) + 1);
  WedgeImage direct;
  direct.image_end_m = source_end_m;
  direct.valid = true;  // the wedge is convex: the straight line stays in the water
  direct.path_m = (source_end_m - receiver_end_m).norm();
  direct.first_point_end_m = receiver_end_m;
  out.push_back(direct);
  Vec3 image[2] = {source_end_m, source_end_m};  // surface-first, bottom-first
  int counts[2][2] = {{0, 0}, {0, 0}};           // [family][surface, bottom]
  for (int n = 1; n <= max_bounces; ++n) {
    for (int family = 0; family < 2; ++family) {
      const bool surface_first = family == 0;
      const Boundary b = nth_boundary(surface_first, n);
      image[family] = mirror(bottom, b, image[family]);
      ++counts[family][b == Boundary::kSurface ? 0 : 1];
      WedgeImage w;
      w.image_end_m = image[family];
      w.surface_bounces = counts[family][0];
      w.bottom_bounces = counts[family][1];
      w.path_m = (image[family] - receiver_end_m).norm();
      w.valid =
          path_valid(bottom, image[family], receiver_end_m, n, surface_first, w.first_point_end_m);
      out.push_back(w);
    }
  }
}

}  // namespace lblcheck
