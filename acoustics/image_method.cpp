#include "acoustics/image_method.h"

#include <cmath>
#include <string>

#include "acoustics/wedge_images.h"
#include "core/errors.h"

namespace lblcheck {
namespace {

constexpr const char* kImageWhere = "image method";
constexpr int kMaxBounces = 100000;
// Below this separation the direct amplitude 1/S is meaningless (and 1/0 at 0).
constexpr double kMinSeparation_m = 1e-9;

// The image method is exact only for a uniform sound speed: a profile whose
// samples all carry the same speed is accepted as isovelocity too.
double isovelocity_speed_mps(const SoundSpeedProfile& profile) {
  if (profile.speed_mps.empty()) {
    throw InputError(kImageWhere, "sound_speed", "the sound-speed profile is empty");
  }
  for (double s : profile.speed_mps) {
    if (!std::isfinite(s) || s <= 0.0) {
      throw InputError(kImageWhere, "sound_speed_mps",
                       "sound speed must be finite and > 0, got " + std::to_string(s));
    }
  }
  const double c = profile.speed_mps.front();
  for (double s : profile.speed_mps) {
    if (s != c) {
      throw InputError(kImageWhere, "sound_speed",
                       "the image method needs isovelocity water (a constant sound speed); "
                       "this profile varies with depth: use the ray tracer");
    }
  }
  return c;
}

void check_waveguide(const Waveguide& water) {
  if (!std::isfinite(water.depth_m) || water.depth_m <= 0.0) {
    throw InputError(kImageWhere, "depth_m",
                     "water depth must be finite and > 0, got " + std::to_string(water.depth_m));
  }
  const auto check_coefficient = [](double r, const char* field) {
    if (!std::isfinite(r) || std::abs(r) > 1.0) {
      throw InputError(
          kImageWhere, field,
          "reflection coefficient must be finite and in [-1, 1], got " + std::to_string(r));
    }
  };
  check_coefficient(water.surface_reflection, "surface_reflection");
  check_coefficient(water.bottom_reflection, "bottom_reflection");
  if (water.bathymetry) {
    const BottomPlane& plane = water.bathymetry->plane;
    if (!std::isfinite(plane.depth0_m) || !std::isfinite(plane.slope_x) ||
        !std::isfinite(plane.slope_y))
      throw InputError(kImageWhere, "bathymetry", "the bottom plane must be finite");
  }
}

void check_point(const Vec3& p, const Waveguide& water, const char* field) {
  if (!p.allFinite()) {
    throw InputError(kImageWhere, field, "position must be finite (no NaN or inf)");
  }
  const double depth_m = water.bottom_plane().depth_at(p.x(), p.y());
  if (p.z() < 0.0 || p.z() > depth_m) {
    throw InputError(kImageWhere, field,
                     "depth z = " + std::to_string(p.z()) + " m is outside the water column [0, " +
                         std::to_string(depth_m) + "] m");
  }
}

double int_power(double base, int exponent) {
  double result = 1.0;
  for (; exponent > 0; exponent >>= 1, base *= base) {
    if (exponent & 1) {
      result *= base;
    }
  }
  return result;
}

// Order: path length, then fewer bounces, then more surface bounces. Total on
// (path, counts), so the output does not depend on generation order.
bool arrives_before(const Arrival& a, const Arrival& b) {
  if (a.path_m != b.path_m) {
    return a.path_m < b.path_m;
  }
  if (a.bounces() != b.bounces()) {
    return a.bounces() < b.bounces();
  }
  return a.surface_bounces > b.surface_bounces;
}

// The list is generated nearly sorted (n-bounce rays lie between (n-1) D and
// (n+1) D vertically), so insertion sort is linear in practice.
void insertion_sort(Arrivals& arrivals) {
  for (size_t i = 1; i < arrivals.size(); ++i) {
    const Arrival key = arrivals[i];
    size_t j = i;
    for (; j > 0 && arrives_before(key, arrivals[j - 1]); --j) {
      arrivals[j] = arrivals[j - 1];
    }
    arrivals[j] = key;
  }
}

// The eigen-rays of a tilted bottom: the valid images of the wedge it makes
// with the surface.
void append_wedge_arrivals(const Waveguide& water, const Vec3& source_end_m,
                           const Vec3& receiver_end_m, int max_bounces, double c_mps,
                           Arrivals& out) {
  thread_local std::vector<WedgeImage> images;
  wedge_images_into(water.bathymetry->plane, source_end_m, receiver_end_m, max_bounces, images);
  for (const WedgeImage& w : images) {
    if (!w.valid) continue;
    Arrival a;
    a.path_m = w.path_m;
    a.time_s = w.path_m * (1.0 / c_mps);
    a.amplitude = int_power(water.surface_reflection, w.surface_bounces) *
                  int_power(water.bottom_reflection, w.bottom_bounces) / a.path_m;
    a.surface_bounces = w.surface_bounces;
    a.bottom_bounces = w.bottom_bounces;
    out.push_back(a);
  }
}

}  // namespace

double image_vertical_extent_m(double depth_m, double source_z_m, double receiver_z_m, int bounces,
                               bool surface_first) {
  const double n = bounces;
  if (bounces == 0) {
    return std::abs(source_z_m - receiver_z_m);
  }
  if (bounces % 2 == 1) {
    // Odd: the ray ends on the boundary it started on, so both end legs touch it.
    return surface_first ? (n - 1.0) * depth_m + (source_z_m + receiver_z_m)
                         : (n + 1.0) * depth_m - (source_z_m + receiver_z_m);
  }
  // Even: it ends on the other boundary. Written with (zs - zr) so that swapping
  // source and receiver maps one family exactly onto the other (reciprocity).
  const double dz = source_z_m - receiver_z_m;
  return surface_first ? n * depth_m + dz : n * depth_m - dz;
}

void image_arrivals_into(const Waveguide& water, const Vec3& source_end_m,
                         const Vec3& receiver_end_m, int max_bounces, Arrivals& out) {
  check_waveguide(water);
  const double c_mps = isovelocity_speed_mps(water.sound_speed);
  check_point(source_end_m, water, "source_end_m");
  check_point(receiver_end_m, water, "receiver_end_m");
  if (max_bounces < 0 || max_bounces > kMaxBounces) {
    throw InputError(
        kImageWhere, "max_bounces",
        "must be in [0, " + std::to_string(kMaxBounces) + "], got " + std::to_string(max_bounces));
  }
  if ((source_end_m - receiver_end_m).norm() < kMinSeparation_m) {
    throw InputError(kImageWhere, "source_end_m",
                     "source and receiver coincide: the direct path has zero length");
  }

  const double dx = receiver_end_m.x() - source_end_m.x();
  const double dy = receiver_end_m.y() - source_end_m.y();
  const double horizontal2_m2 = dx * dx + dy * dy;
  const double zs = source_end_m.z(), zr = receiver_end_m.z();
  const double inv_c = 1.0 / c_mps;

  out.clear();
  out.reserve(2 * static_cast<size_t>(max_bounces) + 1);
  if (water.has_sloping_bottom()) {
    append_wedge_arrivals(water, source_end_m, receiver_end_m, max_bounces, c_mps, out);
    insertion_sort(out);
    return;
  }
  const auto add = [&](double vertical_m, int surface, int bottom) {
    Arrival a;
    a.path_m = std::sqrt(horizontal2_m2 + vertical_m * vertical_m);
    a.time_s = a.path_m * inv_c;
    a.amplitude = int_power(water.surface_reflection, surface) *
                  int_power(water.bottom_reflection, bottom) / a.path_m;
    a.surface_bounces = surface;
    a.bottom_bounces = bottom;
    out.push_back(a);
  };
  add(image_vertical_extent_m(water.depth_m, zs, zr, 0, true), 0, 0);
  for (int n = 1; n <= max_bounces; ++n) {
    const int more = (n + 1) / 2, fewer = n / 2;  // the first boundary is met ceil(n/2) times
    add(image_vertical_extent_m(water.depth_m, zs, zr, n, true), more, fewer);
    add(image_vertical_extent_m(water.depth_m, zs, zr, n, false), fewer, more);
  }
  insertion_sort(out);
}

Arrivals image_arrivals(const Waveguide& water, const Vec3& source_end_m,
                        const Vec3& receiver_end_m, int max_bounces) {
  Arrivals out;
  image_arrivals_into(water, source_end_m, receiver_end_m, max_bounces, out);
  return out;
}

}  // namespace lblcheck
