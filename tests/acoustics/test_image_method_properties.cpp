// Properties of the image method over random waveguides and geometries.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "acoustics/image_method.h"
#include "tests/acoustics/image_test_util.h"

namespace lblcheck {
namespace {

struct Geometry {
  Waveguide water;
  Vec3 source_end_m, receiver_end_m;
  int max_bounces = 0;
};

rc::Gen<Geometry> gen_geometry() {
  return rc::gen::exec([] {
    Geometry g;
    g.water.depth_m = *test::gen_uniform(1.0, 200.0);
    g.water.sound_speed.speed_mps = {*test::gen_uniform(1400.0, 1600.0)};
    g.water.surface_reflection = *test::gen_uniform(-1.0, 1.0);
    g.water.bottom_reflection = *test::gen_uniform(-1.0, 1.0);
    const double d = g.water.depth_m;
    g.source_end_m = Vec3(*test::gen_uniform(-300, 300), *test::gen_uniform(-300, 300),
                          *test::gen_uniform(0.0, d));
    g.receiver_end_m = Vec3(*test::gen_uniform(-300, 300), *test::gen_uniform(-300, 300),
                            *test::gen_uniform(0.0, d));
    RC_PRE(test::distance_m(g.source_end_m, g.receiver_end_m) > 1e-3);
    g.max_bounces = *rc::gen::inRange(0, 25);
    return g;
  });
}

Arrivals arrivals_of(const Geometry& g) {
  return image_arrivals(g.water, g.source_end_m, g.receiver_end_m, g.max_bounces);
}

RC_GTEST_PROP(ImageMethodProperties, SortedByPathLengthAndTime, ()) {
  const Geometry g = *gen_geometry();
  const Arrivals a = arrivals_of(g);
  RC_ASSERT(a.size() == 2u * g.max_bounces + 1u);
  for (size_t i = 1; i < a.size(); ++i) {
    RC_ASSERT(a[i - 1].path_m <= a[i].path_m);
    RC_ASSERT(a[i - 1].time_s <= a[i].time_s);
  }
  // Two rays of every bounce count 1..N, one of each family.
  for (int n = 1; n <= g.max_bounces; ++n) {
    const auto count = std::count_if(a.begin(), a.end(), [n](const Arrival& x) {
      return x.bounces() == n && x.surface_bounces == (n + 1) / 2;
    });
    RC_ASSERT(count == (n % 2 == 1 ? 1 : 2));
  }
}

RC_GTEST_PROP(ImageMethodProperties, DirectTimeIsDistanceOverSoundSpeed, ()) {
  const Geometry g = *gen_geometry();
  const Arrival direct = arrivals_of(g).front();
  const double r_m = test::distance_m(g.source_end_m, g.receiver_end_m);
  RC_ASSERT(direct.bounces() == 0);
  RC_ASSERT(std::abs(direct.path_m - r_m) <= 1e-12 * r_m);
  RC_ASSERT(std::abs(direct.time_s - r_m / g.water.sound_speed.speed_mps[0]) <= 1e-12 * r_m);
  RC_ASSERT(std::abs(direct.amplitude - 1.0 / r_m) <= 1e-12 / r_m);
}

// Independent construction: reflect the source through the boundaries in the
// order the ray meets them (surface z -> -z, bottom z -> 2D - z); the path is
// the straight line from that image to the receiver.
RC_GTEST_PROP(ImageMethodProperties, PathsAndAmplitudesMatchExplicitImageSources, ()) {
  const Geometry g = *gen_geometry();
  const double d = g.water.depth_m;
  for (const Arrival& a : arrivals_of(g)) {
    const int n = a.bounces();
    if (n == 0) {
      continue;
    }
    const bool surface_first = (n % 2 == 1) ? a.surface_bounces > a.bottom_bounces : true;
    // Even n: both families have equal counts; check that one of them matches.
    double best_err = 1e300;
    for (bool family : {surface_first, !surface_first}) {
      if (n % 2 == 1 && family != surface_first) {
        continue;
      }
      double z_image = g.source_end_m.z();
      bool at_surface = family;
      for (int k = 0; k < n; ++k, at_surface = !at_surface) {
        z_image = at_surface ? -z_image : 2.0 * d - z_image;
      }
      Vec3 image = g.source_end_m;
      image.z() = z_image;
      best_err = std::min(best_err, std::abs((image - g.receiver_end_m).norm() - a.path_m));
    }
    RC_ASSERT(best_err <= 1e-9 * a.path_m);
    const double b = std::pow(g.water.surface_reflection, a.surface_bounces) *
                     std::pow(g.water.bottom_reflection, a.bottom_bounces);
    RC_ASSERT(std::abs(a.amplitude - b / a.path_m) <= 1e-12 / a.path_m);
  }
}

// Swapping source and receiver maps each family onto the other with the same
// path; the sorted lists are identical, field by field.
RC_GTEST_PROP(ImageMethodProperties, Reciprocity, ()) {
  const Geometry g = *gen_geometry();
  const Arrivals forward = arrivals_of(g);
  const Arrivals back = image_arrivals(g.water, g.receiver_end_m, g.source_end_m, g.max_bounces);
  RC_ASSERT(forward.size() == back.size());
  for (size_t i = 0; i < forward.size(); ++i) {
    RC_ASSERT(forward[i].time_s == back[i].time_s);
    RC_ASSERT(forward[i].path_m == back[i].path_m);
    RC_ASSERT(forward[i].amplitude == back[i].amplitude);
    RC_ASSERT(forward[i].surface_bounces == back[i].surface_bounces);
    RC_ASSERT(forward[i].bottom_bounces == back[i].bottom_bounces);
  }
}

// Mirroring both points about mid-depth (z -> D - z) preserves every path
// length and travel time and swaps each ray's surface and bottom counts. The
// amplitudes are preserved only if the two reflection coefficients are
// swapped as well: with the same coefficients a ray meeting s surfaces and b
// bottoms becomes one meeting b surfaces and s bottoms, B = Rs^b Rb^s.
RC_GTEST_PROP(ImageMethodProperties, MirrorSymmetryAboutMidDepth, ()) {
  const Geometry g = *gen_geometry();
  const double d = g.water.depth_m;
  Vec3 s = g.source_end_m, r = g.receiver_end_m;
  s.z() = d - s.z();
  r.z() = d - r.z();
  Waveguide swapped = g.water;
  std::swap(swapped.surface_reflection, swapped.bottom_reflection);

  using Key = std::tuple<int, int, double>;  // surface, bottom, path
  const auto keyed = [](const Arrivals& a, bool swap_counts) {
    std::vector<std::pair<Key, double>> out;
    for (const Arrival& x : a) {
      const int sb = swap_counts ? x.bottom_bounces : x.surface_bounces;
      const int bb = swap_counts ? x.surface_bounces : x.bottom_bounces;
      out.push_back({Key{sb, bb, x.path_m}, x.amplitude});
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto original = keyed(arrivals_of(g), false);
  const auto mirrored_same = keyed(image_arrivals(g.water, s, r, g.max_bounces), true);
  const auto mirrored_swapped = keyed(image_arrivals(swapped, s, r, g.max_bounces), true);
  RC_ASSERT(original.size() == mirrored_same.size());
  for (size_t i = 0; i < original.size(); ++i) {
    const auto& [key, amp] = original[i];
    const double path_m = std::get<2>(key);
    const double tol_m = 1e-12 * (path_m + 10.0 * d * g.max_bounces);
    RC_ASSERT(std::get<0>(key) == std::get<0>(mirrored_same[i].first));
    RC_ASSERT(std::get<1>(key) == std::get<1>(mirrored_same[i].first));
    RC_ASSERT(std::abs(path_m - std::get<2>(mirrored_same[i].first)) <= tol_m);
    RC_ASSERT(std::abs(path_m - std::get<2>(mirrored_swapped[i].first)) <= tol_m);
    RC_ASSERT(std::abs(amp - mirrored_swapped[i].second) <= 1e-9 * std::abs(amp) + 1e-300);
    // Same coefficients: the mirrored ray (original counts s, b swapped) has
    // B = Rs^b Rb^s.
    const double b_mirror = std::pow(g.water.surface_reflection, std::get<1>(key)) *
                            std::pow(g.water.bottom_reflection, std::get<0>(key));
    RC_ASSERT(std::abs(mirrored_same[i].second * path_m - b_mirror) <= 1e-9);
  }
}

}  // namespace
}  // namespace lblcheck
