// The tone burst and received-signal synthesis against closed forms.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "acoustics/signal.h"
#include "core/errors.h"
#include "tests/acoustics/image_test_util.h"
#include "tests/support/math_constants.h"

namespace lblcheck {
namespace {

using test_support::kPi;

TEST(ToneBurst, ZeroOutsideTheWindowAndSineOnThePlateau) {
  const ToneBurst tone = test::paper_tone();
  EXPECT_EQ(tone_burst(tone, -1e-6), 0.0);
  EXPECT_EQ(tone_burst(tone, 0.0), 0.0);
  EXPECT_EQ(tone_burst(tone, 0.01), 0.0);
  EXPECT_EQ(tone_burst(tone, 0.0101), 0.0);
  for (double t : {0.001, 0.0043, 0.005, 0.0097}) {
    EXPECT_NEAR(tone_burst(tone, t), std::sin(2 * kPi * 12000 * t), 1e-12) << t;
  }
}

TEST(ToneBurst, HannRampsOverThreeCyclesAtEachEnd) {
  const ToneBurst tone = test::paper_tone();
  const double ramp = 3.0 / 12000.0;
  for (double frac : {0.1, 0.37, 0.5, 0.9}) {
    const double tau = frac * ramp;
    const double hann = 0.5 * (1.0 - std::cos(kPi * frac));
    EXPECT_NEAR(tone_burst(tone, tau), hann * std::sin(2 * kPi * 12000 * tau), 1e-12);
    const double tail = 0.01 - tau;  // the end ramp mirrors the start ramp
    EXPECT_NEAR(tone_burst(tone, tail), hann * std::sin(2 * kPi * 12000 * tail), 1e-12);
  }
}

TEST(ToneBurst, NormalisedPeakIsOne) {
  const ToneBurst tone = test::paper_tone();
  double peak = 0.0;
  for (int k = 0; k <= 200000; ++k) {
    peak = std::max(peak, std::abs(tone_burst(tone, k * 5e-8)));
  }
  EXPECT_NEAR(peak, 1.0, 1e-6);
}

TEST(ToneBurst, UnusableTonesAreInputErrors) {
  const auto bad = [](auto edit) {
    ToneBurst t = test::paper_tone();
    edit(t);
    EXPECT_FALSE(tone_burst_problem(t).empty());
    EXPECT_THROW(tone_burst(t, 0.001), InputError);
  };
  bad([](ToneBurst& t) { t.frequency_hz = 0; });
  bad([](ToneBurst& t) { t.frequency_hz = std::numeric_limits<double>::quiet_NaN(); });
  bad([](ToneBurst& t) { t.duration_s = -0.01; });
  bad([](ToneBurst& t) { t.ramp_cycles = -1; });
  bad([](ToneBurst& t) { t.ramp_cycles = 61; });        // two 61-cycle ramps > 120 cycles
  bad([](ToneBurst& t) { t.sample_rate_hz = 24000; });  // at Nyquist
  bad([](ToneBurst& t) { t.source_level = 0; });
  bad([](ToneBurst& t) { t.receiver_sensitivity = std::numeric_limits<double>::infinity(); });
  EXPECT_TRUE(tone_burst_problem(test::paper_tone()).empty());
  EXPECT_THROW(tone_burst(test::paper_tone(), std::numeric_limits<double>::quiet_NaN()),
               InputError);
}

TEST(ReceivedVoltage, OneArrivalIsTheScaledDelayedBurst) {
  ToneBurst tone = test::paper_tone();
  tone.source_level = 3.0;
  tone.receiver_sensitivity = 0.5;
  const Arrivals one = {Arrival{0.02, 30.7, -1.0 / 30.7, 1, 0}};
  for (double t : {0.0199, 0.02001, 0.0213, 0.0251, 0.0299}) {
    EXPECT_NEAR(received_voltage(one, tone, t), 1.5 * (-1.0 / 30.7) * tone_burst(tone, t - 0.02),
                1e-15)
        << t;
  }
  EXPECT_EQ(received_voltage({}, tone, 0.02), 0.0);
}

rc::Gen<Arrivals> gen_arrivals(int max_count) {
  return rc::gen::exec([max_count] {
    const int n = *rc::gen::inRange(1, max_count + 1);
    Arrivals a(n);
    for (Arrival& x : a) {
      x.time_s = *test::gen_uniform(0.01, 0.05);
      x.amplitude = *test::gen_uniform(-0.1, 0.1);
      x.surface_bounces = *rc::gen::inRange(0, 4);
    }
    return a;
  });
}

// The sampled signal (sorted arrivals, phasor sums over the sounding ones,
// prefix sums for those on their plateau)
// equals the direct reference sum at every sample, for unsorted input: the
// carrier's sin and cos turned from sample to sample as well as computed.
RC_GTEST_PROP(SampleSignal, MatchesTheDirectSumAtEverySample, ()) {
  const Arrivals arrivals = *gen_arrivals(300);  // past 24 sounding: the prefix-sum path
  ToneBurst tone = test::paper_tone();
  tone.sample_rate_hz = *test::gen_uniform(30000.0, 400000.0);
  const double t0 = *test::gen_uniform(0.0, 0.03);
  const double t1 = t0 + *test::gen_uniform(0.0, 0.03);
  const SampledSignal s = sample_signal(arrivals, tone, t0, t1);
  RC_ASSERT(s.t0_s == t0);
  RC_ASSERT(s.dt_s == 1.0 / tone.sample_rate_hz);
  RC_ASSERT(s.voltage.size() == static_cast<size_t>(std::floor((t1 - t0) / s.dt_s + 1e-9)) + 1);
  for (size_t k = 0; k < s.voltage.size(); ++k) {
    const double t = t0 + static_cast<double>(k) * s.dt_s;
    RC_ASSERT(std::abs(s.voltage[k] - received_voltage(arrivals, tone, t)) <= 1e-12);
  }
}

// The same for ramps of 1 to 8 cycles and carrier phases: the evaluator's
// ramp cosines and carrier come from one angle per sample (raised to the
// power 2 ramp_cycles), the direct sum's from each arrival's own delay.
RC_GTEST_PROP(SampleSignal, MatchesTheDirectSumForAnyRampLengthAndPhase, ()) {
  Arrivals arrivals = *gen_arrivals(40);
  for (Arrival& a : arrivals) {
    if (*rc::gen::arbitrary<bool>()) a.phase_rad = *test::gen_uniform(-kPi, kPi);
  }
  ToneBurst tone = test::paper_tone();
  tone.ramp_cycles = *rc::gen::inRange(1, 9);
  tone.sample_rate_hz = *test::gen_uniform(30000.0, 400000.0);
  const double t0 = *test::gen_uniform(0.0, 0.03);
  const double t1 = t0 + *test::gen_uniform(0.0, 0.03);
  const SampledSignal s = sample_signal(arrivals, tone, t0, t1);
  for (size_t k = 0; k < s.voltage.size(); ++k) {
    const double t = t0 + static_cast<double>(k) * s.dt_s;
    RC_ASSERT(std::abs(s.voltage[k] - received_voltage(arrivals, tone, t)) <= 1e-12);
  }
}

TEST(SampleSignal, BadWindowsAreInputErrors) {
  const Arrivals a = {Arrival{0.02, 30.7, 0.03, 0, 0}};
  const ToneBurst tone = test::paper_tone();
  EXPECT_THROW(sample_signal(a, tone, 0.03, 0.02), InputError);
  EXPECT_THROW(sample_signal(a, tone, 0.0, std::numeric_limits<double>::infinity()), InputError);
  EXPECT_THROW(sample_signal(a, tone, 0.0, 1000.0), InputError);  // 192 million samples
  Arrivals nan_amp = a;
  nan_amp[0].amplitude = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(sample_signal(nan_amp, tone, 0.0, 0.01), InputError);
  EXPECT_EQ(sample_signal(a, tone, 0.02, 0.02).voltage.size(), 1u);
}

}  // namespace
}  // namespace lblcheck
