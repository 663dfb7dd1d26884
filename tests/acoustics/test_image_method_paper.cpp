// The paper's Figure 4: source and receiver 43.4 m apart at mid-water in 20 m
// of 1535 m/s water. Direct 0.0282 s; 1..5-bounce pairs at 0.0311, 0.0384,
// 0.0482, 0.0593, 0.0710 s; odd pairs cancel, even pairs double.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "acoustics/image_method.h"
#include "acoustics/signal.h"
#include "tests/acoustics/image_test_util.h"

namespace lblcheck {
namespace {

constexpr std::array<double, 6> kPaperTimes_s = {0.0282, 0.0311, 0.0384, 0.0482, 0.0593, 0.0710};

// The two arrivals of each bounce count n >= 1 (and the direct one for n = 0).
struct PairSummary {
  int count = 0;
  double first_time_s = 0.0, last_time_s = 0.0, amplitude_sum = 0.0, single_amplitude = 0.0;
};
std::array<PairSummary, 6> summarise(const Arrivals& arrivals) {
  std::array<PairSummary, 6> out{};
  for (const Arrival& a : arrivals) {
    if (a.bounces() > 5) {
      continue;
    }
    PairSummary& p = out[a.bounces()];
    if (p.count == 0) {
      p.first_time_s = a.time_s;
    }
    p.last_time_s = a.time_s;
    p.amplitude_sum += a.amplitude;
    p.single_amplitude = a.amplitude;
    ++p.count;
  }
  return out;
}

Arrivals figure4(double separation_m, double zs_m = 10.0, double zr_m = 10.0) {
  return image_arrivals(test::paper_water(), Vec3(0, 0, zs_m), Vec3(separation_m, 0, zr_m), 5);
}

TEST(ImageMethodPaper, Figure4TimesAt43_4mWithinOneUnitOfTheLastDigit) {
  const auto pairs = summarise(figure4(43.4));
  for (int n = 0; n <= 5; ++n) {
    SCOPED_TRACE(n);
    EXPECT_EQ(pairs[n].count, n == 0 ? 1 : 2);
    EXPECT_NEAR(pairs[n].first_time_s, kPaperTimes_s[n], 1e-4);
    // At mid-water both rays of a pair have the same image distance n D.
    EXPECT_EQ(pairs[n].first_time_s, pairs[n].last_time_s);
    EXPECT_NEAR(pairs[n].first_time_s, std::hypot(43.4, n * 20.0) / 1535.0, 1e-15);
  }
}

// 43.4 m gives 0.02827 and 0.03845 s, which the paper prints as 0.0282 and
// 0.0384: its separation is itself rounded. Some separation that rounds to
// 43.4 m reproduces all six printed times to their 4 decimals.
TEST(ImageMethodPaper, Figure4TimesRoundToThePaperDigitsForASeparationRoundingTo43_4m) {
  int matching_mm = 0;
  for (int mm = 43350; mm < 43450; ++mm) {
    const auto pairs = summarise(figure4(mm / 1000.0));
    bool all = true;
    for (int n = 0; n <= 5; ++n) {
      all = all && std::lround(pairs[n].first_time_s * 1e4) == std::lround(kPaperTimes_s[n] * 1e4);
    }
    matching_mm += all;
  }
  EXPECT_GT(matching_mm, 0);
}

TEST(ImageMethodPaper, OddPairsCancelAndEvenPairsDoubleAtMidWater) {
  const auto pairs = summarise(figure4(43.4));
  for (int n = 1; n <= 5; ++n) {
    SCOPED_TRACE(n);
    const double path_m = std::hypot(43.4, n * 20.0);
    if (n % 2 == 1) {
      EXPECT_EQ(pairs[n].amplitude_sum, 0.0);
      EXPECT_NEAR(std::abs(pairs[n].single_amplitude), 1.0 / path_m, 1e-15);
    } else {
      // n/2 surface reflections (-1 each), n/2 bottom reflections (+1 each), doubled.
      EXPECT_NEAR(pairs[n].amplitude_sum, 2.0 * std::pow(-1.0, n / 2) / path_m, 1e-15);
    }
  }
}

TEST(ImageMethodPaper, OddPairsHaveNoImpactOnTheSignalAtMidWater) {
  const Arrivals all = image_arrivals(test::paper_water(), Vec3(0, 0, 10), Vec3(43.4, 0, 10), 10);
  Arrivals even;
  for (const Arrival& a : all) {
    if (a.bounces() % 2 == 0) {
      even.push_back(a);
    }
  }
  ASSERT_EQ(even.size(), 11u);
  const ToneBurst tone = test::paper_tone();
  const SampledSignal v_all = sample_signal(all, tone, 0.02, 0.15);
  const SampledSignal v_even = sample_signal(even, tone, 0.02, 0.15);
  ASSERT_EQ(v_all.voltage.size(), v_even.voltage.size());
  double peak = 0.0;
  for (size_t k = 0; k < v_all.voltage.size(); ++k) {
    EXPECT_NEAR(v_all.voltage[k], v_even.voltage[k], 1e-15);
    peak = std::max(peak, std::abs(v_all.voltage[k]));
  }
  EXPECT_GT(peak, 0.02);  // the comparison is not between two silent signals
}

TEST(ImageMethodPaper, OffMidWaterOddPairsDoNotCancel) {
  for (double z : {3.0, 7.0, 14.5}) {
    SCOPED_TRACE(z);
    const auto pairs = summarise(figure4(43.4, z, z));
    for (int n = 1; n <= 5; n += 2) {
      EXPECT_LT(pairs[n].first_time_s, pairs[n].last_time_s);  // split in time
      EXPECT_NE(pairs[n].amplitude_sum, 0.0);
    }
    for (int n = 2; n <= 4; n += 2) {  // equal depths: even pairs still coincide
      EXPECT_EQ(pairs[n].first_time_s, pairs[n].last_time_s);
      EXPECT_NEAR(pairs[n].amplitude_sum, 2.0 * pairs[n].single_amplitude, 1e-15);
    }
  }
}

// Cancellation needs z_s + z_r = D, doubling needs z_s = z_r: mid-water has both.
TEST(ImageMethodPaper, OddPairsCancelWheneverDepthsSumToTheWaterDepth) {
  const auto pairs = summarise(figure4(43.4, 5.0, 15.0));
  for (int n = 1; n <= 5; n += 2) {
    EXPECT_EQ(pairs[n].amplitude_sum, 0.0);
  }
  for (int n = 2; n <= 4; n += 2) {
    EXPECT_LT(pairs[n].first_time_s, pairs[n].last_time_s);
  }
}

}  // namespace
}  // namespace lblcheck
