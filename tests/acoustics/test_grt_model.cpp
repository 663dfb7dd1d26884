// GRT against the image method in the paper's scenario (Figure 6), trigger
// times, the general 3-D path against the symmetric one, a linear gradient
// against its closed form, coalescing, and thread-count independence.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>

#include "acoustics/internal/grt_coalesce.h"
#include "replies/model_comparison.h"
#include "acoustics/internal/grt_general.h"
#include "acoustics/grt_model.h"
#include "grt_test_util.h"
#include "acoustics/image_method.h"
#include "acoustics/signal.h"

namespace lblcheck {
namespace {

ModelComparisonSetup paper_setup(const GrtOptions& grt) {
  ModelComparisonSetup s;
  s.beacons = test::paper_beacons();
  s.receivers_end_m = test::paper_receivers();
  s.grt = grt;
  s.threads = 2;
  return s;
}

double worst_std_rel(const std::vector<ModelStdRow>& rows) {
  double worst = 0.0;
  for (const auto& r : rows) worst = std::max(worst, r.std_rel);
  return worst;
}

// With each eigen-ray's weights summing to exactly 1 (the default), GRT
// reproduces the image method to rounding everywhere on the paper's grid:
// in isovelocity water every ray of a bundle, delayed by the wavefront-
// curvature correction, arrives at its eigen-ray's time (measured 1.7e-12).
TEST(GrtModel, MatchesTheImageMethodEverywhereOnThePaperGrid) {
  const std::vector<ModelStdRow> rows = compare_models(paper_setup(GrtOptions{}));
  ASSERT_EQ(rows.size(), 320u);
  EXPECT_LT(worst_std_rel(rows), 1e-9);
}

// The raw fan quadrature (no normalisation): the paper-like comparison. The
// error is largest at the receivers nearest a beacon (8.0 m) and stays below
// 1e-3 for both fans (measured 1.4e-4 uniform, 2.8e-4 equal-solid-angle).
TEST(GrtModel, QuadratureWeightsStayCloseAndAreWorstNearABeacon) {
  for (FanKind fan : {FanKind::kUniform, FanKind::kEqualSolidAngle}) {
    GrtOptions o;
    o.fan = fan;
    o.normalize_weights = false;
    ModelComparisonSetup setup = paper_setup(o);
    // The first and last columns of the grid (next to the beacons) and the middle ones.
    std::vector<Vec3> some;
    for (size_t i = 0; i < setup.receivers_end_m.size(); ++i)
      if (i / 8 == 0 || i / 8 == 4 || i / 8 == 9) some.push_back(setup.receivers_end_m[i]);
    setup.receivers_end_m = some;
    const std::vector<ModelStdRow> rows = compare_models(setup);
    double worst = 0.0, worst_range = 0.0;
    for (const auto& r : rows) {
      if (r.std_rel > worst) {
        worst = r.std_rel;
        worst_range = r.range_m;
      }
    }
    EXPECT_LT(worst, 1e-3) << to_string(fan);
    EXPECT_GT(worst, 1e-5) << to_string(fan);  // a real approximation, not an identity
    EXPECT_LT(worst_range, 20.0) << to_string(fan);
  }
}

// Closer than the paper's grid goes: the many-bounce eigen-rays leave almost
// vertically, where the fan's rings sample the Gaussian coarsely.
TEST(GrtModel, NearABeaconQuadratureErrorGrowsButNormalisedStaysExact) {
  const Waveguide water;
  const ToneBurst tone;
  const Vec3 source(0, 0, 10);
  GrtOptions raw;
  raw.normalize_weights = false;
  const GrtModel normalised(water, source, 40.0, GrtOptions{});
  const GrtModel quadrature(water, source, 40.0, raw);
  double raw_near = 0.0, raw_far = 0.0;
  for (double r : {0.5, 1.0, 2.0, 5.0, 20.0, 40.0}) {
    const Vec3 rx(r * 0.6, r * 0.8, 10);
    const Arrivals image = image_arrivals(water, source, rx, 10);
    EXPECT_LT(signal_difference(normalised.arrivals(rx), image, tone).std_rel(), 1e-9) << r;
    const double e = signal_difference(quadrature.arrivals(rx), image, tone).std_rel();
    EXPECT_LT(e, 5e-3) << r;
    double& worst = r <= 5.0 ? raw_near : raw_far;
    worst = std::max(worst, e);
  }
  EXPECT_GT(raw_near, 5.0 * raw_far);
}

// Eigen-ray times come from the nearer fan row's closest approach (exact here).
TEST(GrtModel, FindsEveryEigenRayOfTheImageMethod) {
  const Waveguide water;
  const Vec3 source(0, 0, 10);
  const GrtModel model(water, source, 150.0, GrtOptions{});
  for (const Vec3& rx : {Vec3(0.3, 0, 10), Vec3(3, 4, 2), Vec3(8, 0, 10), Vec3(0, 0, 17),
                         Vec3(70, 90, 19.5), Vec3(141, 0, 0.5)}) {
    const auto eigen = model.eigen_rays(rx);
    const Arrivals image = image_arrivals(water, source, rx, 10);
    ASSERT_EQ(eigen.size(), image.size()) << rx.transpose();
    for (size_t i = 0; i < eigen.size(); ++i)
      EXPECT_NEAR(eigen[i].time_s, image[i].time_s, 1e-12) << rx.transpose() << " #" << i;
  }
}

// Reply times: beyond 5 m of range the GRT trigger time equals the image
// method's within 10 us (1.5 cm); measured: 1e-12 s, since the bundle's
// delays do not spread in isovelocity water and its weights sum to 1.
RC_GTEST_PROP(GrtModel, FirstArrivalTriggerAgreesBeyondFiveMetres, ()) {
  static const Waveguide water;
  static const ToneBurst tone;
  static const GrtModel model(water, Vec3(0, 0, 10), 150.0, GrtOptions{});
  const double x = *rc::gen::inRange(0, 1000) * 0.1, y = *rc::gen::inRange(0, 1000) * 0.1;
  const double z = *rc::gen::inRange(5, 195) * 0.1;
  const Vec3 rx(x, y, z);
  RC_PRE(std::hypot(x, y) > 5.0);
  for (double level : {0.005, 0.0067}) {
    const TriggerResult g = model.trigger(rx, tone, level);
    const TriggerResult i =
        detect_trigger(image_arrivals(water, Vec3(0, 0, 10), rx, 10), tone, level);
    RC_ASSERT(g.replied == i.replied);
    if (!i.replied) continue;
    // (Which arrival is named can differ near a boundary, where part of the
    // direct bundle reflects just before the receiver: times are the test.)
    RC_ASSERT(std::abs(g.time_s - i.time_s) < 10e-6);
  }
}

TEST(GrtModel, WindowedTriggerEqualsTheFullSignal) {
  const Waveguide water;
  const ToneBurst tone;
  const GrtModel model(water, Vec3(0, 0, 10), 150.0, GrtOptions{});
  // 0.013 at 141 m: the direct arrival (0.0071) cannot trigger, a later pair must.
  for (double level : {0.005, 0.013, 0.5}) {
    for (const Vec3& rx : {Vec3(100, 100, 10), Vec3(30, 4, 3), Vec3(2, 1, 10)}) {
      const TriggerResult fast = model.trigger(rx, tone, level);
      const TriggerResult full = detect_trigger(model.arrivals(rx), tone, level);
      EXPECT_EQ(fast.replied, full.replied);
      if (full.replied) {
        EXPECT_NEAR(fast.time_s, full.time_s, 1e-12);
      }
      EXPECT_EQ(fast.bounces, full.bounces);
    }
  }
}

// The symmetric path (one traced ray per declination, eigen-rays by
// interpolation) against the general one (every ray of the 3-D fan traced
// and checked, q from its own miss).
TEST(GrtModel, SymmetricPathAgreesWithTheGeneral3DPath) {
  const ToneBurst tone;
  struct Case {
    Waveguide water;
    double bound;
  };
  // Isovelocity: both exact. Gradient: q from the miss (atan(d / s)) is not
  // exactly the launch-angle distance where refraction spreads the rays.
  const Case cases[] = {{Waveguide{}, 1e-9}, {test::gradient_water(20.0, 1500.0, 0.5), 2e-2}};
  const Vec3 source(0, 0, 8);
  const std::vector<Vec3> receivers = {Vec3(10, 0, 12), Vec3(60, 80, 15), Vec3(3, 2, 5)};
  GrtOptions options;
  options.max_bounces = 4;  // 9 images per receiver: keeps the 64,800-ray path quick
  for (const Case& c : cases) {
    const GrtModel model(c.water, source, 150.0, options);
    const GeneralGrtResult general =
        grt_contributions_general(c.water, source, receivers, options, 2);
    EXPECT_EQ(general.rays_traced, 180u * 360u);
    for (size_t i = 0; i < receivers.size(); ++i) {
      const Arrivals g = coalesce_arrivals(general.contributions[i], 1e-7);
      const double e = signal_difference(model.arrivals(receivers[i]), g, tone).std_rel();
      EXPECT_LT(e, c.bound) << i;
    }
  }
}

// A depth-dependent profile, where no image sources exist: c = 1500 + 0.5 z.
// The direct bundle's mean delay and its trigger time against the closed-form
// travel time of the circular-arc eigen-ray.
TEST(GrtModel, LinearGradientDirectArrivalMatchesClosedForm) {
  const double g = 0.5, c0 = 1500.0;
  const Waveguide water = test::gradient_water(20.0, c0, g);
  const ToneBurst tone;
  const Vec3 source(0, 0, 8);
  const GrtModel model(water, source, 150.0, GrtOptions{});
  for (const Vec3& rx : {Vec3(10, 0, 12), Vec3(43.4, 0, 10), Vec3(3, 2, 5), Vec3(30, 40, 9)}) {
    const double t_cf = test::linear_gradient_time_s(
        g, c0 + g * source.z(), c0 + g * rx.z(), std::hypot(rx.x(), rx.y()), rx.z() - source.z());
    double amp = 0.0, moment = 0.0;
    for (const Arrival& a : model.contributions(rx)) {
      if (a.bounces() != 0) continue;
      amp += a.amplitude;
      moment += a.amplitude * a.time_s;
    }
    ASSERT_GT(amp, 0.0);
    EXPECT_NEAR(moment / amp, t_cf, 1e-8) << rx.transpose();
    Arrivals direct;
    for (const Arrival& a : model.arrivals(rx))
      if (a.bounces() == 0) direct.push_back(a);
    const Arrivals reference = {Arrival{t_cf, 0.0, amp, 0, 0}};
    const TriggerResult tg = detect_trigger(direct, tone, 0.005);
    const TriggerResult tr = detect_trigger(reference, tone, 0.005);
    ASSERT_TRUE(tg.replied && tr.replied);
    EXPECT_NEAR(tg.time_s, tr.time_s, 1e-7) << rx.transpose();
  }
}

TEST(GrtModel, VerticalReceiverBelowTheSource) {
  const Waveguide water;
  const ToneBurst tone;
  const Vec3 source(20, 30, 6);
  const GrtModel model(water, source, 10.0, GrtOptions{});
  const Vec3 rx(20, 30, 14);
  EXPECT_EQ(model.eigen_rays(rx).size(), 21u);
  const Arrivals image = image_arrivals(water, source, rx, 10);
  EXPECT_LT(signal_difference(model.arrivals(rx), image, tone).std_rel(), 1e-9);
}

// Merging keeps the first moment, so the signal changes at second order:
// at most (2 pi f tol)^2 / 2 of the summed amplitude.
RC_GTEST_PROP(GrtCoalesce, SignalChangeWithinBound, ()) {
  const ToneBurst tone;
  const double tol = 1e-7;
  Arrivals raw;
  double total = 0.0;
  const int n = *rc::gen::inRange(2, 40);
  for (int i = 0; i < n; ++i) {
    Arrival a;
    a.time_s = 0.02 + *rc::gen::inRange(0, 1000) * 1e-10;  // all within tol of the first
    a.amplitude = *rc::gen::inRange(1, 100) * 1e-3;
    a.path_m = 30.0;
    total += a.amplitude;
    raw.push_back(a);
  }
  const Arrivals merged = coalesce_arrivals(raw, tol);
  RC_ASSERT(merged.size() == 1u);
  RC_ASSERT(std::abs(merged[0].amplitude - total) < 1e-12);
  const double omega = 2.0 * M_PI * tone.frequency_hz;
  const double bound = 0.5 * omega * omega * tol * tol * total * 1.01;
  for (double t = 0.0201; t < 0.0301; t += 1.3e-5)
    RC_ASSERT(std::abs(received_voltage(merged, tone, t) - received_voltage(raw, tone, t)) <=
              bound);
}

TEST(GrtCoalesce, KeepsDifferentBounceCountsApart) {
  Arrivals raw = {Arrival{0.03, 45.0, 0.02, 1, 0}, Arrival{0.03, 45.0, -0.02, 0, 1},
                  Arrival{0.03 + 1e-6, 45.0, 0.01, 1, 0}};
  const Arrivals merged = coalesce_arrivals(raw, 1e-7);
  EXPECT_EQ(merged.size(), 3u);
}

TEST(GrtModel, ResultsDoNotDependOnThreadCount) {
  ModelComparisonSetup s = paper_setup(GrtOptions{});
  s.receivers_end_m.resize(12);
  s.grt.normalize_weights = false;
  s.threads = 1;
  const auto one = compare_models(s);
  s.threads = 2;
  const auto two = compare_models(s);
  s.threads = 5;
  const auto five = compare_models(s);
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].std, two[i].std);
    EXPECT_EQ(one[i].std, five[i].std);
    EXPECT_EQ(one[i].receiver, five[i].receiver);
  }
  const Waveguide water = test::gradient_water(20.0, 1500.0, 0.5);
  const std::vector<Vec3> rx = {Vec3(10, 5, 12)};
  GrtOptions few;
  few.max_bounces = 2;
  const auto g1 = grt_contributions_general(water, Vec3(0, 0, 8), rx, few, 1);
  const auto g2 = grt_contributions_general(water, Vec3(0, 0, 8), rx, few, 3);
  ASSERT_EQ(g1.contributions[0].size(), g2.contributions[0].size());
  for (size_t i = 0; i < g1.contributions[0].size(); ++i) {
    EXPECT_EQ(g1.contributions[0][i].time_s, g2.contributions[0][i].time_s);
    EXPECT_EQ(g1.contributions[0][i].amplitude, g2.contributions[0][i].amplitude);
  }
}

}  // namespace
}  // namespace lblcheck
