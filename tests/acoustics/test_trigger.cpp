// Trigger detection: "none", "direct" and "bounce:K" replies, sub-sample
// accuracy against brute-force fine sampling, and the trigger-level bound.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "core/errors.h"
#include "tests/acoustics/image_test_util.h"
#include "tests/support/math_constants.h"

namespace lblcheck {
namespace {

using test_support::kPi;

Arrivals figure4_arrivals() {
  return image_arrivals(test::paper_water(), Vec3(0, 0, 10), Vec3(43.4, 0, 10), 10);
}

void expect_first_crossing(const Arrivals& arrivals, const ToneBurst& tone, double level,
                           const TriggerResult& r, double fine_step_s) {
  EXPECT_EQ(test::first_crossing_problem(arrivals, tone, level, r, fine_step_s), "");
}

TEST(DetectTrigger, LevelAboveTheLargestVoltageGivesNoReply) {
  const Arrivals arrivals = figure4_arrivals();
  const ToneBurst tone = test::paper_tone();
  const double peak = test::dense_peak_abs_v(arrivals, tone, 4e6);
  const TriggerResult none = detect_trigger(arrivals, tone, 1.001 * peak);
  EXPECT_FALSE(none.replied);
  EXPECT_EQ(none.label(), "none");
  EXPECT_TRUE(std::isnan(none.time_s));
  EXPECT_EQ(none.arrival_index, -1);
  // Just below the peak it does reply: the "none" above is not a blind detector.
  EXPECT_TRUE(detect_trigger(arrivals, tone, 0.999 * peak).replied);
  EXPECT_FALSE(detect_trigger({}, tone, 0.001).replied);
}

TEST(DetectTrigger, LowLevelRepliesOnTheDirectRamp) {
  const Arrivals arrivals = figure4_arrivals();
  const ToneBurst tone = test::paper_tone();
  const TriggerResult r = detect_trigger(arrivals, tone, 0.005);
  EXPECT_EQ(r.label(), "direct");
  EXPECT_EQ(r.arrival_index, 0);
  EXPECT_GT(r.time_s, arrivals[0].time_s);
  EXPECT_LT(r.time_s, arrivals[0].time_s + test::ramp_s(tone));
  expect_first_crossing(arrivals, tone, 0.005, r, 2e-8);
}

// At mid-water the 2-bounce pair doubles: 2 / S_2 = 0.0339 beats the direct
// 1 / S_0 = 0.0230, and starts after the direct burst has ended.
TEST(DetectTrigger, ALevelOnlyAConstructivePairReachesGivesBounceK) {
  const Arrivals arrivals = figure4_arrivals();
  const ToneBurst tone = test::paper_tone();
  const double s0 = 43.4, s2 = std::hypot(43.4, 40.0);
  const double level = 0.5 * (1.0 / s0 + 2.0 / s2);
  ASSERT_GT(s2 / 1535.0, s0 / 1535.0 + tone.duration_s);  // no overlap with the direct burst
  const TriggerResult r = detect_trigger(arrivals, tone, level);
  EXPECT_EQ(r.label(), "bounce:2");
  EXPECT_EQ(arrivals[r.arrival_index].bounces(), 2);
  EXPECT_GT(r.time_s, s2 / 1535.0);
  EXPECT_LT(r.time_s, s2 / 1535.0 + test::ramp_s(tone) + 0.25 / tone.frequency_hz);
  expect_first_crossing(arrivals, tone, level, r, 5e-8);
  const TriggerResult scan = detect_trigger_by_scan(arrivals, tone, level);
  EXPECT_EQ(scan.label(), "bounce:2");
  EXPECT_NEAR(scan.time_s, r.time_s, 1e-11);
}

// Sub-sample refinement: the reply is within 1 ns of the true crossing while
// the first sample at or above the level is on average a quarter-sample late.
TEST(DetectTrigger, RefinementBeatsTheSampleGrid) {
  const Arrivals arrivals = figure4_arrivals();
  const ToneBurst tone = test::paper_tone();
  const double dt = 1.0 / tone.sample_rate_hz;
  double coarse_error_sum = 0.0;
  int cases = 0;
  for (double level = 0.001; level < 0.02; level += 0.00037, ++cases) {
    const TriggerResult r = detect_trigger(arrivals, tone, level);
    ASSERT_TRUE(r.replied);
    EXPECT_LT(std::abs(received_voltage(arrivals, tone, r.time_s - 1e-9)), level);
    EXPECT_GE(std::abs(received_voltage(arrivals, tone, r.time_s)), level * (1 - 1e-9));
    // First sample of the 192 kHz grid (aligned on the first arrival) at or above the level.
    double t = arrivals[0].time_s;
    while (std::abs(received_voltage(arrivals, tone, t)) < level) {
      t += dt;
    }
    EXPECT_GE(t, r.time_s - 1e-9);
    coarse_error_sum += t - r.time_s;
  }
  EXPECT_GT(coarse_error_sum / cases, 0.1 * dt);
}

// A crossing whose peak falls between two samples: the grid alone would miss
// it and trigger half a cycle later. The scan's grid starts at the first
// arrival, so the sample rate is chosen to put the peak midway between samples.
TEST(DetectTrigger, FindsAPeakBetweenSamples) {
  ToneBurst tone = test::paper_tone();
  const double omega = 2 * kPi * tone.frequency_hz;
  // Peak of |s| in ramp half-cycle 3, by ternary search on the burst itself.
  double a = 3 * kPi / omega, b = 4 * kPi / omega;
  for (int i = 0; i < 200; ++i) {
    const double m1 = a + (b - a) / 3, m2 = b - (b - a) / 3;
    if (std::abs(tone_burst(tone, m1)) < std::abs(tone_burst(tone, m2))) {
      a = m1;
    } else {
      b = m2;
    }
  }
  const double tau_peak = 0.5 * (a + b), peak = std::abs(tone_burst(tone, tau_peak));
  tone.sample_rate_hz = (std::floor(tau_peak * tone.sample_rate_hz) + 0.5) / tau_peak;
  const double dt = 1.0 / tone.sample_rate_hz;
  const double t0 = 0.02;
  const Arrivals one = {Arrival{t0, 30.0, 1.0, 0, 0}};
  const double level = peak * (1 - 1e-4);
  for (int k = 0; k * dt < 4 * kPi / omega; ++k) {  // precondition: the grid misses it
    ASSERT_LT(std::abs(received_voltage(one, tone, t0 + k * dt)), level) << k;
  }
  for (const TriggerResult& r :
       {detect_trigger(one, tone, level), detect_trigger_by_scan(one, tone, level)}) {
    ASSERT_TRUE(r.replied);
    EXPECT_NEAR(r.time_s, t0 + tau_peak, 0.02 / tone.frequency_hz);
    EXPECT_GE(std::abs(received_voltage(one, tone, r.time_s)), level * (1 - 1e-9));
    EXPECT_LT(std::abs(received_voltage(one, tone, r.time_s - 1e-9)), level);
  }
}

// A source on the pressure-release surface radiates nothing: a ray leaving
// upwards meets the surface at once, so it has the length of the downward ray
// with one bounce fewer and the opposite sign. Every pair cancels exactly;
// only the last bottom-first ray is left, its partner having N + 1 bounces.
TEST(DetectTrigger, SourceOnTheSurfaceCancelsAllButTheTruncatedRay) {
  const int n = 10;
  const Arrivals arrivals = image_arrivals(test::paper_water(), Vec3(0, 0, 0), Vec3(40, 0, 10), n);
  int unpaired = -1;
  for (size_t i = 0; i < arrivals.size();) {
    size_t j = i;
    double sum = 0.0;
    for (; j < arrivals.size() && arrivals[j].time_s == arrivals[i].time_s; ++j) {
      sum += arrivals[j].amplitude;
    }
    if (sum != 0.0) {
      EXPECT_EQ(unpaired, -1) << "a second unpaired arrival at " << arrivals[i].time_s;
      EXPECT_EQ(j - i, 1u);
      unpaired = static_cast<int>(i);
    }
    i = j;
  }
  ASSERT_GE(unpaired, 0);
  EXPECT_EQ(arrivals[unpaired].bottom_bounces, (n + 1) / 2);
  EXPECT_EQ(arrivals[unpaired].bounces(), n);
  const ToneBurst tone = test::paper_tone();
  for (const TriggerResult& r :
       {detect_trigger(arrivals, tone, 1e-4), detect_trigger_by_scan(arrivals, tone, 1e-4)}) {
    EXPECT_EQ(r.label(), "bounce:10");
    EXPECT_GT(r.time_s, arrivals[unpaired].time_s);
  }
}

// Just below the surface the direct and surface-reflected rays nearly cancel
// (a dipole, w dt = 0.12 rad): the direct ray alone would reply on its ramp,
// the pair does not.
TEST(DetectTrigger, NearSurfaceDipoleDoesNotReplyOnTheDirectRamp) {
  const Arrivals arrivals =
      image_arrivals(test::paper_water(), Vec3(0, 0, 0.005), Vec3(40, 0, 10), 10);
  const ToneBurst tone = test::paper_tone();
  const double level = 0.005;
  ASSERT_GT(std::abs(arrivals[0].amplitude), level);  // the direct ray alone would reply
  const TriggerResult fast = detect_trigger(arrivals, tone, level);
  const TriggerResult scan = detect_trigger_by_scan(arrivals, tone, level);
  ASSERT_TRUE(fast.replied);
  EXPECT_GT(fast.time_s, arrivals[0].time_s + test::ramp_s(tone));
  EXPECT_NEAR(fast.time_s, scan.time_s, 1e-11);
  EXPECT_EQ(fast.label(), scan.label());
  expect_first_crossing(arrivals, tone, level, fast, 5e-8);
}

TEST(DetectTrigger, UnsortedInputGivesTheSameReplyAndIndexesTheInput) {
  Arrivals arrivals = figure4_arrivals();
  const ToneBurst tone = test::paper_tone();
  const double level = 0.03;
  const TriggerResult sorted = detect_trigger(arrivals, tone, level);
  std::reverse(arrivals.begin(), arrivals.end());
  for (const TriggerResult& r :
       {detect_trigger(arrivals, tone, level), detect_trigger_by_scan(arrivals, tone, level)}) {
    EXPECT_NEAR(r.time_s, sorted.time_s, 1e-11);
    EXPECT_EQ(r.label(), sorted.label());
    EXPECT_EQ(arrivals[r.arrival_index].bounces(), sorted.bounces);
  }
}

TEST(DetectTrigger, BadInputIsAnInputError) {
  const Arrivals arrivals = figure4_arrivals();
  const ToneBurst tone = test::paper_tone();
  for (double bad : {0.0, -0.005, std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(detect_trigger(arrivals, tone, bad), InputError);
  }
  ToneBurst rectangular = tone;
  rectangular.ramp_cycles = 0;
  EXPECT_THROW(detect_trigger(arrivals, rectangular, 0.005), InputError);
  Arrivals nan_time = arrivals;
  nan_time[3].time_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(detect_trigger(nan_time, tone, 0.005), InputError);
  EXPECT_THROW(detect_trigger_by_scan(nan_time, tone, 0.005), InputError);
}

TEST(TriggerLevelBound, PaperValueAndScaling) {
  ToneBurst tone = test::paper_tone();
  EXPECT_NEAR(trigger_level_bound(tone, 150.0), 0.0067, 0.00005);  // the paper's 2 digits
  EXPECT_DOUBLE_EQ(trigger_level_bound(tone, 150.0), 1.0 / 150.0);
  tone.source_level = 2.0;
  tone.receiver_sensitivity = 3.0;
  EXPECT_DOUBLE_EQ(trigger_level_bound(tone, 150.0), 6.0 / 150.0);
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_THROW(trigger_level_bound(tone, bad), InputError);
  }
}

}  // namespace
}  // namespace lblcheck
