// GRT in depth-dependent sound-speed profiles against an exact eigen-ray
// solver that shares no code with the tracer (exact_eigenrays.h), and that
// solver against closed forms: the linear gradient's direct-path time and
// geometric spreading, and isovelocity water (B / R, R / c).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

#include "acoustics/grt_model.h"
#include "acoustics/signal.h"
#include "exact_eigenrays.h"
#include "grt_test_util.h"

namespace lblcheck {
namespace {

// 20 m, 1540 m/s at the surface to 1520 m/s at the bottom: c = c0 + g z, g = -1 /s.
Waveguide linear_gradient() {
  Waveguide w;
  w.depth_m = 20.0;
  w.sound_speed.depth_m = {0.0, 20.0};
  w.sound_speed.speed_mps = {1540.0, 1520.0};
  return w;
}

// 50 m: 1530 m/s down to 15 m, 1490 m/s from 25 m.
Waveguide thermocline() {
  Waveguide w;
  w.depth_m = 50.0;
  w.sound_speed.depth_m = {0.0, 15.0, 25.0, 50.0};
  w.sound_speed.speed_mps = {1530.0, 1530.0, 1490.0, 1490.0};
  return w;
}

test::ExactWater exact_water(const Waveguide& w) {
  test::ExactWater e;
  e.depth_m = w.depth_m;
  e.z_m = w.sound_speed.depth_m;
  e.c_mps = w.sound_speed.speed_mps;
  e.surface_reflection = w.surface_reflection;
  e.bottom_reflection = w.bottom_reflection;
  return e;
}

Arrivals as_arrivals(const std::vector<test::ExactEigenRay>& rays) {
  Arrivals out;
  for (const auto& e : rays)
    out.push_back(Arrival{e.time_s, 0.0, e.amplitude, e.surface_bounces, e.bottom_bounces});
  return out;
}

std::vector<double> ranges(double from, double to, double step) {
  std::vector<double> out;
  for (double r = from; r <= to + 1e-9; r += step) out.push_back(r);
  return out;
}

// Closed forms for c = c0 + g z (tests/acoustics/grt_test_util.h): the
// solver reproduces the direct path's time and ray-tube amplitude.
TEST(ExactEigenRays, LinearGradientDirectPathMatchesClosedForms) {
  const Waveguide w = linear_gradient();
  const double g = -1.0, c0 = 1540.0;
  for (const double zs : {2.0, 10.0, 18.0}) {
    for (const double zr : {2.0, 10.0, 18.0}) {
      const std::vector<double> rs = {1.0, 7.0, 40.0, 150.0};
      const auto found = test::exact_eigen_rays(exact_water(w), zs, zr, rs, 0);
      for (size_t i = 0; i < rs.size(); ++i) {
        ASSERT_EQ(found[i].size(), 1u) << zs << " " << zr << " " << rs[i];
        const double cs = c0 + g * zs, cr = c0 + g * zr;
        EXPECT_NEAR(found[i][0].time_s, test::linear_gradient_time_s(g, cs, cr, rs[i], zr - zs),
                    1e-10);
        const double a = test::linear_gradient_amplitude(g, cs, cr, rs[i]);
        EXPECT_NEAR(found[i][0].amplitude / a, 1.0, 1e-6) << zs << " " << zr << " " << rs[i];
      }
    }
  }
}

TEST(ExactEigenRays, IsovelocityIsTheImageMethod) {
  const Waveguide w;  // 20 m, 1535 m/s
  const auto found = test::exact_eigen_rays(exact_water(w), 10.0, 4.0, {30.0}, 3);
  ASSERT_EQ(found[0].size(), 7u);
  for (const auto& e : found[0]) {
    const double path_m = e.time_s * 1535.0;
    const double b = std::pow(-1.0, e.surface_bounces);
    EXPECT_NEAR(e.amplitude * path_m / b, 1.0, 1e-6);
    EXPECT_EQ(e.turns, 0);
  }
}

struct Worst {
  double amp_rel = 0.0, reply_us = 0.0;
  int missing = 0, extra = 0, compared = 0, replies = 0, degenerate = 0;
};

// GRT's eigen-rays and reply times against the exact solution on a grid of
// ranges, for one source and receiver depth.
Worst compare(const Waveguide& w, const GrtModel& model, double zs, double zr,
              const std::vector<double>& rs, const std::vector<double>& levels) {
  const ToneBurst tone;
  Worst worst;
  const auto exact =
      test::exact_eigen_rays(exact_water(w), zs, zr, rs, model.options().max_bounces);
  for (size_t i = 0; i < rs.size(); ++i) {
    const Vec3 rx(rs[i], 0.0, zr);
    const std::vector<EigenRay> grt = model.eigen_rays(rx);
    std::vector<bool> used(grt.size(), false);
    for (const auto& e : exact[i]) {
      bool matched = false;
      for (size_t k = 0; k < grt.size(); ++k) {
        const EigenRay& g = grt[k];
        if (used[k] || g.surface_bounces != e.surface_bounces ||
            g.bottom_bounces != e.bottom_bounces || std::abs(g.time_s - e.time_s) > 1e-7)
          continue;
        used[k] = matched = true;
        const double a = g.spreading * g.reflection;
        worst.amp_rel = std::max(worst.amp_rel, std::abs(a / e.amplitude - 1.0));
        ++worst.compared;
        break;
      }
      if (!matched) {
        ++worst.missing;
        if (std::getenv("GRT_VERBOSE"))
          std::printf("  missing r %g: t %.9f s%d b%d turns %d A %g launch %.4f deg\n", rs[i],
                      e.time_s, e.surface_bounces, e.bottom_bounces, e.turns, e.amplitude,
                      e.launch_rad * 180 / M_PI);
      }
    }
    for (size_t k = 0; k < grt.size(); ++k) {
      if (used[k]) continue;
      ++worst.extra;
      if (std::getenv("GRT_VERBOSE"))
        std::printf("  extra r %g: t %.9f s%d b%d turns %d A %g\n", rs[i], grt[k].time_s,
                    grt[k].surface_bounces, grt[k].bottom_bounces, grt[k].turns,
                    grt[k].spreading * grt[k].reflection);
    }
    const Arrivals reference = as_arrivals(exact[i]);
    for (double level : levels) {
      const TriggerResult t = model.trigger(rx, tone, level);
      const TriggerResult x = detect_trigger(reference, tone, level);
      if (t.replied == x.replied && (!x.replied || std::abs(t.time_s - x.time_s) < 1e-6)) {
        worst.replies += x.replied ? 1 : 0;
        if (x.replied)
          worst.reply_us = std::max(worst.reply_us, 1e6 * std::abs(t.time_s - x.time_s));
        continue;
      }
      // A level equal to a ramp's peak (0.01 V is the direct arrival's peak at
      // 100 m in isovelocity water) triggers or not on rounding: the exact
      // solution itself jumps between level (1 -+ 1e-9).
      const TriggerResult below = detect_trigger(reference, tone, level * (1.0 - 1e-9));
      const TriggerResult above = detect_trigger(reference, tone, level * (1.0 + 1e-9));
      if (below.replied != above.replied || std::abs(below.time_s - above.time_s) > 1e-6) {
        ++worst.degenerate;
        continue;
      }
      if (std::getenv("GRT_VERBOSE"))
        std::printf("  reply r %g level %g: grt %d %.9f exact %d %.9f\n", rs[i], level, t.replied,
                    t.time_s, x.replied, x.time_s);
      worst.reply_us = std::max(worst.reply_us, t.replied == x.replied
                                                    ? 1e6 * std::abs(t.time_s - x.time_s)
                                                    : std::numeric_limits<double>::infinity());
    }
  }
  return worst;
}

void print(const char* profile, double zs, double zr, const Worst& w) {
  std::printf(
      "%s zs %4.1f zr %4.1f: max amplitude error %.2e, max reply error %.3f us "
      "(%d eigen-rays, %d replies, %d at a level grazing a peak)\n",
      profile, zs, zr, w.amp_rel, w.reply_us, w.compared, w.replies, w.degenerate);
}

// The acceptance grid: both profiles, source and receiver at 2, 10 and 18
// m, every metre from 1 to 150 m, the paper's three trigger levels. Every
// eigen-ray the exact solver finds, GRT finds (and no other), with its
// amplitude within 2 % and its reply time within 1 us (measured: amplitude
// 6e-6, reply times 1e-9 s: both solve the same rays exactly).
// Every metre in the Release run; under the sanitizers (where this grid costs
// over a minute and exercises no memory handling the coarser one does not)
// every seventh, which still crosses each shadow edge and caustic band.
#ifdef LBLCHECK_SANITIZED_BUILD
constexpr double kProfileRangeStep_m = 7.0;
#else
constexpr double kProfileRangeStep_m = 1.0;
#endif

TEST(GrtProfile, AmplitudesAndReplyTimesMatchTheExactSolution) {
  const std::vector<double> levels = {0.005, 0.01, 0.013};
  const std::vector<double> rs = ranges(1.0, 150.0, kProfileRangeStep_m);
  for (const bool thermo : {false, true}) {
    const Waveguide w = thermo ? thermocline() : linear_gradient();
    for (const double zs : {2.0, 10.0, 18.0}) {
      const GrtModel model(w, Vec3(0, 0, zs), 160.0, GrtOptions{});
      for (const double zr : {2.0, 10.0, 18.0}) {
        const Worst worst = compare(w, model, zs, zr, rs, levels);
        print(thermo ? "thermocline" : "gradient", zs, zr, worst);
        EXPECT_LT(worst.amp_rel, 0.02);
        EXPECT_LT(worst.reply_us, 1.0);
        EXPECT_EQ(worst.missing, 0);
        EXPECT_EQ(worst.extra, 0);
        EXPECT_GT(worst.replies, 2 * static_cast<int>(rs.size()));
        EXPECT_LE(worst.degenerate, 1);
      }
    }
  }
}

// Far ranges, where refraction focuses and defocuses most (spreading 0.5x
// to 3x of 1 / path length in a comparison with Bellhop).
TEST(GrtProfile, FarRangesMatchTheExactSolution) {
  const std::vector<double> levels = {0.001, 0.002, 0.005};
  for (const bool thermo : {false, true}) {
    const Waveguide w = thermo ? thermocline() : linear_gradient();
    for (const double zs : {2.0, 10.0}) {
      const GrtModel model(w, Vec3(0, 0, zs), 1100.0, GrtOptions{});
      for (const double zr : {10.0, 18.0}) {
        const Worst worst = compare(w, model, zs, zr, {300.0, 500.0, 750.0, 1000.0}, levels);
        print(thermo ? "thermocline" : "gradient", zs, zr, worst);
        EXPECT_LT(worst.amp_rel, 0.02);
        EXPECT_LT(worst.reply_us, 1.0);
        EXPECT_EQ(worst.missing, 0);
        EXPECT_EQ(worst.extra, 0);
      }
    }
  }
}

// The hardest reply-time case: source 2 m, receiver 18 m across the
// thermocline, the paper's trigger level 0.005 V, every metre to 150 m.
TEST(GrtProfile, ReplyTimeAcrossTheThermoclineAtThePapersTrigger) {
  const Waveguide w = thermocline();
  const ToneBurst tone;
  const GrtModel model(w, Vec3(0, 0, 2), 160.0, GrtOptions{});
  const std::vector<double> rs = ranges(1.0, 150.0, 1.0);
  const auto exact = test::exact_eigen_rays(exact_water(w), 2.0, 18.0, rs, 10);
  double worst_s = 0.0;
  int direct = 0;
  for (size_t i = 0; i < rs.size(); ++i) {
    const TriggerResult t = model.trigger(Vec3(rs[i], 0, 18), tone, 0.005);
    const TriggerResult x = detect_trigger(as_arrivals(exact[i]), tone, 0.005);
    ASSERT_EQ(t.replied, x.replied) << rs[i];
    ASSERT_EQ(t.bounces, x.bounces) << rs[i];
    worst_s = std::max(worst_s, std::abs(t.time_s - x.time_s));
    direct += x.bounces == 0 ? 1 : 0;
  }
  EXPECT_LT(worst_s, 1e-6);
  EXPECT_GT(direct, 100);
}

// c = c0 + g z: GRT's direct eigen-ray against the closed forms (time and
// ray-tube amplitude), without the exact solver in between.
TEST(GrtProfile, LinearGradientDirectPathMatchesClosedForms) {
  const Waveguide w = linear_gradient();
  const double g = -1.0, c0 = 1540.0;
  for (const double zs : {2.0, 10.0, 18.0}) {
    const GrtModel model(w, Vec3(0, 0, zs), 160.0, GrtOptions{});
    for (const double zr : {2.0, 10.0, 18.0}) {
      for (const double r : {1.0, 7.0, 40.0, 100.0, 150.0}) {
        const double cs = c0 + g * zs, cr = c0 + g * zr;
        const std::vector<EigenRay> eigen = model.eigen_rays(Vec3(0.6 * r, 0.8 * r, zr));
        ASSERT_FALSE(eigen.empty());
        const EigenRay& direct = eigen.front();
        ASSERT_EQ(direct.copy, 0);
        EXPECT_NEAR(direct.time_s, test::linear_gradient_time_s(g, cs, cr, r, zr - zs), 1e-10);
        EXPECT_NEAR(direct.spreading / test::linear_gradient_amplitude(g, cs, cr, r), 1.0, 1e-8)
            << zs << " " << zr << " " << r;
      }
    }
  }
}

// Straight below or above the source the ray tube has its r -> 0 limit,
// sqrt(c_s c_r) / integral(c dz): continuous with the eigen-rays of a
// receiver just off the vertical, for every image.
TEST(GrtProfile, VerticalEigenRaysAreTheLimitOfNearlyVerticalOnes) {
  for (const bool thermo : {false, true}) {
    const Waveguide w = thermo ? thermocline() : linear_gradient();
    const GrtModel model(w, Vec3(0, 0, 6), 10.0, GrtOptions{});
    const std::vector<EigenRay> on = model.eigen_rays(Vec3(0, 0, 14));
    const std::vector<EigenRay> near = model.eigen_rays(Vec3(1e-4, 0, 14));
    ASSERT_EQ(on.size(), 21u);
    ASSERT_EQ(near.size(), on.size());
    for (size_t i = 0; i < on.size(); ++i) {
      EXPECT_EQ(on[i].copy, near[i].copy);
      EXPECT_NEAR(on[i].time_s, near[i].time_s, 1e-9);
      EXPECT_NEAR(on[i].spreading / near[i].spreading, 1.0, 1e-6) << i;
      EXPECT_EQ(on[i].surface_bounces, near[i].surface_bounces);
    }
  }
}

// Beyond the end of the refracted direct path (350.4 m at 10 m depth in the
// 20 m gradient: the ray that grazes the surface comes back to 10 m there)
// the receiver is in the direct path's shadow: no direct arrival at all.
TEST(GrtProfile, NoDirectArrivalInTheShadowZone) {
  const Waveguide w = linear_gradient();
  const GrtModel model(w, Vec3(0, 0, 10), 400.0, GrtOptions{});
  const auto exact = test::exact_eigen_rays(exact_water(w), 10.0, 10.0, {349.0, 352.0, 380.0}, 10);
  const auto has_direct = [](const auto& list) {
    for (const auto& e : list)
      if (e.surface_bounces + e.bottom_bounces == 0) return true;
    return false;
  };
  EXPECT_TRUE(has_direct(exact[0]));
  EXPECT_FALSE(has_direct(exact[1]));
  EXPECT_FALSE(has_direct(exact[2]));
  EXPECT_TRUE(has_direct(model.eigen_rays(Vec3(349.0, 0, 10))));
  const ToneBurst tone;
  for (const double r : {352.0, 380.0}) {
    const Vec3 rx(r, 0, 10);
    EXPECT_FALSE(has_direct(model.eigen_rays(rx))) << r;
    for (const Arrival& a : model.contributions(rx)) EXPECT_GT(a.bounces(), 0) << r;
    const TriggerResult t = model.trigger(rx, tone, 0.002);
    const TriggerResult x = detect_trigger(as_arrivals(exact[r == 352.0 ? 1 : 2]), tone, 0.002);
    ASSERT_EQ(t.replied, x.replied);
    EXPECT_NEAR(t.time_s, x.time_s, 1e-6) << r;
  }
}

}  // namespace
}  // namespace lblcheck
