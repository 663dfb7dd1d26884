// Arrivals with a carrier phase (Arrival::phase_rad, a Bellhop ray through a
// caustic): the synthesis against the closed form, the trigger against
// brute-force fine sampling, and a phase of pi exactly a sign.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "core/errors.h"
#include "tests/acoustics/image_test_util.h"
#include "tests/support/math_constants.h"

namespace lblcheck {
namespace {

using test_support::kPi;

Arrival ray(double t_s, double amplitude, double phase_rad, int surface = 0) {
  Arrival a;
  a.time_s = t_s;
  a.amplitude = amplitude;
  a.phase_rad = phase_rad;
  a.surface_bounces = surface;
  return a;
}

TEST(PhasedArrivals, TheCarrierIsAdvancedByThePhase) {
  const ToneBurst tone = test::paper_tone();
  const double omega = 2 * kPi * tone.frequency_hz;
  const double t0 = 0.013;
  for (const double phase : {-kPi / 2, 0.3, kPi / 2, 2.0}) {
    const Arrivals one{ray(t0, 0.02, phase)};
    const SampledSignal sampled = sample_signal(one, tone, t0, t0 + 0.012);
    for (std::size_t k = 0; k < sampled.voltage.size(); k += 37) {
      const double t = sampled.t0_s + k * sampled.dt_s;
      // s(tau) = w(tau) sin(w tau), w the envelope: tone_burst / sin gives w.
      const double tau = t - t0;
      const double envelope = std::abs(std::sin(omega * tau)) > 0.1
                                  ? tone_burst(tone, tau) / std::sin(omega * tau)
                                  : std::nan("");
      if (std::isnan(envelope)) continue;
      const double expected = 0.02 * envelope * std::sin(omega * tau + phase);
      EXPECT_NEAR(sampled.voltage[k], expected, 1e-12) << phase << " " << k;
      EXPECT_NEAR(received_voltage(one, tone, t), expected, 1e-12);
    }
  }
}

TEST(PhasedArrivals, TriggerIsTheFirstCrossingOfTheFineSignal) {
  const ToneBurst tone = test::paper_tone();
  const Arrivals base = image_arrivals(test::paper_water(), Vec3(0, 0, 10), Vec3(43.4, 0, 7), 10);
  for (const double phase : {-kPi / 2, kPi / 3, 1.0}) {
    for (const double level : {0.005, 0.013, 0.02}) {
      SCOPED_TRACE("phase " + std::to_string(phase) + " level " + std::to_string(level));
      // Every other ray given the phase: lone first arrival and mixtures.
      Arrivals arrivals = base;
      for (std::size_t i = 0; i < arrivals.size(); i += 2) arrivals[i].phase_rad = phase;
      const TriggerResult fast = detect_trigger(arrivals, tone, level);
      const TriggerResult scan = detect_trigger_by_scan(arrivals, tone, level);
      EXPECT_EQ(fast.replied, scan.replied);
      if (fast.replied) {
        EXPECT_NEAR(fast.time_s, scan.time_s, 1e-12);
        EXPECT_EQ(fast.label(), scan.label());
      }
      if (fast.replied) {
        EXPECT_EQ(test::first_crossing_problem(arrivals, tone, level, fast, 1e-8), "");
      }
    }
  }
}

TEST(PhasedArrivals, APhaseOfPiIsTheSign) {
  const ToneBurst tone = test::paper_tone();
  const Arrivals base = image_arrivals(test::paper_water(), Vec3(0, 0, 10), Vec3(60, 0, 10), 10);
  Arrivals flipped = base;
  for (Arrival& a : flipped) {
    a.amplitude = -a.amplitude;
    a.phase_rad = kPi;
  }
  for (const double level : {0.005, 0.013}) {
    const TriggerResult a = detect_trigger(base, tone, level);
    const TriggerResult b = detect_trigger(flipped, tone, level);
    ASSERT_EQ(a.replied, b.replied);
    EXPECT_NEAR(a.time_s, b.time_s, 1e-12);
    EXPECT_EQ(a.label(), b.label());
  }
}

TEST(PhasedArrivals, ANonFinitePhaseIsAnInputError) {
  const Arrivals bad{ray(0.01, 0.02, std::nan(""))};
  EXPECT_THROW(detect_trigger(bad, test::paper_tone(), 0.005), InputError);
}

}  // namespace
}  // namespace lblcheck
